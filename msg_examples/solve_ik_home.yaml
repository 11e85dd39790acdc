# SolveIK request for the home pose, all joints 0: the wrist is straight (theta5 = 0) and the
# elbow stretched. Answered with success true; every solution is valid and WRIST_SINGULAR, a
# representative of the continuum (theta4 + theta6 fixed) that reproduces the pose.
pose:
  header:
    frame_id: base_link
  pose:
    position: {x: 0.6, y: 0.1, z: 0.35}
    orientation: {x: -0.7071067811865476, y: 0.0, z: 0.0, w: 0.7071067811865475}
