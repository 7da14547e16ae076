# Issue 13's verdict: HB and TBC with their tuned defaults (laws/tuned_gains.yaml, chosen by
# the common protocol of `python scripts/tune.py` on 8 training realisations drawn with seed
# 13) judged on 200 held-out realisations of the same distribution (the robustness study's:
# per-coefficient amplitude, frequency and phase, 2 s onset ramp) drawn with seed 2027,
# whose sample seeds are disjoint from the training set's (tests/test_claims.py). Both laws
# fly every draw (paired), and so do their oracle versions (hb_oracle, tbc_oracle); flexible
# plant. `python scripts/claims.py DIR` reads the claims (of hb and tbc).
name: heldout
family: per_coefficient_40
description: HB vs TBC, tuned defaults, 200 held-out realisations (paper scenario, flexible plant)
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
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: robustness
