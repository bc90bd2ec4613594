# The job behind corpus/results/tiny_run_failed.json: two elements, the init phase does not
# converge (exit 3), so the results have status "failed" and a failure message.
name: tiny run fails
bodies:
  - {name: ball, sphere: {center: [0.5, 0, 0.2], radius: 0.385}}
trajectory: {steps: 1}
cables:
  - name: c
    length: 1.02
    radius: 0.01
    youngs_modulus: 1.0e8
    weight_per_length: 2
    elements: 2
    attachments:
      - {name: a, position: [0, 0, 0.6], tangent: [1, 0, 0]}
      - name: b
        path:
          - {time: 0, position: [1, 0, 0.6]}
          - {time: 1, position: [1, 0.05, 0.6]}
    contact: {gauss_points: 2, ignore_near_attachments: 0}
solver: {init_steps: 1, weight_steps: 1}
render: {enabled: false}
