# The scorecard's quick suite (hfv_campaign.scorecard, for CI and tests): 4 draws of the
# held-out distribution (per-coefficient amplitude, frequency and phase, 2 s onset ramp), 20 s
# of the paper scenario with eq. 60 from 5 s, so that the uncertain phase has 15 s. The
# scorecard replaces the law pairs with the laws it scores.
name: scorecard_quick
description: 4 held-out-like draws, 20 s, eq. 60 from 5 s (the scorecard's quick suite)
scenario: paper
seed: 2028
samples: 4
duration: 20.0
uncertainty_mode: independent
laws:
  - {velocity: hb, altitude: hb}
  - {velocity: tbc, altitude: tbc}
plants: [flexible]
vary:
  uncertainty.start: 5.0
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: none
