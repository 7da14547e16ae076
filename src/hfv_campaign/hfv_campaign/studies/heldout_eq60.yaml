# Family eq60: eq. 60's own form, one common factor C = C0 (1 + a sin(w t + p)) on every
# coefficient, with a random amplitude a U[0, 0.4], frequency w U[0.1, 1] rad/s (eq. 60's
# 0.314 inside) and phase p, and its onset on a 5-point grid 40-60 s (2 s ramp): 40 draws x 5
# onsets = 200 realisations per law, paired, flexible plant, seed 2027. The onset is a grid,
# not a uniform draw, because the score splits its phases at the onset and the batched engine
# flies one batch per onset (a uniform onset would fly every run alone).
name: heldout_eq60
family: eq60
description: HB vs TBC, tuned defaults, eq. 60's common factor with random amplitude, frequency, phase and onset
scenario: paper
seed: 2027
samples: 40
uncertainty_mode: common
laws:
  - {velocity: hb, altitude: hb}
  - {velocity: tbc, altitude: tbc}
  # this project's extension (laws/hb_robust.py): HB's altitude law, k from the ratio margin
  # screen, HB's velocity law; HB's tuned gains (docs/controllers.md, 'hb_robust')
  - {velocity: hb, altitude: hb_robust}
plants: [flexible]
vary:
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.start: {grid: [40.0, 45.0, 50.0, 55.0, 60.0]}
  uncertainty.ramp: 2.0
figures: robustness
