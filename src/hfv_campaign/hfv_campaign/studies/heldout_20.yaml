# Family per_coefficient_20: the held-out study's draws (seed 2027, 200 realisations, paired,
# flexible plant) within +-20 % instead of +-40 %: every coefficient of eq. 60's set its own
# amplitude U[0, 0.2], frequency U[0.1, 1] rad/s and phase, 2 s onset ramp at 50 s.
name: heldout_20
family: per_coefficient_20
description: HB vs TBC, tuned defaults, 200 held-out per-coefficient draws within +-20 %
scenario: paper
seed: 2027
samples: 200
uncertainty_mode: independent
laws:
  - {velocity: hb, altitude: hb}
  - {velocity: tbc, altitude: tbc}
  # their oracle versions (laws/oracle.py): the same laws and gains on the plant's true model
  - {velocity: hb_oracle, altitude: hb_oracle}
  - {velocity: tbc_oracle, altitude: tbc_oracle}
  # this project's extension (laws/hb_robust.py): HB's altitude law, k from the ratio margin
  # screen, HB's velocity law; HB's tuned gains (docs/controllers.md, 'hb_robust')
  - {velocity: hb, altitude: hb_robust}
plants: [flexible]
vary:
  uncertainty.amplitude: {uniform: [0.0, 0.2]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: robustness
