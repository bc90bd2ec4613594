# a cable needs at least one attachment
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: []
