# a URDF robot's joints are names of URDF joints, not DH rows
robot:
  urdf: robots/arm.urdf
  joints:
    - {name: J1, d: 0.5}
trajectory:
  waypoints: [{time: 0, joints: [0]}]
  steps: 1
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
