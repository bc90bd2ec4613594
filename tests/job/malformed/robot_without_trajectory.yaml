# a robot job needs a trajectory
robot:
  joints: [{d: 0.5}]
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{link: 1, position: [0, 0, 0]}, {position: [1, 0, 0]}]
