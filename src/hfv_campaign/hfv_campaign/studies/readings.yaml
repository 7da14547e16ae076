# Why does HB depart on measured rates where it flew on model-predicted ones (docs/verdict.md,
# docs/questions.md §4)? The held-out draws of the verdict (seed 2027, 200 realisations of the
# robustness distribution) flown by both laws with their tuned gains, each law's altitude rates
# read both ways (gains.altitude.<law>.derivatives: measured, the default, and model); flexible
# plant. The figure bins the runs by the largest C_L^de / c_e ratio their draws reach (the
# synthetic output's gain k is the nominal ratio) and draws the sampled loop's max Re s against
# C_L^de alone (hfv_sim.stability); two more pairs per law fly the measured reading with the
# derivative observers' bandwidth omega_d at 5 and 20 rad/s (the default 10 is the first pair's).
name: readings
description: HB and TBC, tuned gains, altitude rates measured and model-predicted (and omega_d 5, 20), 200 held-out realisations
scenario: paper
seed: 2027
samples: 200
uncertainty_mode: independent
laws:
  - {velocity: hb, altitude: hb, vary: {gains.altitude.hb.derivatives: {grid: [measured, model]}}}
  - {velocity: tbc, altitude: tbc, vary: {gains.altitude.tbc.derivatives: {grid: [measured, model]}}}
  - {velocity: hb, altitude: hb, vary: {gains.altitude.hb.omega_d: {grid: [5.0, 20.0]}}}
  - {velocity: tbc, altitude: tbc, vary: {gains.altitude.tbc.omega_d: {grid: [5.0, 20.0]}}}
plants: [flexible]
vary:
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: readings
