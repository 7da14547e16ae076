# The held-out verdict again with the gains as they were before the common tuning protocol
# (each law's gain set `untuned`, written out: HB's paper gains except K_h = 3, mu_h = 1.5 on
# the flexible plant; TBC's hand-ranked gains; the observers' omega_d = 10, tuned since issue
# 21), on the same 200 draws as heldout.yaml.
name: heldout_untuned
family: per_coefficient_40
description: HB vs TBC, gains before tuning, the 200 held-out realisations of heldout.yaml
scenario: paper
seed: 2027
samples: 200
uncertainty_mode: independent
laws:
  - velocity: hb
    altitude: hb
    vary: {gains.velocity.hb.K_V1: 0.5, gains.velocity.hb.K_V2: 0.8, gains.velocity.hb.eta_V: 0.1,
           gains.altitude.hb.K_h: 3.0, gains.altitude.hb.mu_h: 1.5, gains.altitude.hb.eta_h: 25.0,
           gains.altitude.hb.omega_d: 10.0}
  - velocity: tbc
    altitude: tbc
    vary: {gains.velocity.tbc.k_P: 1.44, gains.velocity.tbc.k_I: 0.81, gains.altitude.tbc.k1: 1.0,
           gains.altitude.tbc.k2: 1.0, gains.altitude.tbc.k3: 2.0, gains.altitude.tbc.k_i: 2.0,
           gains.altitude.tbc.omega_d: 10.0}
plants: [flexible]
vary:
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: robustness
