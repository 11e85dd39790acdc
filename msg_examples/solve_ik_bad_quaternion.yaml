# Refused with error_code -16 (INVALID_GOAL_CONSTRAINTS): the quaternion has norm 0.
pose:
  header:
    frame_id: base_link
  pose:
    position: {x: 0.5, y: 0.0, z: 0.3}
    orientation: {x: 0.0, y: 0.0, z: 0.0, w: 0.0}
