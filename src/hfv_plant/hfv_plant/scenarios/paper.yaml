# The paper's experiment (section 4) as this project fixes it. The paper gives the vehicle,
# the gains and eq. 60 but no command profile: the steps below are ours (see
# docs/controllers.md). Units: ft, s; angles in degrees where the key says _deg.
name: paper
description: >-
  Trim at V = 7846.4 ft/s, h = 85000 ft; a 300 ft/s acceleration and a 2000 ft climb in the
  nominal phase, a further 100 ft/s and 1000 ft over 55-95 s while eq. 60 is active (t > 50 s),
  100 s in all.
initial:
  velocity: 7846.4
  altitude: 85000.0
  flight_path_deg: 0.0
rate: 100.0          # plant and control rate, Hz
duration: 100.0      # s
substeps: 2          # RK4 sub-steps per plant period
uncertainty:         # eq. 60: C = C0 (1 + amplitude sin(frequency t)) for t > start
  enabled: true
  start: 50.0
  amplitude: 0.4
  frequency: 0.3141592653589793   # 0.1 pi rad/s
limits:
  Phi_min: 0.05
  Phi_max: 1.5
  delta_e_min_deg: -20.0
  delta_e_max_deg: 20.0
reference:
  velocity:
    order: 2         # smooth-step prefilter: V_ref, V_ref_dot, V_ref_ddot continuous
    steps:
      - {start: 5.0, change: 300.0, duration: 40.0}
      - {start: 55.0, change: 100.0, duration: 40.0}
  altitude:
    order: 4         # h_ref and its first four derivatives continuous
    steps:
      - {start: 5.0, change: 2000.0, duration: 40.0}
      - {start: 55.0, change: 1000.0, duration: 40.0}
laws:
  velocity: hb
  altitude: hb
swaps: []
