# solution steps are at least 1e-6 s long
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0]}
      - {path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [1, 0.5, 0]}]}
trajectory: {step_size: 1.0e-9}
