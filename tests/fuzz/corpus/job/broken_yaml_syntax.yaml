cables:
  - {length: 1, radius: 0.01, youngs_modulus: 1e8
     attachments: [{position: [0, 0, 1]}, {position: [1, 0, 1]}]
