# a point load needs 'force', 'moment' or both
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0], tangent: [1, 0, 0]}]
    loads: {point: [{s: 1}]}
