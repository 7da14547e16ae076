# Claim 3 (Remark 3: stable for any positive K_V1): a grid over HB's (K_V1, K_V2) and the
# corresponding TBC velocity gains (k_P, k_I), from small positive values to past the paper's
# (HB 0.5, 0.8; TBC 1.44, 0.81), on the flexible and the rigid plant, paper scenario with eq. 60.
name: stability_velocity
description: velocity-gain grids, HB (K_V1, K_V2) and TBC (k_P, k_I), flexible and rigid plant
scenario: paper
seed: 0
samples: 1
plants: [flexible, rigid]
laws:
  - velocity: hb
    altitude: hb
    vary:
      gains.velocity.hb.K_V1: {logspace: [0.05, 5.0, 5]}
      gains.velocity.hb.K_V2: {logspace: [0.05, 5.0, 5]}
  - velocity: tbc
    altitude: tbc
    vary:
      gains.velocity.tbc.k_P: {logspace: [0.05, 5.0, 5]}
      gains.velocity.tbc.k_I: {logspace: [0.05, 5.0, 5]}
figures: stability
