# The per-term joint torques of a whole trajectory, in one message (latched on
# joint_torque_profile): every point of the current trajectory and nothing older.
# Terms of the paper's eq. 3.3, N m.

std_msgs/Header header        # stamp: the trajectory's start (its header stamp, or receipt)
string[] joint_names

float64[] time_from_start     # s, one per point

# Row-major arrays of len(time_from_start) x len(joint_names): the value of point k and
# joint j is at index k * len(joint_names) + j.
float64[] effective_inertia   # D_ii qdd_i
float64[] coupling_inertia    # sum_{j != i} D_ij qdd_j
float64[] actuator_inertia    # Ia_i qdd_i
float64[] centripetal         # sum_j D_ijj qd_j^2
float64[] coriolis            # sum_{j < k} D_ijk qd_j qd_k
float64[] gravity             # D_i
float64[] total
