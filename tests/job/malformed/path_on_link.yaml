# only world attachments move along paths
robot:
  joints: [{d: 0.5}]
trajectory:
  waypoints: [{time: 0, joints: [0]}]
  steps: 1
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {link: 1, path: [{time: 0, position: [0, 0, 0]}, {time: 1, position: [0, 0, 1]}]}
      - {position: [1, 0, 0]}
