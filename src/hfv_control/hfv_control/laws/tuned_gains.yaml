# Written by `python scripts/tune.py` (hfv_campaign.tune): the common tuning protocol's winners,
# the laws' defaults (hfv_control.laws.tuned); the hand-set defaults stay as gain set 'untuned'.
protocol:
  budget: 48
  n_initial: 24
  margin: 0.05
  extreme_growth: 0.5
  factors: [0.6, 1.0, 1.4]
  seed: 13
  engine: batch
training:
  distribution: robustness
  samples: 8
  seed: 13
  duration: null
  sample_seeds: [2293376285, 3405998857, 293663143, 2596603999, 4263328254, 2369840806,
    2553532469, 2075527813]
bounds:
  velocity.hb:
    K_V1: [0.1, 3.0, log]
    K_V2: [0.05, 3.0, log]
    eta_V: [0.01, 1.0, log]
  altitude.hb:
    K_h: [0.5, 10.0, log]
    eta_h: [2.5, 250.0, log]
    mu_h: [0.3, 3.0, log]
  velocity.tbc:
    k_I: [0.05, 3.0, log]
    k_P: [0.1, 3.0, log]
  altitude.tbc:
    k1: [0.3, 3.0, log]
    k2: [0.3, 3.0, log]
    k3: [0.5, 10.0, log]
    k_i: [0.05, 3.0, log]
laws:
  hb:
    velocity:
      gains: {K_V1: 0.215224, K_V2: 0.05, eta_V: 0.116897}
      objective: 5000002.473659066
      departed: 5
      mean_cost: 2.473659065552056
      flown: 48
      refused_by_margin: 1
      wall_s: 160.7
      partner: {K_h: 3.0, eta_h: 25.0, mu_h: 1.5}
    altitude:
      gains: {K_h: 0.611656, eta_h: 206.455, mu_h: 2.45453}
      objective: 5000011.281413056
      departed: 5
      mean_cost: 11.281413055956364
      flown: 48
      refused_by_margin: 24
      wall_s: 320.5
      partner: {K_V1: 0.215224, K_V2: 0.05, eta_V: 0.116897}
  tbc:
    velocity:
      gains: {k_I: 0.385143, k_P: 0.23852}
      objective: 6000002.899818105
      departed: 6
      mean_cost: 2.8998181046918035
      flown: 48
      refused_by_margin: 3
      wall_s: 164.2
      partner: {k1: 1.0, k2: 1.0, k3: 2.0, k_i: 2.0}
    altitude:
      gains: {k1: 1.00024, k2: 3.0, k3: 2.16654, k_i: 2.71011}
      objective: 5000005.652656561
      departed: 5
      mean_cost: 5.652656560763717
      flown: 48
      refused_by_margin: 30
      wall_s: 154.4
      partner: {k_I: 0.385143, k_P: 0.23852}
wall_s: 799.8
