# a URDF robot has no tool transform: its tool frames are links
robot:
  urdf: robots/arm.urdf
  tool: {position: [0, 0, 0.1]}
trajectory:
  waypoints: [{time: 0, joints: [0]}]
  steps: 1
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
