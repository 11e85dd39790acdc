# Rejected by the dynamics node with a logged reason: "elbow" is not one of its joints.
joint_names: [three_link_joint_1, three_link_joint_2, elbow]
points:
  - {positions: [0.0, 0.8, -1.2], velocities: [0.0, 0.0, 0.0], accelerations: [0.0, 0.0, 0.0], time_from_start: {sec: 0, nanosec: 0}}
