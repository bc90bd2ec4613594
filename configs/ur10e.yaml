# Universal Robots UR10e with one cable from the base to the flange (docs/robots.md section 3).
# Standard DH from UR's published table [S], converted to modified DH (3.1 [V]). Capsules and
# the cable layout are our choices (3.2, 3.3 [C]) and not yet checked against UR's dimension
# drawing, so treat contact results as indicative.
name: UR10e single cable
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

# A short pick-and-place-like motion [C], from a CSV file as a robot program would export it
# (values in this file's units: deg).
trajectory:
  interpolation: spline
  csv: ur10e_trajectory.csv
  step_size: 0.05            # s: 120 steps over 6 s

cables:
  - name: tool_cable
    length: 2200             # 3.3 [C]
    diameter: 16             # 3.3 [C]
    elements: 20
    # Single robot cable, OD 16 mm (3.3, catalogue range [S]): EI and EA given directly, in SI.
    axial_stiffness: 2.0e4   # N
    bending_stiffness: 0.05  # N m^2
    mass_per_length: 0.35    # kg/m
    attachments:
      # 3.3 [C]; s of the intermediate clamps [C]: the chords at the CSV poses are 270-285 mm
      # (link 1 to 2), 370-630 mm (2 to 3) and 340-405 mm (3 to 6).
      # Moved from the first layout's (0, -100, 50), 40 mm inside the shoulder housing (link 2
      # capsule along -y1; `wiresim validate` warned): behind the shoulder, 12 mm clear [C].
      - {name: base_pin,      link: 1, position: [-110, -100, 0]}
      - {name: upper_arm,     link: 2, position: [-300, -70, 175], tangent: [-1, 0, 0], s: 450}
      - {name: forearm,       link: 3, position: [-300, -55, 40],  tangent: [-1, 0, 0], s: 1350}
      # The first layout's (0, 50, -40) holds the cable 3 mm inside the flange capsule (r 45),
      # and further out at z = -40 it enters wrist 1: a bracket on the tool, 40 mm in front of
      # the flange face, 60 mm off the axis [C].
      - {name: flange,        link: 6, position: [0, 60, 40],      tangent: [0, 0, 1]}
    contact: {penalty: 1.0e6, bodies: all}
    limits: {min_bend_radius: 10d}   # 160 mm

limits:
  max_clamp_force: 50        # N [C]
  max_tautness: 0.95

render:
  views: [iso, top]
  camera: {eye: [2500, -2500, 1800], target: [0, 0, 700], up: [0, 0, 1], fov: 35}
