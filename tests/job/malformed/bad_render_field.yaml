# the colour field is one of stress, bend_utilisation, axial_strain, contact_force, twist
render: {field: colour}
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
