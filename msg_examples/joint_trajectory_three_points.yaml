# A short JointTrajectory for the dynamics node (rad, rad/s, rad/s^2, s):
#   ros2 topic pub --once /joint_trajectory trajectory_msgs/msg/JointTrajectory "$(cat joint_trajectory_three_points.yaml)"
joint_names: [three_link_joint_1, three_link_joint_2, three_link_joint_3]
points:
  - {positions: [0.0, 0.8, -1.2], velocities: [0.0, 0.0, 0.0], accelerations: [0.5, 0.2, -0.1], time_from_start: {sec: 0, nanosec: 0}}
  - {positions: [0.01, 0.801, -1.2005], velocities: [0.1, 0.02, -0.01], accelerations: [0.5, 0.2, -0.1], time_from_start: {sec: 0, nanosec: 200000000}}
  - {positions: [0.04, 0.804, -1.202], velocities: [0.2, 0.04, -0.02], accelerations: [0.5, 0.2, -0.1], time_from_start: {sec: 0, nanosec: 400000000}}
