# Answered with success false, error_code -31 (NO_IK_SOLUTION), every status OUT_OF_REACH.
pose:
  header:
    frame_id: base_link
  pose:
    position: {x: 3.0, y: 0.0, z: 0.3}
    orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
