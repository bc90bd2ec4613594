# Six joints from a waypoint CSV (ur10e_trajectory.csv lies next to the fuzz job path), stop
# interpolation, step_size grid; YAML anchors and an x- key.
x-stiff: &stiff {youngs_modulus: 2.0e8, radius: 8}
units: {angle: deg, length: mm}
robot:
  joints:
    - {name: base,     d: 180.7}
    - {name: shoulder, alpha: 90}
    - {name: elbow,    a: -612.7}
    - {name: wrist1,   a: -571.55, d: 174.15}
    - {name: wrist2,   alpha: 90,  d: 119.85}
    - {name: wrist3,   alpha: -90, d: 116.55}
bodies:
  - {name: forearm, link: 3, capsule: {p0: [-60, 0, 40], p1: [-520, 0, 40], radius: 48}}
trajectory: {interpolation: stop, csv: ur10e_trajectory.csv, step_size: 0.5}
cables:
  - <<: *stiff
    name: c
    length: 1500
    attachments:
      - {link: 2, position: [-300, -70, 175]}
      - {link: 6, position: [0, 60, 40], tangent: [0, 0, 1]}
