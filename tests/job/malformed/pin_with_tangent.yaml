# a pin holds the position only: it has no tangent (a swivel or a clamp holds one)
cables:
  - length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments: [{type: pin, position: [0, 0, 0], tangent: [1, 0, 0]}, {position: [1, 0, 0]}]
