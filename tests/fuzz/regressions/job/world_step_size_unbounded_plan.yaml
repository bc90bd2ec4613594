trajectory: {step_size: 1.0e-9}
cables:
  - {length: 1.2, radius: 0.01, youngs_modulus: 1.0e8,
     attachments: [{position: [0, 0, 1]}, {path: [{time: 0, position: [1, 0, 1]}, {time: 1, position: [1, 0, 1.1]}]}]}
