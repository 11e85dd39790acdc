# Refused with error_code -21 (FRAME_TRANSFORM_FAILURE): the solver takes base_link poses only.
pose:
  header:
    frame_id: world
  pose:
    position: {x: 0.5, y: 0.0, z: 0.3}
    orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
