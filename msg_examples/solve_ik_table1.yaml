# SolveIK request: the tool pose of the paper's Table 1 configuration
# (10, 45, -60, -30, 45, 30) deg on the default 6-link arm; m and a unit quaternion. Answered
# with success true and eight solutions: the paper's four (valid, OK), then the four with the
# wrist flipped (OUT_OF_REACH for this pose).
#   ros2 service call /solve_ik robot_kinematics_msgs/srv/SolveIK "$(cat solve_ik_table1.yaml)"
pose:
  header:
    frame_id: base_link
  pose:
    position: {x: 0.5185019020067693, y: 0.16322737917861907, z: 0.34136125590235195}
    orientation: {x: -0.609540151486554, y: 0.6151916804750768, z: 0.1710100716628343, w: 0.4698463103929544}
