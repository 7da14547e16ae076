# State of the vehicle after plant step `step` (topic /hfv/state).
# Units follow the paper: ft, s, rad, lbf; generalized modal coordinates as in Parker et al. (2007).
std_msgs/Header header           # stamp: simulation time t = step / rate, s
int64 step                       # plant step index k, -
float64 velocity                 # V, ft/s
float64 altitude                 # h, ft
float64 flight_path_angle        # gamma, rad
float64 pitch                    # theta, rad
float64 pitch_rate               # Q, rad/s
float64 eta1                     # first flexible mode, generalized (ft*slug^0.5 per unit span)
float64 eta1_dot                 # its rate, generalized per s
float64 eta2                     # second flexible mode, generalized (ft*slug^0.5 per unit span)
float64 eta2_dot                 # its rate, generalized per s
float64 angle_of_attack          # alpha = theta - gamma, rad
float64 dynamic_pressure         # qbar = rho V^2 / 2, lbf/ft^2
float64 uncertainty_factor       # common factor of eq. 60 in force at this time, - (1 = nominal)
float64 throttle_applied         # Phi held over the step that led here (after limits; at step 0 the trim's), -
float64 elevator_applied         # delta_e held over the step that led here (after limits; at step 0 the trim's), rad
bool throttle_clipped            # the commanded Phi was outside its limits and was clipped
bool elevator_clipped            # the commanded delta_e was outside its limits and was clipped
# What the vehicle's sensors read at x_k (hfv_plant.sensors, docs/sensors.md): the controllers'
# input under derivatives: measured. Noise-free they equal the true state above (which stays for
# scoring); with the scenario's sensors section they carry its seeded noise and biases.
float64 sensed_specific_force_axial  # a_x, IMU at the c.g., body x (along the thrust line), ft/s^2
float64 sensed_specific_force_normal # a_n, IMU, body normal (up), ft/s^2
float64 sensed_pitch_rate            # Q, rate gyro, rad/s
float64 sensed_pitch_acceleration    # Q_dot, angular accelerometer, rad/s^2
float64 sensed_angle_of_attack       # alpha, air data, rad
float64 sensed_velocity              # V, air data, ft/s
float64 sensed_altitude              # h, air data, ft
float64 sensed_flight_path_angle     # gamma, INS, rad
float64 sensed_pitch                 # theta, INS, rad
