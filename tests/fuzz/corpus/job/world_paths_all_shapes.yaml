# No robot: a clamp moves along a keyframed path over one body of every analytic shape.
name: world paths
units: {angle: rad, length: m}
gravity: [0, 0, -1]
bodies:
  - {name: floor, plane: {point: [0, 0, 0], normal: [0, 0, 1]}}
  - {name: ball, sphere: {center: [0.5, 0, 0.3], radius: 0.1}}
  - {name: drum, cylinder: {p0: [0.2, -0.2, 0.5], p1: [0.2, 0.2, 0.5], radius: 0.05}}
  - {name: rod, capsule: {p0: [0.8, 0, 0.2], p1: [0.8, 0, 0.2], radius: 0.04}}
  - {name: crate, box: {center: [1.5, 0, 0.2], half_extents: [0.1, 0.2, 0.2], rpy: [0, 0, 0.3]}}
trajectory: {step_size: 0.25, duration: 2}
cables:
  - name: hose
    length: 1.6
    diameter: 0.02
    youngs_modulus: 5.0e7
    mass_per_length: 0.3
    attachments:
      - {name: fixed, position: [0, 0, 0.6], tangent: [1, 0, 0]}
      - name: moving
        path:
          - {time: 0, position: [1.2, 0, 0.6], tangent: [1, 0, 0]}
          - {time: 1, position: [1.0, 0.2, 0.7], tangent: [0, 1, 0]}
          - {time: 2, position: [0.9, 0, 0.5], tangent: [0, 0, -1]}
    contact: {penalty: 2.0e6, bodies: [floor, ball, drum, rod, crate], smoothing: auto,
              ignore_near_attachments: 0.05, curvature_term: false, gauss_points: 4}
    loads: {line: [0, 0.5, 0], point: [{s: 0.8, force: [0, 0, -2]}]}
    limits: {min_bend_radius: 0.05, max_strain: 0.01}
limits: {max_stress: 1.0e8, max_contact_force: 500, max_clamp_force: 50, max_tautness: 0.9}
solver: {init_steps: 5, weight_steps: 2, max_iterations: 40, max_cutbacks: 4, snap_iterations: 0,
         residual_tolerance: 1.0e-9, increment_tolerance: 1.0e-7, max_increment: off}
render: {enabled: false}
