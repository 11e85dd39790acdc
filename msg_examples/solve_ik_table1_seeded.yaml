# SolveIK request with a seed (rad): "nearest" in the response names the solution closest to it.
pose:
  header:
    frame_id: base_link
  pose:
    position: {x: 0.5185019020067693, y: 0.16322737917861907, z: 0.34136125590235195}
    orientation: {x: -0.609540151486554, y: 0.6151916804750768, z: 0.1710100716628343, w: 0.4698463103929544}
seed:
  name: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6]
  position: [-2.9, 2.3, 1.0, 0.5, 2.4, -2.6]
