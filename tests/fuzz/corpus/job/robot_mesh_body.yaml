# A two-joint arm carrying an STL box (cube.stl, 1 m edge, scaled to 200 mm); the second clamp
# sits inside it, so validate warns that the clamp holds its cable inside a body.
name: mesh body on a link
units: {angle: deg, length: mm}
robot:
  base: {position: [0, 0, 100], rpy: [0, 0, 90]}
  tool: {position: [0, 0, 50]}
  joints:
    - {name: J1, d: 500, limits: [-90, 90], max_speed: 90}
    - {name: J2, type: prismatic, a: 300, alpha: 90, theta: 10, sign: -1, offset: 20,
       limits: [0, 500]}
bodies:
  - {name: floor, plane: {normal: [0, 0, 1]}}
  - {name: block, link: 1, mesh: {file: cube.stl, scale: 200, position: [0, 0, -200],
                                  rpy: [0, 0, 45]}}
trajectory:
  interpolation: spline
  waypoints:
    - {time: 0, joints: [0, 100]}
    - {time: 1, joints: [30, 150]}
    - {time: 2, joints: [45, 200]}
  steps: 8
  max_joint_increment: 5
cables:
  - name: hose
    length: 2000
    radius: 10
    axial_stiffness: 1.0e5
    bending_stiffness: 2.0
    weight_per_length: 5
    elements: 12
    attachments:
      - {name: pin, link: 1, position: [0, -80, -200]}
      - {name: inside, link: 1, position: [0, 0, -200], tangent: [0, 0, 1], s: 600}
      - {name: tip, link: 2, position: [0, 0, 100], tangent: [0, 0, 1]}
    contact: {bodies: all}
    limits: {min_bend_radius: 10d, max_tautness: off}
limits: {min_bend_radius: 10d, max_clamp_force: 100}
render: {views: [iso, top, front, side], every: 2, width: 64, height: 48, supersample: 1,
         field: bend_utilisation, show_frames: true,
         camera: {eye: [2000, -2000, 1500], target: [0, 0, 300], up: [0, 0, 1], fov: 30}}
