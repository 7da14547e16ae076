# Issue 21, docs/questions.md §4: is the synthetic output's nominal C_L^de / c_e ratio what
# breaks HB? The held-out draws of `heldout` (seed 2027, per coefficient within +-40 %, flexible
# plant) flown by HB with the pieces of its altitude channel's nominal model replaced by the
# plant's true ones one at a time: only k's ratio (hb_robust, ratio: true, k_scale: 1), the
# whole altitude model (altitude hb_oracle, velocity hb), both channels' (hb_oracle); and
# hb_robust as judged (k_scale from the ratio margin screen, nominal ratio) and with the true
# ratio under the same k_scale. Every pair's velocity law is HB's unless named.
name: hb_ratio
family: per_coefficient_40
description: HB with its nominal ratio / altitude model / both channels' model replaced by the true one, and hb_robust
scenario: paper
seed: 2027
samples: 200
uncertainty_mode: independent
laws:
  - {velocity: hb, altitude: hb}
  - {velocity: hb, altitude: hb_robust, vary: {gains.altitude.hb_robust.ratio: 'true', gains.altitude.hb_robust.k_scale: 1.0}}
  - {velocity: hb, altitude: hb_oracle}
  - {velocity: hb_oracle, altitude: hb_oracle}
  - {velocity: hb, altitude: hb_robust}
  - {velocity: hb, altitude: hb_robust, vary: {gains.altitude.hb_robust.ratio: 'true'}}
plants: [flexible]
vary:
  uncertainty.amplitude: {uniform: [0.0, 0.4]}
  uncertainty.frequency: {uniform: [0.1, 1.0]}
  uncertainty.phase: {uniform: [0.0, 6.283185307179586]}
  uncertainty.ramp: 2.0
figures: none
