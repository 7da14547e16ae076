# Throttle command of the velocity channel (topic /hfv/velocity/command).
std_msgs/Header header           # stamp: simulation time of the state it answers, s
int64 step                       # the state step this command answers, -
float64 throttle                 # Phi, fuel equivalence ratio, - (before the plant's limits)
string law                       # name of the law that computed it (e.g. hb, tbc)
bool saturated                   # the law's output was outside the actuator limits
float64 tracking_error           # V - V_ref, ft/s
float64 integral_error           # integral of (V - V_ref) dt, ft
float64 pseudo_control           # v_V, the commanded dV/dt, ft/s^2
float64 adaptive_estimate        # phi_hat_V, estimate of ||W_V*||^2, - (0 for laws without one)
float64 compute_time             # wall time of this control step, s
string publisher_gid             # the publishing endpoint's GID (16 bytes, hex) as the ROS graph shows it: the plant's identity check (docs/graph.md)
