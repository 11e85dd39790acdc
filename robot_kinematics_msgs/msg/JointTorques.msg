# Joint torques of the 3-link arm split into the terms of the paper's eq. 3.3, N m.
# Each array holds one value per joint, in the order of joint_names; total is their sum.

std_msgs/Header header      # stamp: the trajectory's start + time_from_start of the point
string[] joint_names

float64[] effective_inertia  # D_ii qdd_i
float64[] coupling_inertia   # sum_{j != i} D_ij qdd_j
float64[] actuator_inertia   # Ia_i qdd_i
float64[] centripetal        # sum_j D_ijj qd_j^2
float64[] coriolis           # sum_{j < k} D_ijk qd_j qd_k
float64[] gravity            # D_i
float64[] total
