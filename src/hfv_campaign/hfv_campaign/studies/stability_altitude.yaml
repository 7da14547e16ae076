# Claim 3 (Remark 3: stable for any positive K_h): a grid over HB's (K_h, mu_h), from small
# positive values to past the paper's (50, 7; this project's defaults 3, 1.5), and over TBC's
# corresponding gains: k3, the gain of the last stage (the error that delta_e acts on, as K_h
# on E_h) and k1, the flight-path error gain (the outer bandwidth, as mu_h); flexible and
# rigid plant, paper scenario with eq. 60.
name: stability_altitude
description: altitude-gain grids, HB (K_h, mu_h) and TBC (k3, k1), flexible and rigid plant
scenario: paper
seed: 0
samples: 1
plants: [flexible, rigid]
laws:
  - velocity: hb
    altitude: hb
    vary:
      gains.altitude.hb.K_h: {logspace: [0.3, 100.0, 5]}
      gains.altitude.hb.mu_h: {logspace: [0.3, 10.0, 5]}
  - velocity: tbc
    altitude: tbc
    vary:
      gains.altitude.tbc.k3: {logspace: [0.3, 100.0, 5]}
      gains.altitude.tbc.k1: {logspace: [0.3, 10.0, 5]}
figures: stability
