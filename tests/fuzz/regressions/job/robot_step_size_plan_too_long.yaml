robot: {joints: [{d: 0.5}]}
trajectory: {waypoints: [{time: 0, joints: [0]}, {time: 1, joints: [90]}], step_size: 1.0e-300}
cables:
  - {length: 1.2, radius: 0.01, youngs_modulus: 1.0e8,
     attachments: [{position: [0, 0, 1]}, {link: 1, position: [0.1, 0, 0]}]}
