# a from_robot entry's inflate is a margin: zero or more
robot: {urdf: robots/arm.urdf}
trajectory: {waypoints: [{time: 0, joints: [0]}], steps: 1}
bodies:
  - {from_robot: collision, inflate: -5}
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{position: [0, 0, 0]}, {position: [1, 0, 0]}]
