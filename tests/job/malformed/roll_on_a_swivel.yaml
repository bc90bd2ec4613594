# a swivel lets the cable turn about its axis: only a clamp has a roll
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {type: swivel, position: [0, 0, 0], tangent: [1, 0, 0], roll: 90}
      - {position: [1, 0, 0]}
