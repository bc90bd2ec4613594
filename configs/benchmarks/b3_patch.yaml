# B3 (Barzanooni 2019, 5.4.1; docs/verification.md): beam contact patch test. A straight beam
# lies on a rigid plane under a uniform line load; the exact solution is a rigid shift into the
# plane by p / epsilon_c, so the gap is g = -p / epsilon_c = -1e-6 at every point (exact to
# round-off with >= 2 contact Gauss points per element). Thesis numbers unit-free; read as SI.
name: B3 beam contact patch test
units: {length: m}
gravity: [0, -1, 0]

bodies:
  # The plane y = -R under the beam's centreline (y = 0): initial gap 0.
  - {name: ground, plane: {point: [0, -10, 0], normal: [0, 1, 0]}}

cables:
  - name: beam
    length: 1000             # L = 1000
    radius: 10               # circular R = 10
    youngs_modulus: 1.0e9
    elements: 8
    weight_per_length: 0     # the load below is the only load
    loads:
      line: [0, -1, 0]       # (0, -p, 0), p = 1
    # The format prescribes whole positions, so both ends are clamped where the exact solution
    # puts them, 1e-6 into the plane; the interior nodes must then find the same uniform gap.
    attachments:
      - {name: left,  position: [0, -1.0e-6, 0],    tangent: [1, 0, 0]}
      - {name: right, position: [1000, -1.0e-6, 0], tangent: [1, 0, 0]}
    contact:
      penalty: 1.0e6         # epsilon_c
      smoothing: 0           # the thesis penalty law: the patch test is exact for it
      tolerance: off         # pure penalty: the gap under test is -p / epsilon_c
      gauss_points: 2        # the minimum the patch test needs
      ignore_near_attachments: 0

solver:
  init_steps: 1              # the ends move by 1e-6 only
  weight_steps: 5
