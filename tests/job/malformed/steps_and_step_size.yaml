# give steps or step_size, not both
robot:
  joints: [{d: 0.5}]
trajectory:
  waypoints: [{time: 0, joints: [0]}, {time: 1, joints: [90]}]
  steps: 10
  step_size: 0.1
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{link: 1, position: [0, 0, 0]}, {position: [1, 0, 0]}]
