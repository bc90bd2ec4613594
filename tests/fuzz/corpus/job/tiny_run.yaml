# The job behind corpus/results/tiny_run.json (wiresim run ... --no-render): one element over a
# ball, a pin moving on a path; small enough that its results.json is a seed of a few KB.
name: tiny run
bodies:
  - {name: ball, sphere: {center: [0.5, 0, 0.2], radius: 0.4}}
trajectory: {steps: 1}
cables:
  - name: c
    length: 1.02
    radius: 0.01
    youngs_modulus: 1.0e8
    weight_per_length: 2
    elements: 1
    attachments:
      - {name: a, position: [0, 0, 0.6], tangent: [1, 0, 0]}
      - name: b
        path:
          - {time: 0, position: [1, 0, 0.6]}
          - {time: 1, position: [1, 0.05, 0.6]}
    contact: {gauss_points: 3, ignore_near_attachments: 0}
solver: {init_steps: 1, weight_steps: 1}
render: {enabled: false}
