# Mesh bodies whose files are missing or truncated, and a waypoint CSV with a bad number.
robot:
  joints: [{d: 0.5}, {a: 0.3}]
trajectory: {csv: broken.csv, steps: 4}
bodies:
  - {name: missing, mesh: {file: none.stl}}
  - {name: truncated, mesh: {file: truncated.stl}}
  - {name: fine, link: 2, mesh: {file: cube_binary.stl, scale: 0.1}}
cables:
  - {length: 1.2, radius: 0.01, youngs_modulus: 1.0e8,
     attachments: [{position: [0, 0, 1]}, {link: 2, position: [0, 0, 0.1]}]}
