# B5 (Barzanooni 2019, 6.2.3, example 1; docs/robots.md 2): the cable wraps around link 4.
# DH rows from thesis table 6.2 (Craig's layout: row i lists d_i, a_i, alpha_i, and the
# transform into frame i uses a_{i-1}, alpha_{i-1}), so a1 = 0.9, alpha1 = 90 deg sit in row 2.
name: thesis robot B5
units: {angle: deg, length: m}
gravity: [0, 0, -1]

robot:
  joints:
    - {name: q1, a: 0,   alpha: 0,   d: 0}
    - {name: q2, a: 0.9, alpha: 90,  d: 0.675}
    - {name: q3, a: 3.0, alpha: 180, d: 0.675}
    - {name: q4, a: 0.6, alpha: -90, d: 2.0}
    - {name: q5, a: 0,   alpha: 90,  d: 0}
    - {name: q6, a: 0,   alpha: -90, d: 0}

bodies:
  # [C] The thesis gives no link radius. At all-zero joints link 4 spans z4 in [-2, 0] m (the
  # forearm between the a3 offset and the wrist); the clamp sits 0.244 m off the z4 axis, so a
  # capsule of radius 0.2 m leaves 0.024 m - 0.02 m (cable radius) = 4 mm of clearance there.
  - {name: forearm, link: 4, capsule: {p0: [0, 0, -1.9], p1: [0, 0, -0.1], radius: 0.2}}

# Link 4 turns 2 pi in 100 steps (thesis); every other joint stays at 0 [C]. The 100 s are a
# choice: the job is quasi-static, only the step count matters.
trajectory:
  interpolation: stop
  waypoints:
    - {time: 0,   joints: [0, 0, 0, 0, 0, 0]}
    - {time: 100, joints: [0, 0, 0, 360, 0, 0]}
  steps: 100
  max_joint_increment: 10   # deg; larger than any step's 3.6 deg, so exactly 100 steps

cables:
  - name: cable
    length: 4.0              # thesis
    elements: 16
    radius: 0.02
    youngs_modulus: 1.0e7    # Pa
    weight_per_length: 57    # N/m
    attachments:
      - {name: link2_pin, link: 2, position: [1.5, 0, 0.294]}                      # tangent free
      - {name: link4_clamp, link: 4, position: [0, 0.244, -1.0], tangent: [0, 0, 1]}
    contact: {penalty: 1.0e6}

solver:
  init_steps: 20             # thesis
