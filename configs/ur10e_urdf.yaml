# The UR10e job of configs/ur10e.yaml with the robot read from its URDF
# (configs/robots/ur10e/ur10e.urdf, docs/robots.md section 4) instead of a DH table: bodies and
# attachments sit on links named as in the URDF. UR's URDF chain is its DH table written as
# joint origins, so each DH frame i of configs/ur10e.yaml is a URDF link frame and every
# coordinate below is the DH job's; only the base differs (see `base`).
name: UR10e single cable (URDF)
units: {angle: deg, length: mm}

robot:
  urdf: robots/ur10e/ur10e.urdf   # relative to this file
  # base_link is REP-103's x forward; UR's Base frame (DH frame 0, the URDF's
  # base_link_inertia) is turned 180 deg about z from it. Turning base_link by 180 deg puts
  # DH frame 0 on the world frame, as in configs/ur10e.yaml.
  base: {position: [0, 0, 0], rpy: [0, 0, 180]}
  # The tip is inferred: wrist_3_link, the last link before the fixed flange frames. The
  # driven joints default to the chain's six, base to tip; the CSV header names them anyway.

bodies:
  - {name: floor, plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
  - {name: base,             link: base_link_inertia, capsule: {p0: [0, 0, 0],     p1: [0, 0, 120],    radius: 95}}
  - {name: shoulder_joint,   link: shoulder_link,     capsule: {p0: [0, 0, -60],   p1: [0, 0, 0],      radius: 90}}
  - {name: shoulder_housing, link: upper_arm_link,    capsule: {p0: [0, 0, 0],     p1: [0, 0, 180],    radius: 90}}
  - {name: upper_arm,        link: upper_arm_link,    capsule: {p0: [-60, 0, 175], p1: [-560, 0, 175], radius: 60}}
  - {name: elbow_housing,    link: forearm_link,      capsule: {p0: [0, 0, 0],     p1: [0, 0, 160],    radius: 75}}
  - {name: forearm,          link: forearm_link,      capsule: {p0: [-60, 0, 40],  p1: [-520, 0, 40],  radius: 48}}
  - {name: wrist1,           link: wrist_1_link,      capsule: {p0: [0, 0, -60],   p1: [0, 0, 60],     radius: 60}}
  - {name: wrist2,           link: wrist_2_link,      capsule: {p0: [0, 0, -60],   p1: [0, 0, 60],     radius: 60}}
  - {name: wrist3_flange,    link: wrist_3_link,      capsule: {p0: [0, 0, -80],   p1: [0, 0, 0],      radius: 45}}

trajectory:
  interpolation: spline
  csv: ur10e_urdf_trajectory.csv
  step_size: 0.05            # s: 120 steps over 6 s

cables:
  - name: tool_cable
    length: 2200
    diameter: 16
    elements: 20
    axial_stiffness: 2.0e4   # N
    bending_stiffness: 0.05  # N m^2
    mass_per_length: 0.35    # kg/m
    attachments:             # those of configs/ur10e.yaml (docs/robots.md 3.3)
      - {name: base_pin,      link: shoulder_link,  position: [-110, -100, 0]}
      - {name: upper_arm,     link: upper_arm_link, position: [-300, -70, 175], tangent: [-1, 0, 0], s: 450}
      - {name: forearm,       link: forearm_link,   position: [-300, -55, 40],  tangent: [-1, 0, 0], s: 1350}
      - {name: flange,        link: wrist_3_link,   position: [0, 60, 40],      tangent: [0, 0, 1]}
    contact: {penalty: 1.0e6, bodies: all}
    limits: {min_bend_radius: 10d}   # 160 mm

limits:
  max_clamp_force: 50        # N [C]
  max_tautness: 0.95

render:
  views: [iso, top]
  camera: {eye: [2500, -2500, 1800], target: [0, 0, 700], up: [0, 0, 1], fov: 35}
