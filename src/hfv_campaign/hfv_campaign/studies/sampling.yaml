# Is delta_e's chattering under the paper's altitude gains (K_h = 50, mu_h = 7) a sampling
# effect? Gain set paper_synthetic (this project's reading; it flies on the rigid plant with
# the model's rates, derivatives: model; with the measured rates it departs) and paper (the
# printed reading: gamma output, lift neglected, model rates; it diverges). The control rate
# (the scenario's rate: the plant steps at the same rate, integrated by `substeps` RK4
# sub-steps per period) from the paper's 100 Hz to 1000 Hz; eq. 60 off (amplitude 0: the
# nominal coefficients exactly) and on; rigid plant, and the flexible one for contrast. A
# third pair flies 100 Hz with 20 sub-steps (the plant integrated as finely as at 1000 Hz, the
# control still at 100 Hz) to tell the control rate from the integration step; a fourth, HB
# at its defaults (K_h 3, mu_h 1.5, measured rates), at 100 and 300 Hz, as a smooth baseline.
# Chattering: delta_e's total variation per second and its RMS above 10 Hz per phase
# (hfv_sim.scoring.chattering), which needs delta_e's trace: only the scalar engine keeps
# it (a batch scores in running sums).
name: sampling
description: the paper's altitude gains at control rates 100-1000 Hz, eq. 60 off/on, rigid and flexible plant
scenario: paper
engine: scalar
seed: 0
samples: 1
plants: [rigid, flexible]
laws:
  - velocity: hb
    altitude: hb
    vary:
      gains.altitude.hb.gain_set: paper_synthetic
      gains.altitude.hb.derivatives: {grid: [model, measured]}
      rate: {grid: [100, 150, 200, 250, 300, 500, 1000]}
      substeps: 2
  - velocity: hb
    altitude: hb
    vary:
      gains.altitude.hb.gain_set: paper
      rate: {grid: [100, 150, 200, 250, 300, 500, 1000]}
      substeps: 2
  - velocity: hb
    altitude: hb
    vary:
      gains.altitude.hb.gain_set: paper_synthetic
      gains.altitude.hb.derivatives: model
      rate: 100
      substeps: 20
  - velocity: hb
    altitude: hb
    vary:
      rate: {grid: [100, 300]}
      substeps: 2
vary:
  uncertainty.amplitude: {grid: [0.0, 0.4]}
figures: sampling
