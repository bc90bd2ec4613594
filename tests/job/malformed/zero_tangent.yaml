# a tangent is a direction, never zero
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0], tangent: [0, 0, 0]}, {position: [1, 0, 0]}]
