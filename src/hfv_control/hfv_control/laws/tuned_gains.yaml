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
    altitude:
      gains: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.671505596
      departed: 7
      mean_cost: 0.6715055955573916
      flown: 47
      refused_by_margin: 35
      wall_s: 1786.0
      partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
    velocity:
      gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.731988314
      departed: 7
      mean_cost: 0.7319883136078715
      flown: 48
      refused_by_margin: 22
      wall_s: 320.7
      partner: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.16319}
  tbc:
    altitude:
      gains: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.0395}
      objective: 5000003.123803988
      departed: 5
      mean_cost: 3.123803988099098
      flown: 48
      refused_by_margin: 26
      wall_s: 899.6
      partner: {k_I: 0.81, k_P: 1.44}
    velocity:
      gains: {k_I: 0.0681001, k_P: 0.31592}
      objective: 4000002.871186727
      departed: 4
      mean_cost: 2.871186727192253
      flown: 47
      refused_by_margin: 1
      wall_s: 991.4
      partner: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.0395}
wall_s: 2108.2
