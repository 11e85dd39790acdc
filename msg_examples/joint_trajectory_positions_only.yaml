# Positions only: the dynamics node derives velocities and accelerations by second-order
# finite differences (numpy.gradient) and logs that it did.
joint_names: [three_link_joint_1, three_link_joint_2, three_link_joint_3]
points:
  - {positions: [0.0, 0.8, -1.2], time_from_start: {sec: 0, nanosec: 0}}
  - {positions: [0.01, 0.801, -1.2005], time_from_start: {sec: 0, nanosec: 200000000}}
  - {positions: [0.04, 0.804, -1.202], time_from_start: {sec: 0, nanosec: 400000000}}
  - {positions: [0.09, 0.809, -1.2045], time_from_start: {sec: 0, nanosec: 600000000}}
