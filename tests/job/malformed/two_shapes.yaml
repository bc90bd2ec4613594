# a body has exactly one shape
bodies:
  - {name: b, sphere: {radius: 0.1}, box: {half_extents: [1, 1, 1]}}
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
