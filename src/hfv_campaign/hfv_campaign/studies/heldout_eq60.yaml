# Family eq60: eq. 60's own form, one common factor C = C0 (1 + a sin(w t + p)) on every
# coefficient, with a random amplitude a U[0, 0.4], frequency w U[0.1, 1] rad/s (eq. 60's
# 0.314 inside), phase p U[0, 2 pi] and onset U[40, 60] s (2 s ramp): 200 realisations, each
# law and its oracle version on every one (paired), flexible plant, seed 2027. Each run's
# score splits its phases at its own onset; the batched engine flies the drawn onsets in one
# batch (hfv_sim.batch; tests/test_campaign.py, test_drawn_onsets_share_one_batch_per_plant).
name: heldout_eq60
family: eq60
description: HB vs TBC, tuned defaults, eq. 60's common factor with random amplitude, frequency, phase and onset
scenario: paper
seed: 2027
samples: 200
uncertainty_mode: common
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
  uncertainty.start: {uniform: [40.0, 60.0]}
  uncertainty.ramp: 2.0
figures: robustness
