# Claim 1 (HB tracks better than TBC under uncertainty) over many seeded uncertainty profiles.
# Every realisation (sample) draws, per coefficient of eq. 60's set, its own amplitude
# (factor within +-40 %), frequency and phase; HB and TBC fly the same draws (paired).
# The onset is smoothed over 2 s (uncertainty.ramp) so every factor is continuous at 50 s.
name: robustness
description: HB vs TBC over seeded per-coefficient uncertainty profiles (paper scenario, flexible plant)
scenario: paper
seed: 2026
samples: 200
uncertainty_mode: independent
laws:
  - {velocity: hb, altitude: hb}
  - {velocity: tbc, altitude: tbc}
plants: [flexible]
vary:
  uncertainty.amplitude: {uniform: [0.0, 0.4]}        # per coefficient: C = C0 (1 +- up to 0.4)
  uncertainty.frequency: {uniform: [0.1, 1.0]}        # rad/s (eq. 60: 0.314), periods 6-63 s
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0                               # s
figures: robustness
