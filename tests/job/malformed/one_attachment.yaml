# a cable with one attachment hangs from it, so it must be a clamp (a lone pin would swing)
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}]
