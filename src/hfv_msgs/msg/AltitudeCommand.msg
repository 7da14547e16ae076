# Elevator command of the altitude channel (topic /hfv/altitude/command).
std_msgs/Header header           # stamp: simulation time of the state it answers, s
int64 step                       # the state step this command answers, -
float64 elevator                 # delta_e, rad (before the plant's limits)
string law                       # name of the law that computed it (e.g. hb, tbc)
bool saturated                   # the law's output was outside the actuator limits
float64 tracking_error           # h - h_ref, ft
float64 flight_path_error        # e_h = gamma - gamma_d, rad
float64 flight_path_command      # gamma_d, rad
bool flight_path_command_clipped # the arcsin argument of gamma_d was clipped to its domain
float64 error_function           # E_h of eq. 35 (HB) or the law's own sliding variable, rad/s^2
float64 pseudo_control           # v_h, commanded third derivative of gamma (HB), rad/s^3
float64 adaptive_estimate        # phi_hat_h, estimate of ||W_h*||^2, - (0 for laws without one)
float64 compute_time             # wall time of this control step, s
string publisher_gid             # the publishing endpoint's GID (16 bytes, hex) as the ROS graph shows it: the plant's identity check (docs/graph.md)
