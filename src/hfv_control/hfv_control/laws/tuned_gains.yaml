# Written by `python scripts/tune.py` (hfv_campaign.tune): the common tuning protocol's choice,
# the laws' defaults (hfv_control.laws.tuned); the hand-set defaults stay as gain set 'untuned',
# the pairs this run replaced as gain set 'tuned_2026_12_16' (gain_sets).
protocol:
  budget: 32
  n_initial: 16
  margin: 0.05
  growth: {common: 0.5, CL_delta_e: 0.5, CM_alpha: 0.5, c_e: 0.5}
  extremes: [0.6, 1.4]
  points: [nominal, common x0.6, common x1.4, CL_delta_e x0.6, CL_delta_e x1.4, CM_alpha
      x0.6, CM_alpha x1.4, c_e x0.6, c_e x1.4]
  search_seeds: [13, 14, 15]
  engine: batch
training:
  distribution: heldout_40_flyable
  flyable: true
  samples: 32
  seed: 13
  duration: null
  sample_ids: [0, 1, 2, 3, 4, 5, 6, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19,
    20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32]
  sample_seeds: [2293376285, 3405998857, 293663143, 2596603999, 4263328254, 2369840806,
    2553532469, 1554798691, 152503642, 1265573462, 4156150932, 2433837693, 241820785,
    2507779469, 1907063875, 10965571, 3994301041, 554516211, 2954819712, 3628068987,
    2442609503, 1457245681, 547363709, 2045128228, 1698591213, 850781950, 158959844,
    747479986, 1332864086, 3460917773, 3589423576, 378417324]
  wall_s: 136.1
bounds:
  velocity.hb:
    K_V1: [0.1, 3.0, log]
    K_V2: [0.05, 3.0, log]
    eta_V: [0.01, 1.0, log]
  altitude.hb:
    K_h: [0.5, 10.0, log]
    eta_h: [2.5, 250.0, log]
    mu_h: [0.3, 3.0, log]
    omega_d: [1.25, 10.0, log, 7]
  velocity.tbc:
    k_I: [0.05, 3.0, log]
    k_P: [0.1, 3.0, log]
  altitude.tbc:
    k1: [0.3, 3.0, log]
    k2: [0.3, 3.0, log]
    k3: [0.5, 10.0, log]
    k_i: [0.05, 3.0, log]
    omega_d: [1.25, 10.0, log, 7]
laws:
  hb:
    velocity:
      gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 0.935916}
    altitude:
      gains: {K_h: 7.42606, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
  tbc:
    velocity:
      gains: {k_I: 0.0681001, k_P: 0.31592}
    altitude:
      gains: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.0395, omega_d: 10.0}
selection:
  hb:
    best_seed: 13
    adopted: true
    previous: {objective: 25000007.26130751, departed: 25, velocity_mean: 0.5220022238790989,
      altitude_mean: 6.739305287599564}
    seeds:
      13:
        velocity:
          gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 0.935916}
          objective: 20000001.914093953
          departed: 20
          mean_cost: 1.91409395262599
          flown: 32
          refused_by_margin: 22
          wall_s: 326.6
          partner: {K_h: 7.42606, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
        altitude:
          gains: {K_h: 7.42606, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
          objective: 21000012.9395874
          departed: 21
          mean_cost: 12.939587399363518
          flown: 32
          refused_by_margin: 39
          wall_s: 417.6
          partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
        pair: {objective: 20000014.501487754, departed: 20, velocity_mean: 1.91409395262599,
          altitude_mean: 12.587393801659346}
      14:
        velocity:
          gains: {K_V1: 0.631331, K_V2: 0.0603631, eta_V: 0.33054}
          objective: 21000001.70104271
          departed: 21
          mean_cost: 1.7010427117347717
          flown: 32
          refused_by_margin: 11
          wall_s: 288.2
          partner: {K_h: 2.78281, eta_h: 250.0, mu_h: 1.23343, omega_d: 2.5}
        altitude:
          gains: {K_h: 2.78281, eta_h: 250.0, mu_h: 1.23343, omega_d: 2.5}
          objective: 24000013.42287555
          departed: 24
          mean_cost: 13.422875549644232
          flown: 32
          refused_by_margin: 28
          wall_s: 405.2
          partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
        pair: {objective: 21000015.445490744, departed: 21, velocity_mean: 1.7010427117347717,
          altitude_mean: 13.744448032230139}
      15:
        velocity:
          gains: {K_V1: 1.51628, K_V2: 3.0, eta_V: 0.0303506}
          objective: 23000000.480264086
          departed: 23
          mean_cost: 0.4802640862762928
          flown: 32
          refused_by_margin: 7
          wall_s: 266.2
          partner: {K_h: 0.905954, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
        altitude:
          gains: {K_h: 0.905954, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
          objective: 24000016.881905183
          departed: 24
          mean_cost: 16.881905183196068
          flown: 32
          refused_by_margin: 39
          wall_s: 331.6
          partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
        pair: {objective: 23000017.44143598, departed: 23, velocity_mean: 0.4802640862762928,
          altitude_mean: 16.96117189526558}
  tbc:
    best_seed: 15
    adopted: false
    previous: {objective: 16000007.023455895, departed: 16, velocity_mean: 3.2894581891596317,
      altitude_mean: 3.733997706323862}
    seeds:
      13:
        velocity:
          gains: {k_I: 0.0566765, k_P: 1.17758}
          objective: 18000001.466912806
          departed: 18
          mean_cost: 1.4669128060340881
          flown: 32
          refused_by_margin: 11
          wall_s: 221.3
          partner: {k1: 1.03142, k2: 2.53317, k3: 2.26676, k_i: 1.17306, omega_d: 1.76777}
        altitude:
          gains: {k1: 1.03142, k2: 2.53317, k3: 2.26676, k_i: 1.17306, omega_d: 1.76777}
          objective: 19000008.773003165
          departed: 19
          mean_cost: 8.773003164678812
          flown: 32
          refused_by_margin: 160
          wall_s: 297.3
          partner: {k_I: 0.81, k_P: 1.44}
        pair: {objective: 18000010.985352386, departed: 18, velocity_mean: 1.4669128060340881,
          altitude_mean: 9.518439579755068}
      14:
        velocity:
          gains: {k_I: 3.0, k_P: 1.73702}
          objective: 23000000.44368105
          departed: 23
          mean_cost: 0.4436810500919819
          flown: 31
          refused_by_margin: 15
          wall_s: 221.9
          partner: {k1: 1.10056, k2: 2.15694, k3: 1.65446, k_i: 0.502685, omega_d: 1.76777}
        altitude:
          gains: {k1: 1.10056, k2: 2.15694, k3: 1.65446, k_i: 0.502685, omega_d: 1.76777}
          objective: 23000017.05978959
          departed: 23
          mean_cost: 17.059789590537548
          flown: 32
          refused_by_margin: 163
          wall_s: 329.6
          partner: {k_I: 0.81, k_P: 1.44}
        pair: {objective: 23000017.502636366, departed: 23, velocity_mean: 0.4436810500919819,
          altitude_mean: 17.058955311775208}
      15:
        velocity:
          gains: {k_I: 3.0, k_P: 1.72102}
          objective: 18000000.53458052
          departed: 18
          mean_cost: 0.5345805212855339
          flown: 31
          refused_by_margin: 16
          wall_s: 165.9
          partner: {k1: 0.546054, k2: 0.854719, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
        altitude:
          gains: {k1: 0.546054, k2: 0.854719, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
          objective: 18000005.737438016
          departed: 18
          mean_cost: 5.737438015639782
          flown: 32
          refused_by_margin: 177
          wall_s: 364.0
          partner: {k_I: 0.81, k_P: 1.44}
        pair: {objective: 18000006.234305147, departed: 18, velocity_mean: 0.5345805212855339,
          altitude_mean: 5.69972462579608}
gain_sets:
  tuned_2026_12_16:
    hb:
      velocity: {K_V1: 0.569626, K_V2: 3.0, eta_V: 1.0}
      altitude: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.16319, omega_d: 10.0}
    tbc:
      velocity: {k_I: 0.0681001, k_P: 0.31592}
      altitude: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.0395, omega_d: 10.0}
wall_s: 2049.9
