# GJ comes from one of torsional_stiffness, shear_modulus or poisson_ratio
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    torsional_stiffness: 5
    shear_modulus: 4.0e8
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
