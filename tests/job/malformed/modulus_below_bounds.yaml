# Young's modulus lies between 1 Pa and 1e13 Pa
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 0.5
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
