# coordinates lie within 10 km (1e7 in mm); 1e308 used to overflow in the contact code
bodies:
  - {name: arm, capsule: {p0: [0, 0, 0], p1: [0, 0, 1e308], radius: 0.1}}
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
