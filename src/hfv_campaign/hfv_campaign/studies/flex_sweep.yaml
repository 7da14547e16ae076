# How far the HB altitude gain limit and the HB-vs-TBC verdict depend on the flexible-mode
# data, which are placeholders (hfv_plant/model_data.json, flexible.status): both inertial
# couplings psi_i scaled by plant.psi_scale (0.5-2) and the second mode's frequency omega2 by
# plant.omega2_scale (0.7-1.5; 37.7-80.9 rad/s) (hfv_plant.params.ModelParams.scaled_flexible).
# Per cell: HB flown on a K_h grid (mu_h at its default 1.5) and TBC at its defaults, both with
# their rates measured (the default: notches at the shipped bending frequencies, observers) and
# predicted by the model, paper scenario with eq. 60; the figure adds each cell's largest K_h
# (and mu_h) at which the sampled closed loop at trim is stable
# (hfv_sim.stability.largest_stable_gain). The laws keep the nominal model (and notch
# frequencies) of the shipped data, as a controller designed on wrong flexible data would.
name: flex_sweep
description: the placeholder flexible data scaled (psi_i 0.5-2x, omega2 0.7-1.5x) against HB's K_h limit and HB vs TBC
scenario: paper
seed: 0
samples: 1
plants: [flexible]
laws:
  - velocity: hb
    altitude: hb
    vary:
      gains.altitude.hb.K_h: {grid: [1.0, 2.0, 3.0, 5.0, 10.0, 20.0]}
      gains.altitude.hb.derivatives: {grid: [measured, model]}
  - velocity: tbc
    altitude: tbc
    vary:
      gains.altitude.tbc.derivatives: {grid: [measured, model]}
vary:
  plant.psi_scale: {grid: [0.5, 0.71, 1.0, 1.41, 2.0]}
  plant.omega2_scale: {grid: [0.7, 1.0, 1.5]}
figures: flex_sweep
