# youngs_modulus, or both axial_stiffness and bending_stiffness
cables:
  - length: 2
    radius: 0.01
    axial_stiffness: 1.0e4
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
