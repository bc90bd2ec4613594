bodies:
  - {name: block, mesh: {file: cube.stl, scale: 1.0e300}}
cables:
  - {length: 1.2, radius: 0.01, youngs_modulus: 1.0e8,
     attachments: [{position: [0, 0, 1]}, {position: [1, 0, 1]}]}
