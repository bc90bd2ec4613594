# Poisson's ratio lies in (-1, 0.5]: 0.5 is an incompressible material
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    poisson_ratio: 0.6
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
