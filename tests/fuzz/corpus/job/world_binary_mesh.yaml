# A binary STL cube in the world, the cable pinned above it; steps give the grid.
bodies:
  - {name: cube, mesh: {file: cube_binary.stl, scale: 0.5, position: [0.5, 0, 0.2]}}
trajectory: {steps: 3}
cables:
  - name: c
    length: 1.5
    radius: 0.01
    youngs_modulus: 1.0e8
    attachments:
      - {position: [0, 0, 0.5]}
      - name: end
        path:
          - {time: 0, position: [1, 0, 0.5]}
          - {time: 3, position: [1, 0.3, 0.45]}
