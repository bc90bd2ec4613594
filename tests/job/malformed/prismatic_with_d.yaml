# a prismatic joint drives d, so d is not a constant of its row
robot:
  joints: [{type: prismatic, d: 0.5}]
trajectory:
  waypoints: [{time: 0, joints: [0]}]
  steps: 1
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{link: 1, position: [0, 0, 0]}, {position: [1, 0, 0]}]
