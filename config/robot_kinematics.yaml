# Parameters of the robot_kinematics nodes (ROS 2 params-file form).
# Units: m, rad, s, kg, kg m^2, m/s^2 (REP 103); frames follow REP 105.
ik_service_node:
  ros__parameters:
    base_frame: base_link          # requests in another frame are refused (no tf lookups)
    joint_names: [joint_1, joint_2, joint_3, joint_4, joint_5, joint_6]
    # 6-link DH lengths, m (SPEC 1; the paper prints none, l2 == l3 for Table 1)
    l1: 0.35                       # shoulder height above the base
    l2: 0.25                       # upper arm
    l3: 0.25                       # forearm
    l4: 0.10                       # joint 4 to the wrist point
    le: 0.10                       # wrist point to the tool point
    joint_limits_enabled: false    # true: solutions outside the limits are JOINT_LIMIT
    lower_limits: [-3.141592653589793, -3.141592653589793, -3.141592653589793, -3.141592653589793, -3.141592653589793, -3.141592653589793]  # rad
    upper_limits: [3.141592653589793, 3.141592653589793, 3.141592653589793, 3.141592653589793, 3.141592653589793, 3.141592653589793]  # rad
    wrap_angles: true              # (-pi, pi]; false keeps the raw branch values

# The 3-link arm's model (geometry, point masses, rotor inertias, gravity, joint names):
# published as robot_description, which trajectory_node and dynamics_node both follow.
description_node:
  ros__parameters:
    joint_names: [three_link_joint_1, three_link_joint_2, three_link_joint_3]
    lengths: [0.0, 0.4, 0.336]     # l1 (shoulder height), l2, l3, m; paper Table 2
    masses: [20.0, 6.6, 7.5]       # kg, point masses at the link ends; paper Table 2
    actuator_inertias: [5.654609, 2.004699, 0.8237586]  # kg m^2, reflected to the joints
    gravity: 9.81                  # m/s^2 along -z

trajectory_node:
  ros__parameters:
    base_frame: base_link
    start: [0.4, -0.25, 0.0]       # P1, m, base frame
    end: [0.4, 0.25, 0.5]          # P2, m, base frame
    peak_speed: 0.5                # m/s
    profile: quintic               # quintic | trapezoid
    period: 0.01                   # sample period, s
    elbow: up                      # up (theta3 <= 0) | down
    torque_limits: [0.0, 0.0, 0.0] # largest |torque| of joints 1..3, N m; all 0: none
    fastest: false                 # true: the highest peak speed within torque_limits

dynamics_node:
  ros__parameters:
    playback_rate: 1.0             # joint_torques pace: 1 real time; 2 twice as fast; 0 at once
    loop_playback: false           # true: replay the last trajectory, stamped anew (RViz)
    max_points: 100000             # largest accepted trajectory
    max_name_length: 256           # longest accepted frame id or joint name, characters
    max_playback_duration: 3600.0  # longest accepted playback, s
