# The rod with torsion: a clamp with a pre-twist, a swivel, a pin and a moving clamp; GJ from G,
# from nu and given; twist limits job-wide and per cable; the twist colour field.
units: {angle: deg, length: mm}
cables:
  - name: twisted
    length: 1500
    radius: 8
    youngs_modulus: 2.0e8
    shear_modulus: 6.0e7
    attachments:
      - {name: base, type: clamp, position: [0, 0, 1000], tangent: [1, 0, 0], roll: 90}
      - {name: middle, type: pin, position: [500, 0, 1000], s: 600}
      - name: end
        type: swivel
        path:
          - {time: 0, position: [1000, 0, 1000], tangent: [1, 0, 0]}
          - {time: 1, position: [1000, 200, 1000], tangent: [0, 1, 0]}
    limits: {max_torque: off, max_twist_rate: 720}
  - name: soft
    length: 1200
    diameter: 12
    axial_stiffness: 2.0e4
    bending_stiffness: 0.02
    poisson_ratio: 0.3
    attachments: [{position: [0, 100, 1000], tangent: [1, 0, 0]}, {position: [1000, 100, 1000]}]
  - name: plain
    model: torsion_free
    length: 1200
    radius: 5
    youngs_modulus: 1.0e8
    torsional_stiffness: 0.01
    attachments: [{position: [0, -100, 1000]}, {type: swivel, position: [1000, -100, 1000], tangent: [1, 0, 0]}]
trajectory: {steps: 4}
limits: {max_twist_rate: 360, max_torque: 0.5}
render: {enabled: false, field: twist}
