# youngs_modulus must be a number
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: abc
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
