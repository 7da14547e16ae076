# Family per_coefficient_40_flyable: the held-out study's distribution (per coefficient
# within +-40 %, seed 2027), kept only where the oracle bound keeps the draw bounded
# (keep: flyable, rejection sampling: hfv_campaign.families.resolve flies the candidate
# draws 0, 1, 2, ... with the bound and keeps the first 200 flyable ones, reproducibly;
# the kept indices are written into the campaign's manifest as sample_ids).
name: heldout_40_flyable
family: per_coefficient_40_flyable
description: HB vs TBC, tuned defaults, 200 flyable held-out per-coefficient draws within +-40 %
scenario: paper
seed: 2027
samples: 200
keep: flyable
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
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: robustness
