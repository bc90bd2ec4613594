# A hose hanging from the UR10e's tool: one clamp, a free end (docs/job-format.md, "Free ends"),
# and the weight of the connector on its end as a point load. Robot, bodies and motion as in
# configs/ur10e.yaml (its notes apply: the capsules are our choices, contact is indicative).
name: UR10e hanging hose
units: {angle: deg, length: mm}

robot:
  joints:
    - {name: base,     a: 0,       alpha: 0,   d: 180.7,  limits: [-360, 360], max_speed: 120}
    - {name: shoulder, a: 0,       alpha: 90,  d: 0,      limits: [-360, 360], max_speed: 120}
    - {name: elbow,    a: -612.7,  alpha: 0,   d: 0,      limits: [-360, 360], max_speed: 180}
    - {name: wrist1,   a: -571.55, alpha: 0,   d: 174.15, limits: [-360, 360], max_speed: 180}
    - {name: wrist2,   a: 0,       alpha: 90,  d: 119.85, limits: [-360, 360], max_speed: 180}
    - {name: wrist3,   a: 0,       alpha: -90, d: 116.55, limits: [-360, 360], max_speed: 180}

bodies:
  - {name: floor, plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
  - {name: base,             link: 0, capsule: {p0: [0, 0, 0],     p1: [0, 0, 120],    radius: 95}}
  - {name: shoulder_joint,   link: 1, capsule: {p0: [0, 0, -60],   p1: [0, 0, 0],      radius: 90}}
  - {name: shoulder_housing, link: 2, capsule: {p0: [0, 0, 0],     p1: [0, 0, 180],    radius: 90}}
  - {name: upper_arm,        link: 2, capsule: {p0: [-60, 0, 175], p1: [-560, 0, 175], radius: 60}}
  - {name: elbow_housing,    link: 3, capsule: {p0: [0, 0, 0],     p1: [0, 0, 160],    radius: 75}}
  - {name: forearm,          link: 3, capsule: {p0: [-60, 0, 40],  p1: [-520, 0, 40],  radius: 48}}
  - {name: wrist1,           link: 4, capsule: {p0: [0, 0, -60],   p1: [0, 0, 60],     radius: 60}}
  - {name: wrist2,           link: 5, capsule: {p0: [0, 0, -60],   p1: [0, 0, 60],     radius: 60}}
  - {name: wrist3_flange,    link: 6, capsule: {p0: [0, 0, -80],   p1: [0, 0, 0],      radius: 45}}

trajectory:
  interpolation: spline
  csv: ur10e_trajectory.csv
  step_size: 0.05            # s: 120 steps over 6 s

cables:
  - name: hose
    length: 500
    diameter: 12
    elements: 12
    # A light pneumatic hose, OD 12 mm [C]: EI and EA given directly, in SI.
    axial_stiffness: 1.0e4   # N
    bending_stiffness: 0.02  # N m^2
    mass_per_length: 0.15    # kg/m
    attachments:
      # On the tool bracket of configs/ur10e.yaml, pointing away from the flange: the hose leaves
      # the clamp along the tool axis and hangs from it.
      - {name: tool_clamp, link: 6, position: [0, 60, 40], tangent: [0, 0, 1]}
    loads:
      point:
        - {s: 500, force: [0, 0, -1.0]}   # N: a 0.1 kg connector on the free end [C]
    contact: {penalty: 1.0e6, bodies: all}
    limits: {min_bend_radius: 5d}   # 60 mm

limits:
  max_clamp_force: 50        # N [C]

render:
  views: [iso]
  camera: {eye: [2500, -2500, 1800], target: [0, 0, 700], up: [0, 0, 1], fov: 35}
