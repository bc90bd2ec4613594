# gauss_points is 1..12
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    gauss_points: 13
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
