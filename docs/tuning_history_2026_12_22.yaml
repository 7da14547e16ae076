hb:
  13:
    altitude:
      gains: {K_h: 7.42606, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
      objective: 21000012.9395874
      departed: 21
      mean_cost: 12.939587399363518
      flown: 32
      refused_by_margin: 39
      wall_s: 417.6
      partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
      history:
      - gains: {K_h: 2.55989, eta_h: 165.148, mu_h: 2.39638, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5663}
        stage: initial
      - gains: {K_h: 0.611733, eta_h: 5.90256, mu_h: 1.02649, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0581, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0742}
        stage: initial
      - gains: {K_h: 5.24316, eta_h: 113.871, mu_h: 1.10725, omega_d: 1.25}
        objective: 30000029.690586712
        modes: {nominal: -0.0833, common x0.6: 0.3312, common x1.4: -0.0833, CL_delta_e x0.6: -0.0705,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0835, CM_alpha x1.4: -0.0308,
          c_e x0.6: 0.474, c_e x1.4: -0.0834}
        stage: initial
      - gains: {K_h: 4.01393, eta_h: 210.343, mu_h: 0.51967, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0022, common x1.4: -0.0045, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 1.0223}
        stage: initial
      - gains: {K_h: 1.16501, eta_h: 18.7083, mu_h: 0.714503, omega_d: 5.0}
        objective: 27000040.93873761
        modes: {nominal: -0.0833, common x0.6: 0.1161, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0666, CM_alpha x0.6: -0.0816, CM_alpha x1.4: -0.0848,
          c_e x0.6: 0.1776, c_e x1.4: -0.0826}
        stage: initial
      - gains: {K_h: 3.09677, eta_h: 70.5525, mu_h: 0.378428, omega_d: 5.0}
        objective: 29000061.414662283
        modes: {nominal: -0.0831, common x0.6: -0.0727, common x1.4: -0.0832, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 0.1707, CM_alpha x0.6: -0.0778, CM_alpha x1.4: -0.0914,
          c_e x0.6: 0.0477, c_e x1.4: -0.0809}
        stage: initial
      - gains: {K_h: 1.76521, eta_h: 29.3112, mu_h: 2.98424, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.5308}
        stage: initial
      - gains: {K_h: 6.11332, eta_h: 8.17655, mu_h: 1.93298, omega_d: 1.25}
        objective: 24000014.63659878
        modes: {nominal: -0.0833, common x0.6: 0.3854, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3279, CM_alpha x0.6: -0.0834, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2969, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_h: 0.587882, eta_h: 50.6889, mu_h: 0.709289, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.021, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.5178}
        stage: initial
      - gains: {K_h: 1.33577, eta_h: 6.72551, mu_h: 0.599786, omega_d: 7.07107}
        objective: 28000041.687965803
        modes: {nominal: -0.0832, common x0.6: 0.0041, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.3471, CM_alpha x0.6: -0.0806, CM_alpha x1.4: -0.086,
          c_e x0.6: 0.1152, c_e x1.4: -0.0822}
        stage: initial
      - gains: {K_h: 2.22242, eta_h: 36.5618, mu_h: 1.62669, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4766, common x1.4: 0.5915}
        stage: initial
      - gains: {K_h: 3.67921, eta_h: 103.276, mu_h: 0.848331, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2797, common x1.4: 0.1912, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7763}
        stage: initial
      - gains: {K_h: 0.890459, eta_h: 13.1833, mu_h: 0.416884, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0831, common x0.6: 0.2046, common x1.4: -0.0832, CL_delta_e x0.6: 0.0175,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.075, CM_alpha x1.4: 0.2115,
          c_e x0.6: 0.5129}
        stage: initial
      - gains: {K_h: 8.96897, eta_h: 3.19781, mu_h: 0.33714, omega_d: 2.5}
        objective: 31000007.233560614
        modes: {nominal: -0.0831, common x0.6: 0.12, common x1.4: -0.0832, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.0812, CM_alpha x1.4: -0.0849,
          c_e x0.6: 0.26, c_e x1.4: -0.0823}
        stage: initial
      - gains: {K_h: 7.08647, eta_h: 4.37772, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000013.13766454
        modes: {nominal: -0.0833, common x0.6: 0.3976, common x1.4: 0.0045, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4729, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2841, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_h: 0.86224, eta_h: 19.3913, mu_h: 2.10249, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4544, common x1.4: 0.3927, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.9094}
        stage: initial
      - gains: {K_h: 3.42983, eta_h: 41.3812, mu_h: 2.46595, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4999, common x1.4: 0.3926, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.5559}
        stage: initial
      - gains: {K_h: 0.820843, eta_h: 30.9669, mu_h: 1.28684, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3531, common x1.4: 0.0035, CL_delta_e x0.6: -0.006,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: 0.0309,
          c_e x0.6: 0.5146}
        stage: initial
      - gains: {K_h: 0.536356, eta_h: 7.26905, mu_h: 0.317404, omega_d: 3.53553}
        objective: 31000053.348857947
        modes: {nominal: -0.0824, common x0.6: 0.0904, common x1.4: -0.0831, CL_delta_e x0.6: -0.0818,
          CL_delta_e x1.4: -0.0828, CM_alpha x0.6: -0.0469, CM_alpha x1.4: 0.0931,
          c_e x0.6: 0.4364, c_e x1.4: -0.0393}
        stage: initial
      - gains: {K_h: 1.39143, eta_h: 106.593, mu_h: 1.24858, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0052, common x1.4: 0.1998, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.0924}
        stage: initial
      - gains: {K_h: 9.15133, eta_h: 59.8263, mu_h: 0.57154, omega_d: 1.76777}
        objective: 31000004.879325435
        modes: {nominal: -0.0833, common x0.6: 0.2456, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0835, CM_alpha x1.4: -0.0831,
          c_e x0.6: 0.4023, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_h: 0.698777, eta_h: 8.76278, mu_h: 0.516107, omega_d: 2.5}
        objective: 31000016.479300313
        modes: {nominal: -0.0832, common x0.6: 0.1938, common x1.4: -0.0833, CL_delta_e x0.6: -0.0646,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0773, CM_alpha x1.4: 0.0735,
          c_e x0.6: 0.4565, c_e x1.4: -0.0807}
        stage: initial
      - gains: {K_h: 2.25415, eta_h: 11.0915, mu_h: 0.416734, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0831, common x0.6: -0.0828, common x1.4: -0.0832, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 0.5533}
        stage: initial
      - gains: {K_h: 5.80092, eta_h: 3.10436, mu_h: 1.71492, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5582}
        stage: initial
      - gains: {K_h: 2.068, eta_h: 187.682, mu_h: 0.871938, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1814, common x1.4: 0.1223, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0178}
        stage: initial
      - gains: {K_h: 5.22272, eta_h: 3.74026, mu_h: 0.815815, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1792, common x1.4: 0.4023, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.3659}
        stage: initial
      - gains: {K_h: 1.12125, eta_h: 144.511, mu_h: 0.376546, omega_d: 2.5}
        objective: 31000024.02756311
        modes: {nominal: -0.083, common x0.6: 0.1579, common x1.4: -0.0832, CL_delta_e x0.6: -0.0828,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.073, CM_alpha x1.4: 0.0391,
          c_e x0.6: 0.4392, c_e x1.4: -0.0787}
        stage: initial
      - gains: {K_h: 4.11523, eta_h: 51.2871, mu_h: 2.87006, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.8819}
        stage: initial
      - gains: {K_h: 1.04956, eta_h: 85.5405, mu_h: 0.665185, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.078, common x0.6: 0.2726, common x1.4: -0.0833, CL_delta_e x0.6: 0.0817,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0808, CM_alpha x1.4: 0.274,
          c_e x0.6: 0.5598}
        stage: initial
      - gains: {K_h: 2.78868, eta_h: 22.1829, mu_h: 0.985469, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0951, common x1.4: 0.3871, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 3.004}
        stage: initial
      - gains: {K_h: 1.73207, eta_h: 5.16999, mu_h: 1.52343, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3905, common x1.4: 0.602}
        stage: initial
      - gains: {K_h: 8.1908, eta_h: 15.498, mu_h: 1.97983, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5404}
        stage: initial
      - gains: {K_h: 0.733445, eta_h: 6.62711, mu_h: 0.313968, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0826, common x0.6: 0.1671, common x1.4: -0.0831, CL_delta_e x0.6: 0.007,
          CL_delta_e x1.4: -0.0828, CM_alpha x0.6: -0.0494, CM_alpha x1.4: 0.2465,
          c_e x0.6: 0.5244}
        stage: initial
      - gains: {K_h: 1.14829, eta_h: 72.4377, mu_h: 0.573226, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0151, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.7167}
        stage: initial
      - gains: {K_h: 7.07542, eta_h: 54.7963, mu_h: 0.668626, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0863, common x1.4: 0.3216, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.5187}
        stage: initial
      - gains: {K_h: 3.93727, eta_h: 22.9801, mu_h: 2.08935, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.1033}
        stage: initial
      - gains: {K_h: 2.42698, eta_h: 41.3002, mu_h: 1.24116, omega_d: 2.5}
        objective: 24000014.298239093
        modes: {nominal: -0.0833, common x0.6: 0.3979, common x1.4: 0.2395, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3865, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3513, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_h: 8.92174, eta_h: 14.9768, mu_h: 0.432259, omega_d: 1.25}
        objective: 31000014.67549968
        modes: {nominal: -0.0833, common x0.6: 0.2208, common x1.4: -0.0832, CL_delta_e x0.6: -0.0313,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0824, CM_alpha x1.4: 0.125,
          c_e x0.6: 0.4855, c_e x1.4: -0.0734}
        stage: initial
      - gains: {K_h: 3.09642, eta_h: 26.5002, mu_h: 2.47606, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4984, common x1.4: 0.39, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.461}
        stage: initial
      - gains: {K_h: 2.03686, eta_h: 5.3442, mu_h: 0.495303, omega_d: 3.53553}
        objective: 31000006.952546004
        modes: {nominal: -0.0832, common x0.6: 0.1351, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.08, CM_alpha x1.4: -0.0867,
          c_e x0.6: 0.2737, c_e x1.4: -0.0819}
        stage: initial
      - gains: {K_h: 0.527746, eta_h: 138.091, mu_h: 0.979122, omega_d: 3.53553}
        objective: 28000027.408801455
        modes: {nominal: -0.0833, common x0.6: 0.2323, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0822, CM_alpha x1.4: -0.0843,
          c_e x0.6: 0.3214, c_e x1.4: -0.0828}
        stage: initial
      - gains: {K_h: 0.673681, eta_h: 12.1501, mu_h: 0.845859, omega_d: 3.53553}
        objective: 30000034.989566952
        modes: {nominal: -0.0833, common x0.6: 0.2155, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0818, CM_alpha x1.4: -0.0846,
          c_e x0.6: 0.3352, c_e x1.4: -0.0827}
        stage: initial
      - gains: {K_h: 7.08647, eta_h: 4.37772, mu_h: 1.40576, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4421, common x1.4: 0.3205, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.589}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 4.37772, mu_h: 1.40576, omega_d: 1.25}
        objective: 26000023.45767719
        modes: {nominal: -0.0833, common x0.6: 0.3506, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0834, CM_alpha x1.4: -0.0832,
          c_e x0.6: 0.4005, c_e x1.4: -0.0834}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 4.37772, mu_h: 1.87461, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4488, common x1.4: 0.1758, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.34}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 4.37772, mu_h: 1.05417, omega_d: 1.76777}
        objective: 26000020.284606855
        modes: {nominal: -0.0833, common x0.6: 0.3475, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.369, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 10.0, eta_h: 4.37772, mu_h: 1.40576, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3888, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6052}
        stage: refine
      - gains: {K_h: 4.87305, eta_h: 4.37772, mu_h: 1.40576, omega_d: 1.76777}
        objective: 24000015.001891
        modes: {nominal: -0.0833, common x0.6: 0.4039, common x1.4: 0.0913, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3057, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.3548, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 7.78481, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000013.13766399
        modes: {nominal: -0.0833, common x0.6: 0.3976, common x1.4: 0.0045, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4729, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2841, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 2.5, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000013.137664847
        modes: {nominal: -0.0833, common x0.6: 0.3976, common x1.4: 0.0045, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4729, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2841, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 7.78481, mu_h: 1.40576, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4421, common x1.4: 0.3205, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.589}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 7.78481, mu_h: 1.40576, omega_d: 1.25}
        objective: 26000023.45767488
        modes: {nominal: -0.0833, common x0.6: 0.3506, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0834, CM_alpha x1.4: -0.0832,
          c_e x0.6: 0.4005, c_e x1.4: -0.0834}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 7.78481, mu_h: 1.87461, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4488, common x1.4: 0.1758, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.34}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 7.78481, mu_h: 1.05417, omega_d: 1.76777}
        objective: 26000020.284606364
        modes: {nominal: -0.0833, common x0.6: 0.3475, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.369, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 13.8436, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000013.13766301
        modes: {nominal: -0.0833, common x0.6: 0.3976, common x1.4: 0.0045, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4729, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2841, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 10.0, eta_h: 7.78481, mu_h: 1.40576, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3888, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6052}
        stage: refine
      - gains: {K_h: 4.87305, eta_h: 7.78481, mu_h: 1.40576, omega_d: 1.76777}
        objective: 24000015.001888763
        modes: {nominal: -0.0833, common x0.6: 0.4039, common x1.4: 0.0913, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3057, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.3548, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 10.0, eta_h: 13.8436, mu_h: 1.40576, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3888, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6052}
        stage: refine
      - gains: {K_h: 4.87305, eta_h: 13.8436, mu_h: 1.40576, omega_d: 1.76777}
        objective: 24000015.00188479
        modes: {nominal: -0.0833, common x0.6: 0.4039, common x1.4: 0.0913, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3057, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.3548, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 13.8436, mu_h: 1.87461, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4488, common x1.4: 0.1758, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.34}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 13.8436, mu_h: 1.05417, omega_d: 1.76777}
        objective: 26000020.284605492
        modes: {nominal: -0.0833, common x0.6: 0.3475, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.369, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 24.6177, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000013.137661263
        modes: {nominal: -0.0833, common x0.6: 0.3976, common x1.4: 0.0045, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4729, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2841, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 13.8436, mu_h: 1.40576, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4421, common x1.4: 0.3205, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.589}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 24.6177, mu_h: 1.87461, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4488, common x1.4: 0.1758, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.34}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 24.6177, mu_h: 1.05417, omega_d: 1.76777}
        objective: 26000020.28460394
        modes: {nominal: -0.0833, common x0.6: 0.3475, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.369, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000013.13765816
        modes: {nominal: -0.0833, common x0.6: 0.3976, common x1.4: 0.0045, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4729, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2841, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 10.0, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3888, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6052}
        stage: refine
      - gains: {K_h: 4.87305, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
        objective: 24000015.001865156
        modes: {nominal: -0.0833, common x0.6: 0.4039, common x1.4: 0.0913, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3057, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.3548, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 8.54563, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3931, common x1.4: -0.0575, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5485}
        stage: refine
      - gains: {K_h: 7.08647, eta_h: 43.7772, mu_h: 1.51064, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4104, common x1.4: 0.0477, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6668}
        stage: refine
      - gains: {K_h: 7.42606, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
        objective: 21000012.9395874
        modes: {nominal: -0.0833, common x0.6: 0.3966, common x1.4: -0.0099, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4925, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2751, c_e x1.4: -0.0833}
        stage: refine
    velocity:
      gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 0.935916}
      objective: 20000001.914093953
      departed: 20
      mean_cost: 1.91409395262599
      flown: 32
      refused_by_margin: 22
      wall_s: 326.6
      partner: {K_h: 7.42606, eta_h: 43.7772, mu_h: 1.40576, omega_d: 1.76777}
      history:
      - gains: {K_V1: 0.315744, K_V2: 1.1701, eta_V: 0.0231101}
        objective: 23000001.315866947
        modes: {nominal: -0.0833, common x0.6: 0.3981, common x1.4: -0.0352, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4736, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2869, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.49998, K_V2: 0.640737, eta_V: 0.0603997}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.412, common x1.4: 0.1058, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5748}
        stage: initial
      - gains: {K_V1: 0.522329, K_V2: 0.0658694, eta_V: 0.100871}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3879, common x1.4: -0.0027, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.506}
        stage: initial
      - gains: {K_V1: 0.120182, K_V2: 0.743813, eta_V: 0.0299714}
        objective: 23000002.19224689
        modes: {nominal: -0.0833, common x0.6: 0.3837, common x1.4: -0.0549, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4694, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2276, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 2.2915, K_V2: 0.115929, eta_V: 0.323032}
        objective: null
        modes: {nominal: -0.0467}
        stage: initial
      - gains: {K_V1: 0.238171, K_V2: 0.499316, eta_V: 0.137933}
        objective: 22000002.113843367
        modes: {nominal: -0.0833, common x0.6: 0.3846, common x1.4: -0.0388, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4807, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2315, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.130755, K_V2: 0.385245, eta_V: 0.240681}
        objective: 22000002.4166099
        modes: {nominal: -0.0833, common x0.6: 0.3799, common x1.4: -0.0501, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4765, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2141, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 2.75814, K_V2: 2.03218, eta_V: 0.0436144}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4303, common x1.4: 0.2268, CL_delta_e x0.6: -0.0638,
          CL_delta_e x1.4: 0.6805}
        stage: initial
      - gains: {K_V1: 0.425667, K_V2: 2.81188, eta_V: 0.929006}
        objective: 23000000.723559227
        modes: {nominal: -0.0833, common x0.6: 0.446, common x1.4: -0.0339, CL_delta_e x0.6: 0.0353,
          CL_delta_e x1.4: 0.451, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.4335, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.174303, K_V2: 0.960102, eta_V: 0.0175109}
        objective: 23000001.776463073
        modes: {nominal: -0.0833, common x0.6: 0.3892, common x1.4: -0.0506, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4685, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2508, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.23328, K_V2: 1.64828, eta_V: 0.0875574}
        objective: 23000001.36914337
        modes: {nominal: -0.0833, common x0.6: 0.4076, common x1.4: -0.05, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4593, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.3343, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.769446, K_V2: 0.155674, eta_V: 0.582895}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3944, common x1.4: 0.0251, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5218}
        stage: initial
      - gains: {K_V1: 0.640641, K_V2: 0.0622334, eta_V: 0.0400141}
        objective: null
        modes: {nominal: -0.0759, common x0.6: 0.3907, common x1.4: 0.0108, CL_delta_e x0.6: -0.0759,
          CL_delta_e x1.4: 0.5141}
        stage: initial
      - gains: {K_V1: 0.878613, K_V2: 0.205202, eta_V: 0.480809}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3972, common x1.4: 0.0374, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5292}
        stage: initial
      - gains: {K_V1: 1.94378, K_V2: 0.263698, eta_V: 0.218923}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4121, common x1.4: 0.1482, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6167}
        stage: initial
      - gains: {K_V1: 1.1656, K_V2: 0.0834702, eta_V: 0.0126293}
        objective: null
        modes: {nominal: -0.0618, common x0.6: 0.401, common x1.4: 0.0695, CL_delta_e x0.6: -0.0618,
          CL_delta_e x1.4: 0.5532}
        stage: initial
      - gains: {K_V1: 0.101738, K_V2: 1.00038, eta_V: 0.0231538}
        objective: 24000001.94439485
        modes: {nominal: -0.0833, common x0.6: 0.3871, common x1.4: -0.0597, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4635, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.243, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.766208, K_V2: 0.0949812, eta_V: 0.605982}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3937, common x1.4: 0.025, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5225}
        stage: initial
      - gains: {K_V1: 0.204924, K_V2: 0.156367, eta_V: 0.112192}
        objective: 20000002.8160319
        modes: {nominal: -0.0833, common x0.6: 0.3802, common x1.4: -0.0395, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4848, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2165, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.27112, K_V2: 0.473795, eta_V: 0.160677}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4071, common x1.4: 0.081, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5571}
        stage: initial
      - gains: {K_V1: 1.75535, K_V2: 0.266169, eta_V: 0.482273}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4105, common x1.4: 0.1305, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6005}
        stage: initial
      - gains: {K_V1: 0.273749, K_V2: 0.131604, eta_V: 0.295962}
        objective: 20000002.42825797
        modes: {nominal: -0.0833, common x0.6: 0.382, common x1.4: -0.0315, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4893, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.223, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.34586, K_V2: 1.16789, eta_V: 0.0385183}
        objective: 23000001.275540948
        modes: {nominal: -0.0833, common x0.6: 0.399, common x1.4: -0.0315, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4756, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2895, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.17039, K_V2: 0.083156, eta_V: 0.064284}
        objective: 20000002.97055993
        modes: {nominal: -0.0833, common x0.6: 0.3787, common x1.4: -0.0427, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4842, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2113, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.134633, K_V2: 2.53294, eta_V: 0.350511}
        objective: 23000001.142343365
        modes: {nominal: -0.0779, common x0.6: 0.4364, common x1.4: -0.0725, CL_delta_e x0.6: 0.0486,
          CL_delta_e x1.4: 0.4353, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0361,
          c_e x0.6: 0.432, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.479567, K_V2: 2.06112, eta_V: 0.0839428}
        objective: 22000000.907366447
        modes: {nominal: -0.0833, common x0.6: 0.4251, common x1.4: -0.0209, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4692, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.378, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.37156, K_V2: 1.74981, eta_V: 0.0525286}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4263, common x1.4: 0.0939, CL_delta_e x0.6: -0.0777,
          CL_delta_e x1.4: 0.5512}
        stage: initial
      - gains: {K_V1: 0.569243, K_V2: 0.643209, eta_V: 0.218087}
        objective: 21000001.566172138
        modes: {nominal: -0.0833, common x0.6: 0.396, common x1.4: -0.0006, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4999, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2717, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.936727, K_V2: 0.193867, eta_V: 0.0292547}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3982, common x1.4: 0.044, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5338}
        stage: initial
      - gains: {K_V1: 2.03595, K_V2: 0.0576004, eta_V: 0.986146}
        objective: null
        modes: {nominal: -0.0258}
        stage: initial
      - gains: {K_V1: 2.77656, K_V2: 0.363507, eta_V: 0.011072}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4178, common x1.4: 0.2157, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6872}
        stage: initial
      - gains: {K_V1: 0.396661, K_V2: 0.694791, eta_V: 0.0168327}
        objective: 22000001.673271473
        modes: {nominal: -0.0833, common x0.6: 0.392, common x1.4: -0.0216, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4873, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2592, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.418786, K_V2: 0.131604, eta_V: 0.295962}
        objective: 20000002.126939718
        modes: {nominal: -0.0833, common x0.6: 0.3859, common x1.4: -0.015, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4982, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2367, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.178942, K_V2: 0.131604, eta_V: 0.295962}
        objective: 21000002.566730373
        modes: {nominal: -0.0833, common x0.6: 0.3793, common x1.4: -0.0422, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4838, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2132, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.273749, K_V2: 0.131604, eta_V: 0.526304}
        objective: 21000002.213171862
        modes: {nominal: -0.0833, common x0.6: 0.382, common x1.4: -0.0315, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4893, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.223, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.273749, K_V2: 0.131604, eta_V: 0.166432}
        objective: 20000002.53942517
        modes: {nominal: -0.0833, common x0.6: 0.382, common x1.4: -0.0315, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4893, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.223, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.273749, K_V2: 0.219553, eta_V: 0.295962}
        objective: 21000002.30957961
        modes: {nominal: -0.0833, common x0.6: 0.3827, common x1.4: -0.0322, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4877, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2255, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.273749, K_V2: 0.0788861, eta_V: 0.295962}
        objective: 20000002.395495918
        modes: {nominal: -0.0833, common x0.6: 0.3816, common x1.4: -0.0311, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4902, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2216, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.219553, eta_V: 0.295962}
        objective: 20000002.123421915
        modes: {nominal: -0.0833, common x0.6: 0.3868, common x1.4: -0.0156, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4967, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2397, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 0.295962}
        objective: 20000002.10033263
        modes: {nominal: -0.0833, common x0.6: 0.3854, common x1.4: -0.0146, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4991, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2351, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.640667, K_V2: 0.131604, eta_V: 0.295962}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3913, common x1.4: 0.0105, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.513}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.131604, eta_V: 0.526304}
        objective: 20000002.033160083
        modes: {nominal: -0.0833, common x0.6: 0.3859, common x1.4: -0.015, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4982, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2367, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.131604, eta_V: 0.166432}
        objective: 20000002.202658907
        modes: {nominal: -0.0833, common x0.6: 0.3859, common x1.4: -0.015, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4982, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2367, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.640667, K_V2: 0.131604, eta_V: 0.526304}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3913, common x1.4: 0.0105, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.513}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.131604, eta_V: 0.935916}
        objective: 21000001.852258276
        modes: {nominal: -0.0833, common x0.6: 0.3859, common x1.4: -0.015, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4982, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2367, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.219553, eta_V: 0.526304}
        objective: 21000001.938282356
        modes: {nominal: -0.0833, common x0.6: 0.3868, common x1.4: -0.0156, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4967, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2397, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 0.526304}
        objective: 20000002.01317188
        modes: {nominal: -0.0833, common x0.6: 0.3854, common x1.4: -0.0146, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4991, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2351, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 0.935916}
        objective: 20000001.914093953
        modes: {nominal: -0.0833, common x0.6: 0.3854, common x1.4: -0.0146, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4991, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2351, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.640667, K_V2: 0.0788861, eta_V: 0.526304}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3908, common x1.4: 0.0108, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5138}
        stage: refine
      - gains: {K_V1: 0.640667, K_V2: 0.0788861, eta_V: 0.935916}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3908, common x1.4: 0.0108, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5138}
        stage: refine
      - gains: {K_V1: 0.273749, K_V2: 0.0788861, eta_V: 0.935916}
        objective: 21000002.07120043
        modes: {nominal: -0.0833, common x0.6: 0.3816, common x1.4: -0.0311, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4902, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2216, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.517979, K_V2: 0.0788861, eta_V: 0.935916}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3879, common x1.4: -0.0033, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5055}
        stage: refine
      - gains: {K_V1: 0.465749, K_V2: 0.0788861, eta_V: 0.935916}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3866, common x1.4: -0.0092, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5021}
        stage: refine
      - gains: {K_V1: 0.418786, K_V2: 0.0788861, eta_V: 1.0}
        objective: 21000001.830664262
        modes: {nominal: -0.0833, common x0.6: 0.3854, common x1.4: -0.0146, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4991, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.2351, c_e x1.4: -0.0833}
        stage: refine
    pair: {objective: 20000014.501487754, departed: 20, velocity_mean: 1.91409395262599,
      altitude_mean: 12.587393801659346}
  14:
    altitude:
      gains: {K_h: 2.78281, eta_h: 250.0, mu_h: 1.23343, omega_d: 2.5}
      objective: 24000013.42287555
      departed: 24
      mean_cost: 13.422875549644232
      flown: 32
      refused_by_margin: 28
      wall_s: 405.2
      partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
      history:
      - gains: {K_h: 5.75286, eta_h: 34.9535, mu_h: 1.08342, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3249, common x1.4: 0.6638}
        stage: initial
      - gains: {K_h: 4.44066, eta_h: 2.77369, mu_h: 1.90516, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5917}
        stage: initial
      - gains: {K_h: 3.10572, eta_h: 3.90378, mu_h: 0.331927, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0824, common x1.4: -0.0832, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 2.0153}
        stage: initial
      - gains: {K_h: 1.91002, eta_h: 9.53266, mu_h: 1.60518, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3304, common x1.4: 0.7682}
        stage: initial
      - gains: {K_h: 0.989723, eta_h: 112.594, mu_h: 1.96923, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.436, common x1.4: 0.7172}
        stage: initial
      - gains: {K_h: 0.793572, eta_h: 5.242, mu_h: 0.445417, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0831, common x0.6: 0.2107, common x1.4: -0.0832, CL_delta_e x0.6: 0.023,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0758, CM_alpha x1.4: 0.2162,
          c_e x0.6: 0.5161}
        stage: initial
      - gains: {K_h: 0.584172, eta_h: 221.594, mu_h: 2.5787, omega_d: 1.25}
        objective: 27000024.51562313
        modes: {nominal: -0.0833, common x0.6: 0.3641, common x1.4: -0.0444, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0834, CM_alpha x1.4: -0.0832,
          c_e x0.6: 0.4323, c_e x1.4: -0.0834}
        stage: initial
      - gains: {K_h: 1.39052, eta_h: 31.1103, mu_h: 0.489264, omega_d: 5.0}
        objective: 30000021.706002466
        modes: {nominal: -0.0832, common x0.6: 0.055, common x1.4: -0.0833, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0786, CM_alpha x1.4: -0.0893,
          c_e x0.6: 0.2205, c_e x1.4: -0.0812}
        stage: initial
      - gains: {K_h: 3.37033, eta_h: 46.8744, mu_h: 0.727333, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0532, common x1.4: 0.2035, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.5488}
        stage: initial
      - gains: {K_h: 2.68512, eta_h: 149.528, mu_h: 2.99913, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5211}
        stage: initial
      - gains: {K_h: 5.37971, eta_h: 7.32735, mu_h: 1.29618, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3416, common x1.4: 0.9942}
        stage: initial
      - gains: {K_h: 0.679881, eta_h: 14.1838, mu_h: 0.666935, omega_d: 3.53553}
        objective: 31000007.836427238
        modes: {nominal: -0.0832, common x0.6: 0.1755, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0802, CM_alpha x1.4: -0.0865,
          c_e x0.6: 0.358, c_e x1.4: -0.082}
        stage: initial
      - gains: {K_h: 1.10364, eta_h: 64.275, mu_h: 0.938687, omega_d: 3.53553}
        objective: 28000019.96752681
        modes: {nominal: -0.0833, common x0.6: 0.2618, common x1.4: -0.0135, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0829, CM_alpha x0.6: -0.0826, CM_alpha x1.4: -0.0839,
          c_e x0.6: 0.2941, c_e x1.4: -0.083}
        stage: initial
      - gains: {K_h: 9.04839, eta_h: 18.907, mu_h: 0.613517, omega_d: 2.5}
        objective: 28000020.010179337
        modes: {nominal: -0.0833, common x0.6: 0.2328, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2389, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_h: 1.7426, eta_h: 105.302, mu_h: 1.23343, omega_d: 2.5}
        objective: 25000017.140356716
        modes: {nominal: -0.0833, common x0.6: 0.3835, common x1.4: 0.1899, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1646, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3933, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_h: 7.97775, eta_h: 13.6267, mu_h: 0.386604, omega_d: 1.76777}
        objective: 31000009.71435472
        modes: {nominal: -0.0832, common x0.6: 0.194, common x1.4: -0.0832, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.026,
          c_e x0.6: 0.4116, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_h: 1.0606, eta_h: 14.0783, mu_h: 0.601924, omega_d: 2.5}
        objective: 31000008.8256728
        modes: {nominal: -0.0832, common x0.6: 0.2269, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0805, CM_alpha x1.4: 0.0209,
          c_e x0.6: 0.4436, c_e x1.4: -0.0821}
        stage: initial
      - gains: {K_h: 1.77608, eta_h: 76.0593, mu_h: 1.73479, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.456, common x1.4: 0.7465}
        stage: initial
      - gains: {K_h: 0.962199, eta_h: 13.1107, mu_h: 0.405811, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0831, common x0.6: 0.2025, common x1.4: -0.0832, CL_delta_e x0.6: 0.0141,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.0748, CM_alpha x1.4: 0.2065,
          c_e x0.6: 0.5107}
        stage: initial
      - gains: {K_h: 9.65609, eta_h: 46.4395, mu_h: 0.345895, omega_d: 3.53553}
        objective: 27000037.056135144
        modes: {nominal: -0.0831, common x0.6: 0.0089, common x1.4: -0.0832, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 0.4103, CM_alpha x0.6: -0.0808, CM_alpha x1.4: -0.0855,
          c_e x0.6: 0.0037, c_e x1.4: -0.0822}
        stage: initial
      - gains: {K_h: 8.28564, eta_h: 9.61975, mu_h: 2.71804, omega_d: 7.07107}
        objective: null
        modes: {nominal: 6.6976}
        stage: initial
      - gains: {K_h: 3.11386, eta_h: 3.87836, mu_h: 1.08219, omega_d: 1.76777}
        objective: 28000021.566998307
        modes: {nominal: -0.0833, common x0.6: 0.3601, common x1.4: 0.0062, CL_delta_e x0.6: -0.0726,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.462, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_h: 4.14682, eta_h: 101.556, mu_h: 0.832635, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2754, common x1.4: 0.1956, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.8714}
        stage: initial
      - gains: {K_h: 0.785559, eta_h: 183.178, mu_h: 0.737095, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0729, common x0.6: 0.2783, common x1.4: -0.0833, CL_delta_e x0.6: 0.0875,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.082, CM_alpha x1.4: 0.2792,
          c_e x0.6: 0.5637}
        stage: initial
      - gains: {K_h: 5.93324, eta_h: 39.4031, mu_h: 1.58504, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.16}
        stage: initial
      - gains: {K_h: 0.524706, eta_h: 19.1426, mu_h: 1.98538, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2528, common x1.4: 0.6719}
        stage: initial
      - gains: {K_h: 2.39831, eta_h: 2.5547, mu_h: 0.509877, omega_d: 3.53553}
        objective: 30000014.160015058
        modes: {nominal: -0.0832, common x0.6: 0.1396, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0807, CM_alpha x1.4: -0.0858,
          c_e x0.6: 0.2474, c_e x1.4: -0.0822}
        stage: initial
      - gains: {K_h: 0.616408, eta_h: 28.9783, mu_h: 0.646309, omega_d: 2.5}
        objective: 31000010.617385965
        modes: {nominal: -0.0832, common x0.6: 0.2228, common x1.4: -0.0833, CL_delta_e x0.6: -0.067,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0799, CM_alpha x1.4: 0.0572,
          c_e x0.6: 0.4568, c_e x1.4: -0.0819}
        stage: initial
      - gains: {K_h: 5.29955, eta_h: 5.23325, mu_h: 1.19891, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0684, common x1.4: 7.3547}
        stage: initial
      - gains: {K_h: 1.91025, eta_h: 238.613, mu_h: 2.25395, omega_d: 1.25}
        objective: 25000018.177380424
        modes: {nominal: -0.0833, common x0.6: 0.4032, common x1.4: 0.0531, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.0515, CM_alpha x0.6: -0.0834, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.419, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_h: 3.28089, eta_h: 6.06164, mu_h: 0.366793, omega_d: 5.0}
        objective: 29000062.865557246
        modes: {nominal: -0.0831, common x0.6: -0.0827, common x1.4: -0.0832, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 0.2262, CM_alpha x0.6: -0.0775, CM_alpha x1.4: -0.0923,
          c_e x0.6: 0.0325, c_e x1.4: -0.0807}
        stage: initial
      - gains: {K_h: 1.29334, eta_h: 122.17, mu_h: 1.34816, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3702, common x1.4: 0.306, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.8085}
        stage: initial
      - gains: {K_h: 2.56734, eta_h: 6.59107, mu_h: 0.730542, omega_d: 3.53553}
        objective: 28000018.596823893
        modes: {nominal: -0.0833, common x0.6: 0.2289, common x1.4: 0.0165, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1467, CM_alpha x0.6: -0.0826, CM_alpha x1.4: -0.0839,
          c_e x0.6: 0.2079, c_e x1.4: -0.083}
        stage: initial
      - gains: {K_h: 6.62173, eta_h: 126.301, mu_h: 1.50818, omega_d: 1.25}
        objective: 26000020.599889133
        modes: {nominal: -0.0833, common x0.6: 0.3595, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0834, CM_alpha x1.4: -0.0832,
          c_e x0.6: 0.3882, c_e x1.4: -0.0834}
        stage: initial
      - gains: {K_h: 1.7426, eta_h: 187.256, mu_h: 1.23343, omega_d: 2.5}
        objective: 25000017.13984753
        modes: {nominal: -0.0833, common x0.6: 0.3835, common x1.4: 0.1899, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1646, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3933, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 1.7426, eta_h: 59.2156, mu_h: 1.23343, omega_d: 2.5}
        objective: 25000017.14064326
        modes: {nominal: -0.0833, common x0.6: 0.3835, common x1.4: 0.1899, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1646, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3933, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 105.302, mu_h: 1.23343, omega_d: 2.5}
        objective: 24000014.116719972
        modes: {nominal: -0.0833, common x0.6: 0.3978, common x1.4: 0.2407, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.404, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3458, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 1.19831, eta_h: 105.302, mu_h: 1.23343, omega_d: 2.5}
        objective: 26000019.881928258
        modes: {nominal: -0.0833, common x0.6: 0.3652, common x1.4: 0.131, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.036, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.4193, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 1.7426, eta_h: 105.302, mu_h: 1.23343, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3652, common x1.4: 0.307, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.8346}
        stage: refine
      - gains: {K_h: 1.7426, eta_h: 105.302, mu_h: 1.23343, omega_d: 1.76777}
        objective: 29000023.45279342
        modes: {nominal: -0.0833, common x0.6: 0.3729, common x1.4: 0.0564, CL_delta_e x0.6: -0.0285,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0518,
          c_e x0.6: 0.4962, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 1.7426, eta_h: 105.302, mu_h: 1.6448, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4496, common x1.4: 0.3635, CL_delta_e x0.6: -0.0746,
          CL_delta_e x1.4: 0.743}
        stage: refine
      - gains: {K_h: 1.7426, eta_h: 105.302, mu_h: 0.924942, omega_d: 2.5}
        objective: 28000021.978150234
        modes: {nominal: -0.0833, common x0.6: 0.3209, common x1.4: 0.0242, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.4178, c_e x1.4: -0.0831}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 105.302, mu_h: 1.23343, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.389, common x1.4: 0.3982, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1978}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 105.302, mu_h: 1.23343, omega_d: 1.76777}
        objective: 27000024.26943927
        modes: {nominal: -0.0833, common x0.6: 0.3804, common x1.4: 0.0718, CL_delta_e x0.6: -0.0571,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.469, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 105.302, mu_h: 1.6448, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4691, common x1.4: 0.4218, CL_delta_e x0.6: -0.0745,
          CL_delta_e x1.4: 1.0353}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 105.302, mu_h: 0.924942, omega_d: 2.5}
        objective: 27000023.632269815
        modes: {nominal: -0.0833, common x0.6: 0.3309, common x1.4: 0.0681, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.3826, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 187.256, mu_h: 1.23343, omega_d: 2.5}
        objective: 24000014.116557617
        modes: {nominal: -0.0833, common x0.6: 0.3978, common x1.4: 0.2407, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.404, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3458, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 59.2156, mu_h: 1.23343, omega_d: 2.5}
        objective: 24000014.11681129
        modes: {nominal: -0.0833, common x0.6: 0.3978, common x1.4: 0.2407, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.404, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3458, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 3.68515, eta_h: 105.302, mu_h: 1.23343, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4065, common x1.4: 0.2697, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6782}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 187.256, mu_h: 1.6448, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4691, common x1.4: 0.4218, CL_delta_e x0.6: -0.0745,
          CL_delta_e x1.4: 1.0353}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 187.256, mu_h: 0.924942, omega_d: 2.5}
        objective: 27000023.63176757
        modes: {nominal: -0.0833, common x0.6: 0.3309, common x1.4: 0.0681, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.3826, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 1.23343, omega_d: 2.5}
        objective: 24000014.116433337
        modes: {nominal: -0.0833, common x0.6: 0.3978, common x1.4: 0.2407, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.404, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3458, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 3.68515, eta_h: 187.256, mu_h: 1.23343, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4065, common x1.4: 0.2697, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6782}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 1.6448, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4691, common x1.4: 0.4218, CL_delta_e x0.6: -0.0745,
          CL_delta_e x1.4: 1.0353}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 0.924942, omega_d: 2.5}
        objective: 27000023.631383136
        modes: {nominal: -0.0833, common x0.6: 0.3309, common x1.4: 0.0681, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.3826, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 1.23343, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.389, common x1.4: 0.3982, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1978}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 1.23343, omega_d: 1.76777}
        objective: 27000024.268635403
        modes: {nominal: -0.0833, common x0.6: 0.3804, common x1.4: 0.0718, CL_delta_e x0.6: -0.0571,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0833,
          c_e x0.6: 0.469, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 1.42434, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.433, common x1.4: 0.3306, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6994}
        stage: refine
      - gains: {K_h: 2.53412, eta_h: 250.0, mu_h: 1.06811, omega_d: 2.5}
        objective: 26000016.898433227
        modes: {nominal: -0.0833, common x0.6: 0.3637, common x1.4: 0.153, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1428, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3692, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 2.78281, eta_h: 250.0, mu_h: 1.23343, omega_d: 2.5}
        objective: 24000013.42287555
        modes: {nominal: -0.0833, common x0.6: 0.4006, common x1.4: 0.2506, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4696, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3298, c_e x1.4: -0.0833}
        stage: refine
    velocity:
      gains: {K_V1: 0.631331, K_V2: 0.0603631, eta_V: 0.33054}
      objective: 21000001.70104271
      departed: 21
      mean_cost: 1.7010427117347717
      flown: 32
      refused_by_margin: 11
      wall_s: 288.2
      partner: {K_h: 2.78281, eta_h: 250.0, mu_h: 1.23343, omega_d: 2.5}
      history:
      - gains: {K_V1: 0.179894, K_V2: 0.130411, eta_V: 0.0642471}
        objective: 22000002.704186186
        modes: {nominal: -0.0833, common x0.6: 0.3836, common x1.4: 0.2292, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4647, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.268, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.213703, K_V2: 0.100195, eta_V: 0.261849}
        objective: 22000002.35542159
        modes: {nominal: -0.0833, common x0.6: 0.3844, common x1.4: 0.2323, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4667, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2712, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.815307, K_V2: 2.7461, eta_V: 0.0156151}
        objective: 24000000.556334917
        modes: {nominal: -0.0833, common x0.6: 0.4465, common x1.4: 0.2699, CL_delta_e x0.6: 0.0378,
          CL_delta_e x1.4: 0.46, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834, c_e x0.6: 0.4624,
          c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.322421, K_V2: 0.190573, eta_V: 0.134488}
        objective: 22000002.246126343
        modes: {nominal: -0.0833, common x0.6: 0.3881, common x1.4: 0.2404, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4702, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2849, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.631331, K_V2: 0.168, eta_V: 0.104526}
        objective: 22000001.711222634
        modes: {nominal: -0.0833, common x0.6: 0.3957, common x1.4: 0.2671, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4865, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3126, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.02029, K_V2: 1.46211, eta_V: 0.0241516}
        objective: 23000000.852594826
        modes: {nominal: -0.0833, common x0.6: 0.4225, common x1.4: 0.2965, CL_delta_e x0.6: -0.0492,
          CL_delta_e x1.4: 0.4934, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3963, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.5049, K_V2: 0.520914, eta_V: 0.680833}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4148, common x1.4: 0.3416, CL_delta_e x0.6: -0.0532,
          CL_delta_e x1.4: 0.5382}
        stage: initial
      - gains: {K_V1: 0.440139, K_V2: 0.390365, eta_V: 0.400854}
        objective: 23000001.719381474
        modes: {nominal: -0.0833, common x0.6: 0.3934, common x1.4: 0.2487, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4728, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3036, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 2.5747, K_V2: 1.12423, eta_V: 0.444627}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4274, common x1.4: 0.4217, CL_delta_e x0.6: -0.02,
          CL_delta_e x1.4: 0.6112}
        stage: initial
      - gains: {K_V1: 0.535247, K_V2: 0.345295, eta_V: 0.0203421}
        objective: 23000001.759234596
        modes: {nominal: -0.0833, common x0.6: 0.3953, common x1.4: 0.2574, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4786, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3108, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.119321, K_V2: 0.783384, eta_V: 0.913593}
        objective: 23000001.867730413
        modes: {nominal: -0.0833, common x0.6: 0.3883, common x1.4: 0.2168, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4507, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2816, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.85254, K_V2: 2.21747, eta_V: 0.0122417}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4371, common x1.4: 0.3736, CL_delta_e x0.6: 0.0017,
          CL_delta_e x1.4: 0.5512}
        stage: initial
      - gains: {K_V1: 1.21803, K_V2: 0.0760986, eta_V: 0.0846609}
        objective: null
        modes: {nominal: -0.054, common x0.6: 0.406, common x1.4: 0.3182, CL_delta_e x0.6: -0.054,
          CL_delta_e x1.4: 0.5233}
        stage: initial
      - gains: {K_V1: 0.1485, K_V2: 0.250596, eta_V: 0.050848}
        objective: 23000002.75500134
        modes: {nominal: -0.0833, common x0.6: 0.3835, common x1.4: 0.2253, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4613, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2666, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 2.03262, K_V2: 1.05683, eta_V: 0.0354687}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4249, common x1.4: 0.3842, CL_delta_e x0.6: -0.0271,
          CL_delta_e x1.4: 0.5724}
        stage: initial
      - gains: {K_V1: 0.268534, K_V2: 0.0548383, eta_V: 0.235602}
        objective: 22000002.21019532
        modes: {nominal: -0.0833, common x0.6: 0.3856, common x1.4: 0.2372, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4699, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2761, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.873139, K_V2: 1.2846, eta_V: 0.0106858}
        objective: 23000000.98368619
        modes: {nominal: -0.0833, common x0.6: 0.4173, common x1.4: 0.2829, CL_delta_e x0.6: -0.0685,
          CL_delta_e x1.4: 0.4855, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3825, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 1.30307, K_V2: 0.0508527, eta_V: 0.022185}
        objective: null
        modes: {nominal: -0.0335}
        stage: initial
      - gains: {K_V1: 0.694643, K_V2: 0.572268, eta_V: 0.273546}
        objective: 23000001.43459837
        modes: {nominal: -0.0833, common x0.6: 0.402, common x1.4: 0.27, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4842, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3338, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.110337, K_V2: 0.11912, eta_V: 0.935928}
        objective: 22000002.289936855
        modes: {nominal: -0.0833, common x0.6: 0.3815, common x1.4: 0.2237, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.462, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2599, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.208693, K_V2: 0.170207, eta_V: 0.0349686}
        objective: 22000002.696158078
        modes: {nominal: -0.0833, common x0.6: 0.3847, common x1.4: 0.2311, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4653, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.272, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 2.15585, K_V2: 0.187393, eta_V: 0.20933}
        objective: null
        modes: {nominal: -0.0806, common x0.6: 0.4174, common x1.4: 0.3906, CL_delta_e x0.6: -0.0408,
          CL_delta_e x1.4: 0.5859}
        stage: initial
      - gains: {K_V1: 0.252298, K_V2: 2.50985, eta_V: 0.050599}
        objective: 24000000.979826856
        modes: {nominal: -0.0833, common x0.6: 0.4404, common x1.4: 0.209, CL_delta_e x0.6: 0.0438,
          CL_delta_e x1.4: 0.4251, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0732,
          c_e x0.6: 0.4664, c_e x1.4: -0.0833}
        stage: initial
      - gains: {K_V1: 0.965823, K_V2: 0.168, eta_V: 0.104526}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4027, common x1.4: 0.2963, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5062}
        stage: refine
      - gains: {K_V1: 0.412684, K_V2: 0.168, eta_V: 0.104526}
        objective: 22000002.07661384
        modes: {nominal: -0.0833, common x0.6: 0.3903, common x1.4: 0.2482, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4749, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2933, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.280271, eta_V: 0.104526}
        objective: 23000001.614662435
        modes: {nominal: -0.0833, common x0.6: 0.3969, common x1.4: 0.2663, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4848, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3166, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.100702, eta_V: 0.104526}
        objective: 22000001.693463042
        modes: {nominal: -0.0833, common x0.6: 0.3951, common x1.4: 0.2676, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4875, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3105, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.168, eta_V: 0.185877}
        objective: 22000001.682418652
        modes: {nominal: -0.0833, common x0.6: 0.3957, common x1.4: 0.2671, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4865, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3126, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.168, eta_V: 0.0587793}
        objective: 22000001.73011543
        modes: {nominal: -0.0833, common x0.6: 0.3957, common x1.4: 0.2671, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4865, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3126, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.280271, eta_V: 0.185877}
        objective: 23000001.58738023
        modes: {nominal: -0.0833, common x0.6: 0.3969, common x1.4: 0.2663, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4848, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3166, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.100702, eta_V: 0.185877}
        objective: 22000001.666475598
        modes: {nominal: -0.0833, common x0.6: 0.3951, common x1.4: 0.2676, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4875, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3105, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.168, eta_V: 0.33054}
        objective: 22000001.641412117
        modes: {nominal: -0.0833, common x0.6: 0.3957, common x1.4: 0.2671, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4865, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3126, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.965823, K_V2: 0.168, eta_V: 0.185877}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4027, common x1.4: 0.2963, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5062}
        stage: refine
      - gains: {K_V1: 0.412684, K_V2: 0.168, eta_V: 0.185877}
        objective: 22000002.022476673
        modes: {nominal: -0.0833, common x0.6: 0.3903, common x1.4: 0.2482, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4749, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2933, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.280271, eta_V: 0.33054}
        objective: 23000001.548051376
        modes: {nominal: -0.0833, common x0.6: 0.3969, common x1.4: 0.2663, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4848, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3166, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.100702, eta_V: 0.33054}
        objective: 21000001.724189654
        modes: {nominal: -0.0833, common x0.6: 0.3951, common x1.4: 0.2676, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4875, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3105, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.965823, K_V2: 0.168, eta_V: 0.33054}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4027, common x1.4: 0.2963, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5062}
        stage: refine
      - gains: {K_V1: 0.412684, K_V2: 0.168, eta_V: 0.33054}
        objective: 22000001.951928224
        modes: {nominal: -0.0833, common x0.6: 0.3903, common x1.4: 0.2482, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4749, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2933, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.168, eta_V: 0.587793}
        objective: 22000001.587006092
        modes: {nominal: -0.0833, common x0.6: 0.3957, common x1.4: 0.2671, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4865, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3126, c_e x1.4: -0.0833}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.0603631, eta_V: 0.33054}
        objective: 21000001.70104271
        modes: {nominal: -0.0744, common x0.6: 0.3947, common x1.4: 0.2678, CL_delta_e x0.6: -0.0744,
          CL_delta_e x1.4: 0.488, CM_alpha x0.6: -0.0744, CM_alpha x1.4: -0.0744,
          c_e x0.6: 0.3093, c_e x1.4: -0.0744}
        stage: refine
      - gains: {K_V1: 0.965823, K_V2: 0.100702, eta_V: 0.33054}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.402, common x1.4: 0.2965, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.507}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.0603631, eta_V: 0.587793}
        objective: 22000001.563097846
        modes: {nominal: -0.0744, common x0.6: 0.3947, common x1.4: 0.2678, CL_delta_e x0.6: -0.0744,
          CL_delta_e x1.4: 0.488, CM_alpha x0.6: -0.0744, CM_alpha x1.4: -0.0744,
          c_e x0.6: 0.3093, c_e x1.4: -0.0744}
        stage: refine
      - gains: {K_V1: 0.631331, K_V2: 0.0603631, eta_V: 0.185877}
        objective: 22000001.646496512
        modes: {nominal: -0.0744, common x0.6: 0.3947, common x1.4: 0.2678, CL_delta_e x0.6: -0.0744,
          CL_delta_e x1.4: 0.488, CM_alpha x0.6: -0.0744, CM_alpha x1.4: -0.0744,
          c_e x0.6: 0.3093, c_e x1.4: -0.0744}
        stage: refine
    pair: {objective: 21000015.445490744, departed: 21, velocity_mean: 1.7010427117347717,
      altitude_mean: 13.744448032230139}
  15:
    altitude:
      gains: {K_h: 0.905954, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
      objective: 24000016.881905183
      departed: 24
      mean_cost: 16.881905183196068
      flown: 32
      refused_by_margin: 39
      wall_s: 331.6
      partner: {K_V1: 0.5, K_V2: 0.8, eta_V: 0.1}
      history:
      - gains: {K_h: 0.972863, eta_h: 182.849, mu_h: 0.576131, omega_d: 7.07107}
        objective: 30000018.191962563
        modes: {nominal: -0.0832, common x0.6: 0.0311, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0795, CM_alpha x1.4: -0.0877,
          c_e x0.6: 0.1907, c_e x1.4: -0.0816}
        stage: initial
      - gains: {K_h: 9.65722, eta_h: 17.6141, mu_h: 2.20303, omega_d: 10.0}
        objective: null
        modes: {nominal: 19.5319}
        stage: initial
      - gains: {K_h: 8.0951, eta_h: 13.6936, mu_h: 1.46637, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4519, common x1.4: 0.3267, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.8599}
        stage: initial
      - gains: {K_h: 6.33987, eta_h: 23.6025, mu_h: 0.447675, omega_d: 1.76777}
        objective: 31000008.13443532
        modes: {nominal: -0.0832, common x0.6: 0.2167, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0143,
          c_e x0.6: 0.4258, c_e x1.4: -0.0831}
        stage: initial
      - gains: {K_h: 4.40723, eta_h: 116.246, mu_h: 0.749405, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2893, common x1.4: -0.0833, CL_delta_e x0.6: -0.012,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0837, CM_alpha x1.4: 0.1101,
          c_e x0.6: 0.5094}
        stage: initial
      - gains: {K_h: 0.671063, eta_h: 65.5439, mu_h: 0.852666, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.049, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5334}
        stage: initial
      - gains: {K_h: 1.94259, eta_h: 3.47713, mu_h: 1.88594, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4886, common x1.4: 0.4659, CL_delta_e x0.6: -0.0546,
          CL_delta_e x1.4: 1.1638}
        stage: initial
      - gains: {K_h: 1.77418, eta_h: 7.77397, mu_h: 0.384189, omega_d: 2.5}
        objective: 31000016.124101795
        modes: {nominal: -0.0831, common x0.6: 0.163, common x1.4: -0.0832, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.0761, CM_alpha x1.4: -0.0232,
          c_e x0.6: 0.4087, c_e x1.4: -0.0801}
        stage: initial
      - gains: {K_h: 2.26784, eta_h: 249.847, mu_h: 1.10181, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2756, common x1.4: 0.3737, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.7459}
        stage: initial
      - gains: {K_h: 1.13742, eta_h: 3.16167, mu_h: 2.77468, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4634, common x1.4: 0.3084, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.9619}
        stage: initial
      - gains: {K_h: 2.83116, eta_h: 8.45099, mu_h: 0.315244, omega_d: 5.0}
        objective: 29000100.783885125
        modes: {nominal: -0.0829, common x0.6: -0.0822, common x1.4: -0.0831, CL_delta_e x0.6: -0.0828,
          CL_delta_e x1.4: -0.083, CM_alpha x0.6: -0.0736, CM_alpha x1.4: -0.0981,
          c_e x0.6: 0.0931, c_e x1.4: -0.0789}
        stage: initial
      - gains: {K_h: 1.35662, eta_h: 26.841, mu_h: 0.658915, omega_d: 3.53553}
        objective: 31000004.92216608
        modes: {nominal: -0.0833, common x0.6: 0.1907, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0815, CM_alpha x1.4: -0.085,
          c_e x0.6: 0.3112, c_e x1.4: -0.0825}
        stage: initial
      - gains: {K_h: 3.54968, eta_h: 35.3318, mu_h: 0.463198, omega_d: 3.53553}
        objective: 28000033.68752063
        modes: {nominal: -0.0832, common x0.6: 0.111, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0808, CM_alpha x1.4: -0.0857,
          c_e x0.6: 0.1796, c_e x1.4: -0.0822}
        stage: initial
      - gains: {K_h: 5.11751, eta_h: 5.88752, mu_h: 2.36731, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4952, common x1.4: 0.3606, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.8667}
        stage: initial
      - gains: {K_h: 0.792064, eta_h: 104.704, mu_h: 1.43993, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0078, common x1.4: 0.1894, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.0544}
        stage: initial
      - gains: {K_h: 0.569246, eta_h: 50.1313, mu_h: 0.998858, omega_d: 5.0}
        objective: 27000026.21866163
        modes: {nominal: -0.0833, common x0.6: 0.1541, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.2068, CM_alpha x0.6: -0.0823, CM_alpha x1.4: -0.0842,
          c_e x0.6: 0.1482, c_e x1.4: -0.0829}
        stage: initial
      - gains: {K_h: 6.26034, eta_h: 89.5058, mu_h: 1.48096, omega_d: 10.0}
        objective: null
        modes: {nominal: 4.0317}
        stage: initial
      - gains: {K_h: 1.63818, eta_h: 22.071, mu_h: 2.32872, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.0751}
        stage: initial
      - gains: {K_h: 2.4319, eta_h: 2.95534, mu_h: 1.12737, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3569, common x1.4: 0.3181, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.9405}
        stage: initial
      - gains: {K_h: 0.931583, eta_h: 6.43666, mu_h: 2.05585, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4483, common x1.4: 0.7507}
        stage: initial
      - gains: {K_h: 1.2558, eta_h: 179.056, mu_h: 0.445283, omega_d: 10.0}
        objective: 30000111.183669504
        modes: {nominal: -0.0831, common x0.6: -0.0147, common x1.4: -0.0832, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 0.2436, CM_alpha x0.6: -0.0766, CM_alpha x1.4: -0.0962,
          c_e x0.6: 0.1799, c_e x1.4: -0.0804}
        stage: initial
      - gains: {K_h: 0.824648, eta_h: 120.16, mu_h: 0.675539, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.2655, common x1.4: -0.0833, CL_delta_e x0.6: 0.0275,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0814, CM_alpha x1.4: 0.181,
          c_e x0.6: 0.5221}
        stage: initial
      - gains: {K_h: 3.06571, eta_h: 18.7135, mu_h: 0.742123, omega_d: 2.5}
        objective: 28000023.470892157
        modes: {nominal: -0.0833, common x0.6: 0.285, common x1.4: -0.0447, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.3705, c_e x1.4: -0.0831}
        stage: initial
      - gains: {K_h: 3.36012, eta_h: 3.35238, mu_h: 0.32049, omega_d: 3.53553}
        objective: 30000022.644725546
        modes: {nominal: -0.083, common x0.6: 0.0341, common x1.4: -0.0831, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.0753, CM_alpha x1.4: -0.1055,
          c_e x0.6: 0.194, c_e x1.4: -0.0797}
        stage: initial
      - gains: {K_h: 0.515562, eta_h: 9.46556, mu_h: 1.34823, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3407, common x1.4: -0.0235, CL_delta_e x0.6: -0.0098,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0831, CM_alpha x1.4: 0.0412,
          c_e x0.6: 0.5111}
        stage: initial
      - gains: {K_h: 0.693092, eta_h: 58.402, mu_h: 0.578808, omega_d: 2.5}
        objective: 31000012.725916523
        modes: {nominal: -0.0832, common x0.6: 0.2099, common x1.4: -0.0833, CL_delta_e x0.6: -0.0669,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.079, CM_alpha x1.4: 0.0634,
          c_e x0.6: 0.4556, c_e x1.4: -0.0814}
        stage: initial
      - gains: {K_h: 1.44287, eta_h: 35.0814, mu_h: 0.824514, omega_d: 5.0}
        objective: 26000023.703408785
        modes: {nominal: -0.0833, common x0.6: 0.1521, common x1.4: -0.0692, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4611, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.0867, c_e x1.4: -0.0829}
        stage: initial
      - gains: {K_h: 7.25597, eta_h: 219.274, mu_h: 0.357089, omega_d: 1.76777}
        objective: 31000011.473699693
        modes: {nominal: -0.0832, common x0.6: 0.1851, common x1.4: -0.0832, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0143,
          c_e x0.6: 0.4153, c_e x1.4: -0.083}
        stage: initial
      - gains: {K_h: 5.50871, eta_h: 5.58082, mu_h: 1.89568, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0929}
        stage: initial
      - gains: {K_h: 2.0341, eta_h: 13.5771, mu_h: 1.0887, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3363, common x1.4: 0.248, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6895}
        stage: initial
      - gains: {K_h: 8.89293, eta_h: 69.9253, mu_h: 0.505155, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: 0.4433, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 4.6573}
        stage: initial
      - gains: {K_h: 4.04192, eta_h: 32.7477, mu_h: 2.65383, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4191, common x1.4: 0.3266, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0088}
        stage: initial
      - gains: {K_h: 1.04769, eta_h: 13.6113, mu_h: 1.54381, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3363, common x1.4: 0.4634, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.9564}
        stage: initial
      - gains: {K_h: 6.65245, eta_h: 25.9807, mu_h: 0.392584, omega_d: 2.5}
        objective: 31000006.25263847
        modes: {nominal: -0.0832, common x0.6: 0.152, common x1.4: -0.0832, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0815, CM_alpha x1.4: -0.0848,
          c_e x0.6: 0.2887, c_e x1.4: -0.0825}
        stage: initial
      - gains: {K_h: 1.55555, eta_h: 115.091, mu_h: 1.04987, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2298, common x1.4: 0.1874, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1419}
        stage: initial
      - gains: {K_h: 2.36706, eta_h: 15.6142, mu_h: 0.778135, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0024, common x1.4: 0.0492, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.9562}
        stage: initial
      - gains: {K_h: 4.71959, eta_h: 7.6327, mu_h: 0.419533, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.224, common x1.4: -0.0832, CL_delta_e x0.6: 0.0004,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0746, CM_alpha x1.4: 0.1762,
          c_e x0.6: 0.508}
        stage: initial
      - gains: {K_h: 0.82499, eta_h: 55.1847, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000016.010501154
        modes: {nominal: -0.0833, common x0.6: 0.3176, common x1.4: 0.1546, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.362, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2494,
          c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_h: 5.06831, eta_h: 10.3314, mu_h: 0.924694, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0803, common x1.4: 0.6442}
        stage: initial
      - gains: {K_h: 2.92197, eta_h: 3.76643, mu_h: 2.06764, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1737}
        stage: initial
      - gains: {K_h: 3.69538, eta_h: 23.5842, mu_h: 0.328578, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0825, common x1.4: -0.0831, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 2.5979}
        stage: initial
      - gains: {K_h: 0.514616, eta_h: 4.70674, mu_h: 0.660936, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.2502, common x1.4: -0.0833, CL_delta_e x0.6: 0.0352,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0803, CM_alpha x1.4: 0.2053,
          c_e x0.6: 0.5247}
        stage: initial
      - gains: {K_h: 6.89366, eta_h: 42.73, mu_h: 0.462539, omega_d: 1.76777}
        objective: 31000007.48446666
        modes: {nominal: -0.0832, common x0.6: 0.2201, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0264,
          c_e x0.6: 0.4212, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_h: 0.82499, eta_h: 55.1847, mu_h: 1.2606, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.239, common x1.4: 0.1803, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0999}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 55.1847, mu_h: 1.2606, omega_d: 2.5}
        objective: 27000025.12277257
        modes: {nominal: -0.0833, common x0.6: 0.3497, common x1.4: 0.0867, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.4282, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 98.1338, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000016.00944576
        modes: {nominal: -0.0833, common x0.6: 0.3176, common x1.4: 0.1546, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.362, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2494,
          c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 31.0326, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000016.01109518
        modes: {nominal: -0.0833, common x0.6: 0.3176, common x1.4: 0.1546, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.362, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2494,
          c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 1.19971, eta_h: 55.1847, mu_h: 1.2606, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3449, common x1.4: 0.2345, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5923}
        stage: refine
      - gains: {K_h: 0.56731, eta_h: 55.1847, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000020.30124769
        modes: {nominal: -0.0833, common x0.6: 0.2922, common x1.4: 0.0887, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1879, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.2644, c_e x1.4: -0.0831}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 55.1847, mu_h: 1.68104, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.398, common x1.4: 0.3936, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1036}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 55.1847, mu_h: 0.945316, omega_d: 3.53553}
        objective: 28000023.402203884
        modes: {nominal: -0.0833, common x0.6: 0.248, common x1.4: -0.0721, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.312, c_e x1.4: -0.0829}
        stage: refine
      - gains: {K_h: 1.19971, eta_h: 98.1338, mu_h: 1.2606, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3449, common x1.4: 0.2345, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5923}
        stage: refine
      - gains: {K_h: 0.56731, eta_h: 98.1338, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000020.298086155
        modes: {nominal: -0.0833, common x0.6: 0.2922, common x1.4: 0.0887, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1879, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.2644, c_e x1.4: -0.0831}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 98.1338, mu_h: 1.68104, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.398, common x1.4: 0.3936, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1036}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 98.1338, mu_h: 0.945316, omega_d: 3.53553}
        objective: 28000023.401499886
        modes: {nominal: -0.0833, common x0.6: 0.248, common x1.4: -0.0721, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.312, c_e x1.4: -0.0829}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 98.1338, mu_h: 1.2606, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.239, common x1.4: 0.1803, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0999}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 98.1338, mu_h: 1.2606, omega_d: 2.5}
        objective: 27000025.114745226
        modes: {nominal: -0.0833, common x0.6: 0.3497, common x1.4: 0.0867, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.4283, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 174.509, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000016.00757195
        modes: {nominal: -0.0833, common x0.6: 0.3176, common x1.4: 0.1546, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.362, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2494,
          c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 174.509, mu_h: 1.68104, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.398, common x1.4: 0.3936, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1036}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 174.509, mu_h: 0.945316, omega_d: 3.53553}
        objective: 28000023.40024847
        modes: {nominal: -0.0833, common x0.6: 0.248, common x1.4: -0.0721, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.3119, c_e x1.4: -0.0829}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 174.509, mu_h: 1.2606, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.239, common x1.4: 0.1803, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0999}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 174.509, mu_h: 1.2606, omega_d: 2.5}
        objective: 27000025.10061046
        modes: {nominal: -0.0833, common x0.6: 0.3497, common x1.4: 0.0867, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.4283, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 1.19971, eta_h: 174.509, mu_h: 1.2606, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3449, common x1.4: 0.2345, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5923}
        stage: refine
      - gains: {K_h: 0.56731, eta_h: 174.509, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000020.292484097
        modes: {nominal: -0.0833, common x0.6: 0.2922, common x1.4: 0.0887, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1879, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.2644, c_e x1.4: -0.0831}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000016.005723584
        modes: {nominal: -0.0833, common x0.6: 0.3176, common x1.4: 0.1546, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.362, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2494,
          c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 250.0, mu_h: 1.68104, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.398, common x1.4: 0.3936, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1036}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 250.0, mu_h: 0.945316, omega_d: 3.53553}
        objective: 28000023.39901217
        modes: {nominal: -0.0833, common x0.6: 0.248, common x1.4: -0.0721, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.3119, c_e x1.4: -0.0829}
        stage: refine
      - gains: {K_h: 1.19971, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3449, common x1.4: 0.2345, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5923}
        stage: refine
      - gains: {K_h: 0.82499, eta_h: 250.0, mu_h: 1.2606, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.239, common x1.4: 0.1803, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0999}
        stage: refine
      - gains: {K_h: 0.905954, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
        objective: 24000016.881905183
        modes: {nominal: -0.0833, common x0.6: 0.3243, common x1.4: 0.1733, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4139, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2434, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_h: 0.751262, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
        objective: 25000016.897321664
        modes: {nominal: -0.0833, common x0.6: 0.311, common x1.4: 0.1367, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3136, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2544, c_e x1.4: -0.0831}
        stage: refine
    velocity:
      gains: {K_V1: 1.51628, K_V2: 3.0, eta_V: 0.0303506}
      objective: 23000000.480264086
      departed: 23
      mean_cost: 0.4802640862762928
      flown: 32
      refused_by_margin: 7
      wall_s: 266.2
      partner: {K_h: 0.905954, eta_h: 250.0, mu_h: 1.2606, omega_d: 3.53553}
      history:
      - gains: {K_V1: 1.09222, K_V2: 2.33815, eta_V: 0.0302325}
        objective: 24000000.571922358
        modes: {nominal: -0.0833, common x0.6: 0.3667, common x1.4: 0.2257, CL_delta_e x0.6: -0.0791,
          CL_delta_e x1.4: 0.4313, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3494, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.263347, K_V2: 1.13504, eta_V: 0.0990629}
        objective: 25000001.407988593
        modes: {nominal: -0.0833, common x0.6: 0.3234, common x1.4: 0.1478, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3959, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2527, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 2.61214, K_V2: 0.337946, eta_V: 0.67297}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3447, common x1.4: 0.3474, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5611}
        stage: initial
      - gains: {K_V1: 0.537186, K_V2: 0.533092, eta_V: 0.936752}
        objective: 23000001.556257598
        modes: {nominal: -0.0833, common x0.6: 0.321, common x1.4: 0.1789, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4201, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2297, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 1.35479, K_V2: 0.767476, eta_V: 0.0202827}
        objective: 23000000.944198955
        modes: {nominal: -0.0833, common x0.6: 0.3403, common x1.4: 0.2534, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4692, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2795, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.232841, K_V2: 0.0911213, eta_V: 0.0110421}
        objective: 23000002.675495926
        modes: {nominal: -0.0833, common x0.6: 0.3075, common x1.4: 0.1558, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4121, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.1822, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 1.70535, K_V2: 0.0616078, eta_V: 0.319868}
        objective: null
        modes: {nominal: -0.0322}
        stage: initial
      - gains: {K_V1: 0.885254, K_V2: 0.131589, eta_V: 0.47552}
        objective: 23000001.36521158
        modes: {nominal: -0.0833, common x0.6: 0.3242, common x1.4: 0.213, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4459, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.236, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.644339, K_V2: 0.473264, eta_V: 0.249176}
        objective: 23000001.582978785
        modes: {nominal: -0.0833, common x0.6: 0.323, common x1.4: 0.1892, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.427, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2351,
          c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.12487, K_V2: 1.56948, eta_V: 0.181726}
        objective: 25000001.216875512
        modes: {nominal: -0.0833, common x0.6: 0.3311, common x1.4: 0.1297, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3813, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3062, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.349695, K_V2: 1.83963, eta_V: 0.0450783}
        objective: 24000001.085234668
        modes: {nominal: -0.0833, common x0.6: 0.3481, common x1.4: 0.1491, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.388, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.3377,
          c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.115865, K_V2: 0.295641, eta_V: 0.0139085}
        objective: 23000003.08224813
        modes: {nominal: -0.0833, common x0.6: 0.3053, common x1.4: 0.1437, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4037, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.173, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.767618, K_V2: 0.074753, eta_V: 0.061855}
        objective: 23000001.545288112
        modes: {nominal: -0.0795, common x0.6: 0.3211, common x1.4: 0.2028, CL_delta_e x0.6: -0.0795,
          CL_delta_e x1.4: 0.4397, CM_alpha x0.6: -0.0795, CM_alpha x1.4: -0.0795,
          c_e x0.6: 0.2269, c_e x1.4: -0.0795}
        stage: initial
      - gains: {K_V1: 0.401103, K_V2: 0.19859, eta_V: 0.110966}
        objective: 23000002.123716507
        modes: {nominal: -0.0833, common x0.6: 0.3132, common x1.4: 0.1693, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4182, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2022, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.178237, K_V2: 0.177074, eta_V: 0.03179}
        objective: 23000002.849826187
        modes: {nominal: -0.0833, common x0.6: 0.3064, common x1.4: 0.1503, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4083, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.178, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 2.37424, K_V2: 0.914636, eta_V: 0.167887}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.349, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5423}
        stage: initial
      - gains: {K_V1: 1.51628, K_V2: 1.49788, eta_V: 0.0170674}
        objective: 23000000.707770985
        modes: {nominal: -0.0833, common x0.6: 0.3527, common x1.4: 0.2679, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4738, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3094, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.498593, K_V2: 0.466946, eta_V: 0.0401434}
        objective: 23000001.882303715
        modes: {nominal: -0.0833, common x0.6: 0.319, common x1.4: 0.1758, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.419, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.2228,
          c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 0.327768, K_V2: 0.127593, eta_V: 0.504204}
        objective: 23000002.050693434
        modes: {nominal: -0.0833, common x0.6: 0.3105, common x1.4: 0.1636, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4158, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.1929, c_e x1.4: -0.0832}
        stage: initial
      - gains: {K_V1: 2.31964, K_V2: 1.49788, eta_V: 0.0170674}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3546, common x1.4: 0.3331, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5356}
        stage: refine
      - gains: {K_V1: 0.99115, K_V2: 1.49788, eta_V: 0.0170674}
        objective: 24000000.773674008
        modes: {nominal: -0.0833, common x0.6: 0.3487, common x1.4: 0.2175, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4348, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3095, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 1.49788, eta_V: 0.0303506}
        objective: 23000000.707566187
        modes: {nominal: -0.0833, common x0.6: 0.3527, common x1.4: 0.2679, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4738, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3094, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 1.49788, eta_V: 0.01}
        objective: 23000000.70788026
        modes: {nominal: -0.0833, common x0.6: 0.3527, common x1.4: 0.2679, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4738, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3094, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 2.49888, eta_V: 0.0170674}
        objective: 23000000.535517566
        modes: {nominal: -0.0833, common x0.6: 0.3679, common x1.4: 0.2691, CL_delta_e x0.6: -0.0714,
          CL_delta_e x1.4: 0.4643, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3428, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 0.897858, eta_V: 0.0170674}
        objective: 23000000.8420893
        modes: {nominal: -0.0833, common x0.6: 0.3439, common x1.4: 0.2676, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4795, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2871, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 3.0, eta_V: 0.0170674}
        objective: 23000000.4803238
        modes: {nominal: -0.0833, common x0.6: 0.3745, common x1.4: 0.2701, CL_delta_e x0.6: -0.0466,
          CL_delta_e x1.4: 0.4594, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3557, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 2.49888, eta_V: 0.0303506}
        objective: 23000000.535441626
        modes: {nominal: -0.0833, common x0.6: 0.3679, common x1.4: 0.2691, CL_delta_e x0.6: -0.0714,
          CL_delta_e x1.4: 0.4643, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3428, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 2.49888, eta_V: 0.01}
        objective: 23000000.535558034
        modes: {nominal: -0.0833, common x0.6: 0.3679, common x1.4: 0.2691, CL_delta_e x0.6: -0.0714,
          CL_delta_e x1.4: 0.4643, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3428, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 2.31964, K_V2: 2.49888, eta_V: 0.0170674}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3641, common x1.4: 0.338, CL_delta_e x0.6: -0.0801,
          CL_delta_e x1.4: 0.5313}
        stage: refine
      - gains: {K_V1: 0.99115, K_V2: 2.49888, eta_V: 0.0170674}
        objective: 24000000.586806137
        modes: {nominal: -0.0833, common x0.6: 0.3703, common x1.4: 0.2143, CL_delta_e x0.6: -0.0644,
          CL_delta_e x1.4: 0.4212, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3593, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 1.79826, eta_V: 0.0170674}
        objective: 23000000.647742998
        modes: {nominal: -0.0833, common x0.6: 0.3574, common x1.4: 0.2682, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.471, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.3203,
          c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 2.31964, K_V2: 3.0, eta_V: 0.0170674}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3682, common x1.4: 0.3409, CL_delta_e x0.6: -0.0674,
          CL_delta_e x1.4: 0.5294}
        stage: refine
      - gains: {K_V1: 0.99115, K_V2: 3.0, eta_V: 0.0170674}
        objective: 24000000.552197095
        modes: {nominal: -0.0833, common x0.6: 0.3798, common x1.4: 0.2129, CL_delta_e x0.6: -0.0209,
          CL_delta_e x1.4: 0.4141, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3771, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 3.0, eta_V: 0.0303506}
        objective: 23000000.480264086
        modes: {nominal: -0.0833, common x0.6: 0.3745, common x1.4: 0.2701, CL_delta_e x0.6: -0.0466,
          CL_delta_e x1.4: 0.4594, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3557, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 3.0, eta_V: 0.01}
        objective: 23000000.48035562
        modes: {nominal: -0.0833, common x0.6: 0.3745, common x1.4: 0.2701, CL_delta_e x0.6: -0.0466,
          CL_delta_e x1.4: 0.4594, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3557, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 1.79826, eta_V: 0.0303506}
        objective: 23000000.647594217
        modes: {nominal: -0.0833, common x0.6: 0.3574, common x1.4: 0.2682, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.471, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836, c_e x0.6: 0.3203,
          c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 2.31964, K_V2: 3.0, eta_V: 0.0303506}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3682, common x1.4: 0.3409, CL_delta_e x0.6: -0.0674,
          CL_delta_e x1.4: 0.5294}
        stage: refine
      - gains: {K_V1: 0.99115, K_V2: 3.0, eta_V: 0.0303506}
        objective: 24000000.552006222
        modes: {nominal: -0.0833, common x0.6: 0.3798, common x1.4: 0.2129, CL_delta_e x0.6: -0.0209,
          CL_delta_e x1.4: 0.4141, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3771, c_e x1.4: -0.0832}
        stage: refine
      - gains: {K_V1: 1.51628, K_V2: 2.32267, eta_V: 0.0303506}
        objective: 23000000.55984462
        modes: {nominal: -0.0833, common x0.6: 0.3653, common x1.4: 0.2689, CL_delta_e x0.6: -0.0802,
          CL_delta_e x1.4: 0.4659, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3376, c_e x1.4: -0.0832}
        stage: refine
    pair: {objective: 23000017.44143598, departed: 23, velocity_mean: 0.4802640862762928,
      altitude_mean: 16.96117189526558}
tbc:
  13:
    altitude:
      gains: {k1: 1.03142, k2: 2.53317, k3: 2.26676, k_i: 1.17306, omega_d: 1.76777}
      objective: 19000008.773003165
      departed: 19
      mean_cost: 8.773003164678812
      flown: 32
      refused_by_margin: 160
      wall_s: 297.3
      partner: {k_I: 0.81, k_P: 1.44}
      history:
      - gains: {k1: 1.04316, k2: 1.43483, k3: 1.76032, k_i: 0.230219, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: 0.5655}
        stage: initial
      - gains: {k1: 0.489967, k2: 0.378428, k3: 5.90583, k_i: 0.933751, omega_d: 2.5}
        objective: 23000012.715116978
        modes: {nominal: -0.0833, common x0.6: 0.1307, common x1.4: 0.2263, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3358, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.0657, c_e x1.4: -0.0831}
        stage: initial
      - gains: {k1: 0.396986, k2: 2.12378, k3: 4.35432, k_i: 2.87241, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0783, common x0.6: 0.6193}
        stage: initial
      - gains: {k1: 1.60515, k2: 0.339295, k3: 0.738414, k_i: 0.0815234, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.2194}
        stage: initial
      - gains: {k1: 1.79184, k2: 1.78696, k3: 3.48605, k_i: 0.437679, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.6691}
        stage: initial
      - gains: {k1: 0.710671, k2: 0.770035, k3: 0.581993, k_i: 0.267428, omega_d: 1.25}
        objective: 31000007.611214146
        modes: {nominal: -0.0833, common x0.6: 0.2272, common x1.4: -0.0561, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0813, CM_alpha x1.4: 0.0174,
          c_e x0.6: 0.453, c_e x1.4: -0.0819}
        stage: initial
      - gains: {k1: 0.734624, k2: 1.21985, k3: 0.896252, k_i: 1.09305, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2439, common x1.4: 0.5329}
        stage: initial
      - gains: {k1: 0.55289, k2: 0.913741, k3: 1.42642, k_i: 0.691947, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1607, common x1.4: 0.4388, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.0851}
        stage: initial
      - gains: {k1: 1.19511, k2: 2.47613, k3: 0.603251, k_i: 2.02338, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0595, common x0.6: 0.2452, common x1.4: 0.7998}
        stage: initial
      - gains: {k1: 0.827642, k2: 0.497715, k3: 1.96901, k_i: 1.70474, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4462, common x1.4: 0.1219, CL_delta_e x0.6: 0.0097,
          CL_delta_e x1.4: 0.081, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0014,
          c_e x0.6: 0.5297}
        stage: initial
      - gains: {k1: 0.416884, k2: 0.618734, k3: 5.66343, k_i: 0.093314, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0832, common x1.4: 0.119, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 1.7322}
        stage: initial
      - gains: {k1: 2.2202, k2: 0.449754, k3: 2.56484, k_i: 0.305584, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.8438}
        stage: initial
      - gains: {k1: 1.44953, k2: 0.596574, k3: 3.09963, k_i: 0.159712, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.3403}
        stage: initial
      - gains: {k1: 2.35592, k2: 2.73633, k3: 7.44645, k_i: 0.576074, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.5882}
        stage: initial
      - gains: {k1: 0.339759, k2: 1.013, k3: 1.27014, k_i: 0.13269, omega_d: 1.76777}
        objective: 31000007.787582897
        modes: {nominal: -0.0833, common x0.6: 0.0585, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0808, CM_alpha x1.4: -0.0858,
          c_e x0.6: 0.2668, c_e x1.4: -0.0816}
        stage: initial
      - gains: {k1: 2.61185, k2: 1.49506, k3: 9.68059, k_i: 0.0534596, omega_d: 10.0}
        objective: null
        modes: {nominal: 1.7813}
        stage: initial
      - gains: {k1: 0.81377, k2: 0.44571, k3: 5.37134, k_i: 0.455023, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.0765}
        stage: initial
      - gains: {k1: 1.16398, k2: 1.38237, k3: 1.73269, k_i: 0.115088, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0158}
        stage: initial
      - gains: {k1: 0.344026, k2: 0.469922, k3: 9.63431, k_i: 0.0691007, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.1207}
        stage: initial
      - gains: {k1: 2.64311, k2: 0.721276, k3: 8.20788, k_i: 2.51844, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.8354}
        stage: initial
      - gains: {k1: 0.496198, k2: 0.964653, k3: 0.693035, k_i: 0.101721, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.0165, common x1.4: 0.4226, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 2.5933}
        stage: initial
      - gains: {k1: 0.410528, k2: 1.77107, k3: 3.02084, k_i: 1.30241, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1742, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.34}
        stage: initial
      - gains: {k1: 0.556316, k2: 2.708, k3: 1.16784, k_i: 0.274307, omega_d: 1.76777}
        objective: 28000024.66827353
        modes: {nominal: -0.0833, common x0.6: 0.0729, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.036, CM_alpha x0.6: -0.0826, CM_alpha x1.4: -0.0839,
          c_e x0.6: 0.1293, c_e x1.4: -0.0828}
        stage: initial
      - gains: {k1: 0.701027, k2: 0.907593, k3: 6.30059, k_i: 0.0580687, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0922}
        stage: initial
      - gains: {k1: 1.64303, k2: 1.49395, k3: 0.948497, k_i: 0.14926, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.2917}
        stage: initial
      - gains: {k1: 1.37826, k2: 0.609741, k3: 0.861965, k_i: 0.184971, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0596}
        stage: initial
      - gains: {k1: 1.72685, k2: 0.319468, k3: 1.28427, k_i: 0.622605, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.3723}
        stage: initial
      - gains: {k1: 1.0397, k2: 2.04077, k3: 3.92188, k_i: 0.891527, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1213}
        stage: initial
      - gains: {k1: 0.398789, k2: 2.52865, k3: 0.557635, k_i: 0.380585, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0227, common x1.4: 0.1935, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7434}
        stage: initial
      - gains: {k1: 2.44547, k2: 0.624223, k3: 2.37298, k_i: 1.68161, omega_d: 7.07107}
        objective: null
        modes: {nominal: 1.0104}
        stage: initial
      - gains: {k1: 0.821982, k2: 0.348585, k3: 2.00977, k_i: 0.708483, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1341, common x1.4: 0.3905, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.5255}
        stage: initial
      - gains: {k1: 2.19032, k2: 1.15393, k3: 3.55427, k_i: 2.26262, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.9904}
        stage: initial
      - gains: {k1: 2.94211, k2: 0.488498, k3: 2.2402, k_i: 0.0519866, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.4462}
        stage: initial
      - gains: {k1: 0.417988, k2: 0.648735, k3: 4.24284, k_i: 1.3583, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2653, common x1.4: -0.0654, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1476}
        stage: initial
      - gains: {k1: 0.725701, k2: 0.394022, k3: 0.648707, k_i: 0.106728, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0831, common x0.6: 0.1318, common x1.4: 0.3879, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 0.7211}
        stage: initial
      - gains: {k1: 0.343348, k2: 1.11618, k3: 2.18701, k_i: 1.39386, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3181, common x1.4: 0.1949, CL_delta_e x0.6: -0.0572,
          CL_delta_e x1.4: 2.4517}
        stage: initial
      - gains: {k1: 2.08209, k2: 2.2762, k3: 0.540001, k_i: 0.120445, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.6196}
        stage: initial
      - gains: {k1: 2.58407, k2: 0.835764, k3: 2.80545, k_i: 0.205812, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.2146}
        stage: initial
      - gains: {k1: 1.39732, k2: 1.66946, k3: 8.20432, k_i: 0.268246, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.7617}
        stage: initial
      - gains: {k1: 0.601927, k2: 0.542742, k3: 6.65565, k_i: 0.436297, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.0541}
        stage: initial
      - gains: {k1: 0.479783, k2: 1.86489, k3: 8.84098, k_i: 0.597633, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.1742}
        stage: initial
      - gains: {k1: 1.20043, k2: 2.66537, k3: 1.80828, k_i: 0.0667532, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.0706}
        stage: initial
      - gains: {k1: 1.03291, k2: 0.321744, k3: 1.39851, k_i: 0.719487, omega_d: 1.25}
        objective: 30000031.77256112
        modes: {nominal: -0.0833, common x0.6: 0.3019, common x1.4: 0.2046, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0826, CM_alpha x1.4: -0.0401,
          c_e x0.6: 0.4609, c_e x1.4: -0.0828}
        stage: initial
      - gains: {k1: 0.948607, k2: 1.36614, k3: 1.02201, k_i: 1.93366, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.432, common x1.4: 0.5136}
        stage: initial
      - gains: {k1: 0.381295, k2: 2.02784, k3: 3.49445, k_i: 2.96705, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0377}
        stage: initial
      - gains: {k1: 1.91452, k2: 0.800274, k3: 0.844762, k_i: 0.35207, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.4905}
        stage: initial
      - gains: {k1: 1.48199, k2: 1.02721, k3: 4.95905, k_i: 0.98888, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.5698}
        stage: initial
      - gains: {k1: 0.635018, k2: 0.443373, k3: 1.07913, k_i: 0.14245, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.0845, common x1.4: 0.2898, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.6335}
        stage: initial
      - gains: {k1: 1.33379, k2: 2.27273, k3: 2.49314, k_i: 1.15041, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.2285}
        stage: initial
      - gains: {k1: 1.96485, k2: 0.308363, k3: 3.68796, k_i: 0.0528355, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.7563}
        stage: initial
      - gains: {k1: 0.616148, k2: 1.65595, k3: 0.723248, k_i: 2.07677, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4066, common x1.4: 0.5493}
        stage: initial
      - gains: {k1: 0.790105, k2: 0.782393, k3: 2.19751, k_i: 0.387561, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0429, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.7981}
        stage: initial
      - gains: {k1: 0.481143, k2: 0.494258, k3: 0.894351, k_i: 0.508338, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.208, common x1.4: 0.4522, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.9534}
        stage: initial
      - gains: {k1: 0.936065, k2: 0.677317, k3: 2.90237, k_i: 0.0888081, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0829, common x0.6: -0.0827, common x1.4: 0.3053, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 1.6204}
        stage: initial
      - gains: {k1: 0.576417, k2: 0.872663, k3: 7.71064, k_i: 0.944321, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.1168}
        stage: initial
      - gains: {k1: 0.458332, k2: 1.69485, k3: 1.35765, k_i: 1.53318, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4774, common x1.4: -0.0833, CL_delta_e x0.6: 0.1223,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: 0.1852,
          c_e x0.6: 0.6418}
        stage: initial
      - gains: {k1: 1.73229, k2: 0.55842, k3: 6.17901, k_i: 0.186236, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.8616}
        stage: initial
      - gains: {k1: 1.68096, k2: 1.2408, k3: 4.55499, k_i: 0.173242, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.5943}
        stage: initial
      - gains: {k1: 2.66664, k2: 2.01803, k3: 1.25256, k_i: 0.293285, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.1516}
        stage: initial
      - gains: {k1: 1.20165, k2: 0.378732, k3: 1.56618, k_i: 0.137975, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0173}
        stage: initial
      - gains: {k1: 0.362569, k2: 2.85243, k3: 0.521278, k_i: 0.652783, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0705, common x1.4: 0.3788, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.5546}
        stage: initial
      - gains: {k1: 0.308418, k2: 1.32622, k3: 0.751621, k_i: 0.372051, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0783, common x1.4: 0.4363, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.9502}
        stage: initial
      - gains: {k1: 1.07789, k2: 0.423003, k3: 9.48538, k_i: 2.68529, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.6961}
        stage: initial
      - gains: {k1: 2.51568, k2: 1.04632, k3: 5.4876, k_i: 0.079086, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.4479}
        stage: initial
      - gains: {k1: 1.03072, k2: 1.42959, k3: 0.961609, k_i: 0.23605, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0512, common x1.4: 0.6286}
        stage: initial
      - gains: {k1: 0.505528, k2: 0.857193, k3: 9.33776, k_i: 0.130073, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.2454}
        stage: initial
      - gains: {k1: 2.401, k2: 0.334508, k3: 1.87289, k_i: 0.4865, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.961}
        stage: initial
      - gains: {k1: 1.65537, k2: 0.415439, k3: 1.24105, k_i: 0.797878, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.2785}
        stage: initial
      - gains: {k1: 0.629147, k2: 2.12615, k3: 0.719612, k_i: 0.0978066, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0831, common x1.4: 0.5229}
        stage: initial
      - gains: {k1: 0.589132, k2: 0.804557, k3: 2.2675, k_i: 1.64546, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4811, common x1.4: -0.0833, CL_delta_e x0.6: 0.1343,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: 0.1719,
          c_e x0.6: 0.6303}
        stage: initial
      - gains: {k1: 2.70326, k2: 2.89831, k3: 0.840585, k_i: 2.16313, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.1535}
        stage: initial
      - gains: {k1: 1.73777, k2: 0.392975, k3: 1.57847, k_i: 0.617939, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.4019}
        stage: initial
      - gains: {k1: 0.379791, k2: 0.508137, k3: 1.49094, k_i: 0.328301, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.082, common x1.4: 0.3323, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.8411}
        stage: initial
      - gains: {k1: 0.796082, k2: 1.1975, k3: 5.88757, k_i: 2.4099, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1141}
        stage: initial
      - gains: {k1: 1.12363, k2: 0.95276, k3: 3.13025, k_i: 0.183905, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0859}
        stage: initial
      - gains: {k1: 0.3331, k2: 2.26096, k3: 7.97844, k_i: 1.19145, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0037}
        stage: initial
      - gains: {k1: 0.847888, k2: 1.63977, k3: 0.592722, k_i: 0.0547544, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0698, common x0.6: -0.0375, common x1.4: 0.4145, CL_delta_e x0.6: -0.0696,
          CL_delta_e x1.4: 1.0232}
        stage: initial
      - gains: {k1: 2.15485, k2: 0.537894, k3: 4.93423, k_i: 0.0703515, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.0908}
        stage: initial
      - gains: {k1: 1.29106, k2: 0.634048, k3: 4.17159, k_i: 0.868025, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.3251}
        stage: initial
      - gains: {k1: 0.416279, k2: 1.77281, k3: 3.68757, k_i: 0.15954, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0479, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.3213}
        stage: initial
      - gains: {k1: 1.47899, k2: 0.721944, k3: 3.91499, k_i: 1.40067, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.4485}
        stage: initial
      - gains: {k1: 0.342437, k2: 0.480473, k3: 4.65745, k_i: 0.300191, omega_d: 2.5}
        objective: 27000033.52925444
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.2378, CM_alpha x0.6: -0.0825, CM_alpha x1.4: -0.084,
          c_e x0.6: -0.0825, c_e x1.4: -0.0828}
        stage: initial
      - gains: {k1: 0.50851, k2: 2.60059, k3: 2.82971, k_i: 0.544352, omega_d: 1.76777}
        objective: 24000017.07484653
        modes: {nominal: -0.0833, common x0.6: 0.1318, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.1154, c_e x1.4: -0.0832}
        stage: initial
      - gains: {k1: 0.76522, k2: 0.400282, k3: 0.661811, k_i: 0.217344, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1461, common x1.4: 0.543}
        stage: initial
      - gains: {k1: 0.405397, k2: 0.664762, k3: 0.865388, k_i: 1.04909, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3298, common x1.4: 0.3571, CL_delta_e x0.6: 0.0026,
          CL_delta_e x1.4: 2.4572}
        stage: initial
      - gains: {k1: 2.8176, k2: 1.2146, k3: 9.09718, k_i: 0.255693, omega_d: 7.07107}
        objective: null
        modes: {nominal: 2.0413}
        stage: initial
      - gains: {k1: 1.03142, k2: 2.04134, k3: 1.52269, k_i: 1.17306, omega_d: 1.76777}
        objective: 22000011.16929936
        modes: {nominal: -0.0833, common x0.6: 0.3441, common x1.4: 0.2609, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4743, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3237, c_e x1.4: -0.0832}
        stage: initial
      - gains: {k1: 1.8372, k2: 0.384114, k3: 6.88071, k_i: 0.127189, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.0402}
        stage: initial
      - gains: {k1: 2.55455, k2: 0.896788, k3: 2.47746, k_i: 0.0918805, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.1605}
        stage: initial
      - gains: {k1: 1.31147, k2: 1.51495, k3: 0.92847, k_i: 0.163568, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0265}
        stage: initial
      - gains: {k1: 0.586121, k2: 0.324262, k3: 6.5266, k_i: 0.794829, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0015}
        stage: initial
      - gains: {k1: 1.10899, k2: 2.29087, k3: 2.15402, k_i: 0.422675, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.0056}
        stage: initial
      - gains: {k1: 0.621486, k2: 0.579639, k3: 5.11108, k_i: 2.16593, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0766, common x0.6: 0.3281, common x1.4: 0.2425, CL_delta_e x0.6: -0.0647,
          CL_delta_e x1.4: 2.5139}
        stage: initial
      - gains: {k1: 2.15797, k2: 0.97483, k3: 1.1548, k_i: 0.0701522, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.7118}
        stage: initial
      - gains: {k1: 0.372998, k2: 1.2921, k3: 0.550427, k_i: 0.0570923, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0443, common x1.4: 0.2098, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 4.6522}
        stage: initial
      - gains: {k1: 0.944877, k2: 1.85817, k3: 1.74491, k_i: 2.58184, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4307, common x1.4: 0.605}
        stage: initial
      - gains: {k1: 2.49137, k2: 0.426467, k3: 3.49246, k_i: 1.73181, omega_d: 7.07107}
        objective: null
        modes: {nominal: 1.1547}
        stage: initial
      - gains: {k1: 0.850699, k2: 2.5566, k3: 0.535317, k_i: 0.0533246, omega_d: 1.76777}
        objective: 27000053.325458746
        modes: {nominal: -0.0677, common x0.6: 0.0243, common x1.4: 0.0787, CL_delta_e x0.6: -0.0676,
          CL_delta_e x1.4: 0.3237, CM_alpha x0.6: -0.0604, CM_alpha x1.4: -0.0712,
          c_e x0.6: 0.0371, c_e x1.4: -0.0634}
        stage: initial
      - gains: {k1: 0.397148, k2: 0.497862, k3: 8.96072, k_i: 0.76439, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.1232}
        stage: initial
      - gains: {k1: 1.07066, k2: 1.16637, k3: 0.959152, k_i: 0.38166, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0266, common x1.4: 0.6983}
        stage: initial
      - gains: {k1: 0.325657, k2: 1.39831, k3: 1.35896, k_i: 0.115022, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: 0.1016, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 4.6288}
        stage: initial
      - gains: {k1: 1.19913, k2: 1.97073, k3: 4.62748, k_i: 0.0682615, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.3308}
        stage: initial
      - gains: {k1: 0.546661, k2: 0.996375, k3: 6.43985, k_i: 1.30929, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0304}
        stage: initial
      - gains: {k1: 0.491192, k2: 2.71707, k3: 2.0747, k_i: 1.90189, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3742, common x1.4: 0.2358, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.6447}
        stage: initial
      - gains: {k1: 1.84249, k2: 0.310334, k3: 1.17814, k_i: 0.244678, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.4545}
        stage: initial
      - gains: {k1: 1.28539, k2: 1.94307, k3: 4.7486, k_i: 0.601692, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.4036}
        stage: initial
      - gains: {k1: 2.11136, k2: 0.541832, k3: 7.64531, k_i: 0.0935402, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.3183}
        stage: initial
      - gains: {k1: 2.92291, k2: 0.937138, k3: 2.5478, k_i: 0.468533, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.4865}
        stage: initial
      - gains: {k1: 0.662005, k2: 0.801688, k3: 2.69671, k_i: 2.86251, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.0691}
        stage: initial
      - gains: {k1: 0.417322, k2: 0.376186, k3: 1.80505, k_i: 1.0461, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2887, common x1.4: 0.2236, CL_delta_e x0.6: -0.0568,
          CL_delta_e x1.4: 2.3791}
        stage: initial
      - gains: {k1: 1.63859, k2: 0.626622, k3: 0.782224, k_i: 0.212583, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.2473}
        stage: initial
      - gains: {k1: 0.75579, k2: 1.62192, k3: 0.611645, k_i: 0.166267, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0562, common x1.4: 0.5753}
        stage: initial
      - gains: {k1: 1.88787, k2: 0.371006, k3: 3.51443, k_i: 0.0742364, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.682}
        stage: initial
      - gains: {k1: 2.36993, k2: 0.760188, k3: 1.37676, k_i: 0.164262, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.913}
        stage: initial
      - gains: {k1: 1.24664, k2: 1.11538, k3: 1.55621, k_i: 1.16879, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0286}
        stage: initial
      - gains: {k1: 0.550146, k2: 0.645795, k3: 1.08102, k_i: 0.113365, omega_d: 1.76777}
        objective: 31000009.648751423
        modes: {nominal: -0.0832, common x0.6: 0.1065, common x1.4: 0.0322, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0832, CM_alpha x0.6: -0.0786, CM_alpha x1.4: -0.089,
          c_e x0.6: 0.3066, c_e x1.4: -0.0801}
        stage: initial
      - gains: {k1: 1.03198, k2: 2.00652, k3: 3.01944, k_i: 2.44847, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0393}
        stage: initial
      - gains: {k1: 0.411129, k2: 0.887937, k3: 0.67088, k_i: 0.0886199, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.0461, common x1.4: 0.2557, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 0.5189}
        stage: initial
      - gains: {k1: 0.883317, k2: 0.486723, k3: 5.4241, k_i: 1.96482, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1383}
        stage: initial
      - gains: {k1: 0.717312, k2: 0.32961, k3: 2.58207, k_i: 0.24114, omega_d: 1.25}
        objective: 31000005.294327855
        modes: {nominal: -0.0833, common x0.6: 0.1598, common x1.4: 0.0105, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0814, CM_alpha x1.4: -0.0851,
          c_e x0.6: 0.3171, c_e x1.4: -0.082}
        stage: initial
      - gains: {k1: 1.50749, k2: 0.594707, k3: 1.00066, k_i: 1.77893, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.1675}
        stage: initial
      - gains: {k1: 0.372166, k2: 1.9377, k3: 4.68352, k_i: 0.0628864, omega_d: 2.5}
        objective: 23000025.6971029
        modes: {nominal: -0.0832, common x0.6: -0.0833, common x1.4: -0.0358, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.4578, CM_alpha x0.6: -0.0816, CM_alpha x1.4: -0.0847,
          c_e x0.6: -0.0855, c_e x1.4: -0.0822}
        stage: initial
      - gains: {k1: 1.37967, k2: 1.37196, k3: 0.780976, k_i: 1.05348, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.0639}
        stage: initial
      - gains: {k1: 0.506261, k2: 2.9759, k3: 6.33761, k_i: 0.810205, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.0515}
        stage: initial
      - gains: {k1: 0.310964, k2: 0.949809, k3: 0.527949, k_i: 0.221849, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0871, common x1.4: 0.4439, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.8875}
        stage: initial
      - gains: {k1: 0.669753, k2: 1.48182, k3: 7.18313, k_i: 0.555458, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1832}
        stage: initial
      - gains: {k1: 2.1286, k2: 0.447074, k3: 8.58267, k_i: 0.303083, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.4406}
        stage: initial
      - gains: {k1: 2.72956, k2: 2.56963, k3: 2.00095, k_i: 0.450763, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.285}
        stage: initial
      - gains: {k1: 0.915343, k2: 1.02528, k3: 6.09039, k_i: 0.110532, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.2223}
        stage: initial
      - gains: {k1: 0.522954, k2: 2.40981, k3: 1.29395, k_i: 0.182543, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.4041, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.8953}
        stage: initial
      - gains: {k1: 0.357906, k2: 0.364044, k3: 0.615232, k_i: 1.43724, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0655}
        stage: initial
      - gains: {k1: 1.64856, k2: 0.4485, k3: 2.18089, k_i: 0.488234, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.402}
        stage: initial
      - gains: {k1: 1.02118, k2: 0.563104, k3: 8.49748, k_i: 0.0721383, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.4887}
        stage: initial
      - gains: {k1: 0.765227, k2: 0.618797, k3: 4.59538, k_i: 0.0601774, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0493}
        stage: initial
      - gains: {k1: 0.624414, k2: 0.720327, k3: 7.51556, k_i: 0.0861426, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1586}
        stage: initial
      - gains: {k1: 2.85148, k2: 0.302523, k3: 3.60315, k_i: 0.36788, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.5081}
        stage: initial
      - gains: {k1: 2.16304, k2: 1.22351, k3: 0.862538, k_i: 1.39017, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.7015}
        stage: initial
      - gains: {k1: 0.58238, k2: 1.69205, k3: 2.24295, k_i: 0.154181, omega_d: 1.76777}
        objective: 27000029.074207462
        modes: {nominal: -0.0833, common x0.6: 0.0582, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0821, CM_alpha x1.4: -0.0843,
          c_e x0.6: 0.0794, c_e x1.4: -0.0825}
        stage: initial
      - gains: {k1: 1.30332, k2: 1.5427, k3: 0.524414, k_i: 2.18362, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0217}
        stage: initial
      - gains: {k1: 1.85279, k2: 2.96665, k3: 0.934635, k_i: 2.98708, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.4994}
        stage: initial
      - gains: {k1: 2.58956, k2: 0.838681, k3: 2.81059, k_i: 0.614342, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.23}
        stage: initial
      - gains: {k1: 0.314632, k2: 2.08298, k3: 5.01333, k_i: 0.23656, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.0102, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.4735}
        stage: initial
      - gains: {k1: 0.457209, k2: 1.4092, k3: 1.64318, k_i: 0.775861, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3311, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0831, CM_alpha x1.4: 0.0065,
          c_e x0.6: 0.5096}
        stage: initial
      - gains: {k1: 1.20053, k2: 0.477882, k3: 1.12778, k_i: 1.07596, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.064, common x0.6: 0.2137, common x1.4: 0.7227}
        stage: initial
      - gains: {k1: 0.358383, k2: 0.457266, k3: 5.00208, k_i: 0.0741039, omega_d: 2.5}
        objective: 27000057.393769436
        modes: {nominal: -0.0832, common x0.6: -0.0831, common x1.4: -0.0485, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.2284, CM_alpha x0.6: -0.0793, CM_alpha x1.4: -0.0877,
          c_e x0.6: -0.0915, c_e x1.4: -0.0806}
        stage: initial
      - gains: {k1: 0.335472, k2: 0.679391, k3: 1.53609, k_i: 0.213837, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0109, common x1.4: 0.3148, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.8282}
        stage: initial
      - gains: {k1: 2.73049, k2: 0.715058, k3: 2.15609, k_i: 0.117036, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.2724}
        stage: initial
      - gains: {k1: 2.56948, k2: 1.98237, k3: 0.609479, k_i: 0.0961773, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.0118}
        stage: initial
      - gains: {k1: 0.773832, k2: 2.77623, k3: 4.25426, k_i: 2.74079, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0557, common x0.6: 0.5829}
        stage: initial
      - gains: {k1: 0.916387, k2: 2.45382, k3: 1.54861, k_i: 2.2236, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3498, common x1.4: 0.5969}
        stage: initial
      - gains: {k1: 1.18899, k2: 1.14882, k3: 0.851447, k_i: 0.610056, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0994, common x1.4: 0.7061}
        stage: initial
      - gains: {k1: 2.0007, k2: 0.593428, k3: 7.84153, k_i: 0.732683, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.2659}
        stage: initial
      - gains: {k1: 0.578445, k2: 1.83965, k3: 3.36641, k_i: 1.43717, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4263, common x1.4: -0.006, CL_delta_e x0.6: -0.0026,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: -0.0273,
          c_e x0.6: 0.5152}
        stage: initial
      - gains: {k1: 0.50772, k2: 0.996369, k3: 3.17633, k_i: 0.267824, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0713, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.4077}
        stage: initial
      - gains: {k1: 1.62525, k2: 0.319484, k3: 1.02861, k_i: 1.18217, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.2327}
        stage: initial
      - gains: {k1: 1.7981, k2: 0.3838, k3: 0.596757, k_i: 0.058921, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.3169}
        stage: initial
      - gains: {k1: 0.655762, k2: 0.512667, k3: 2.61346, k_i: 0.936246, omega_d: 1.76777}
        objective: 27000016.91495464
        modes: {nominal: -0.0833, common x0.6: 0.306, common x1.4: -0.0524, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.3993, c_e x1.4: -0.0831}
        stage: initial
      - gains: {k1: 1.06772, k2: 0.891622, k3: 9.79286, k_i: 0.363124, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.7169}
        stage: initial
      - gains: {k1: 0.425478, k2: 1.51903, k3: 1.1904, k_i: 0.178425, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: 0.3444, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.3776}
        stage: initial
      - gains: {k1: 1.37304, k2: 1.43263, k3: 6.10096, k_i: 0.447429, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.604}
        stage: initial
      - gains: {k1: 1.03142, k2: 2.04134, k3: 1.52269, k_i: 1.95699, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4785, common x1.4: 0.2598, CL_delta_e x0.6: -0.0622,
          CL_delta_e x1.4: 0.5415}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 1.52269, k_i: 0.703156, omega_d: 1.76777}
        objective: 23000016.117413837
        modes: {nominal: -0.0833, common x0.6: 0.2418, common x1.4: 0.2616, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4371, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.2119, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 1.52269, k_i: 1.17306, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2727, common x1.4: 0.3573, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.2744}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 19000009.875843227
        modes: {nominal: -0.0652, common x0.6: 0.3395, common x1.4: 0.3586, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4369, CM_alpha x0.6: -0.0656, CM_alpha x1.4: -0.065,
          c_e x0.6: 0.268, c_e x1.4: -0.0789}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 1.04709, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3413, common x1.4: 0.2007, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5007}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.72217, k3: 1.52269, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3302, common x1.4: 0.2785, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5424}
        stage: refine
      - gains: {k1: 1.03142, k2: 1.53079, k3: 1.52269, k_i: 1.17306, omega_d: 1.76777}
        objective: 24000013.148212813
        modes: {nominal: -0.0833, common x0.6: 0.352, common x1.4: 0.248, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4123, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.3698, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.37542, k2: 2.04134, k3: 1.52269, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.1424}
        stage: refine
      - gains: {k1: 0.773457, k2: 2.04134, k3: 1.52269, k_i: 1.17306, omega_d: 1.76777}
        objective: 24000012.53976648
        modes: {nominal: -0.0833, common x0.6: 0.3564, common x1.4: 0.0095, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.2224, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3966, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.37542, k2: 2.04134, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.2113}
        stage: refine
      - gains: {k1: 0.773457, k2: 2.04134, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 21000010.96163792
        modes: {nominal: -0.0833, common x0.6: 0.3487, common x1.4: 0.062, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1845, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3487, c_e x1.4: -0.0833}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.21433, k_i: 1.17306, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0616, common x0.6: 0.2711, common x1.4: 0.3653, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.2408}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.72217, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0553, common x0.6: 0.3248, common x1.4: 0.3771, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5059}
        stage: refine
      - gains: {k1: 1.03142, k2: 1.53079, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 22000010.688691873
        modes: {nominal: -0.0725, common x0.6: 0.3473, common x1.4: 0.345, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3745, CM_alpha x0.6: -0.0729, CM_alpha x1.4: -0.0723,
          c_e x0.6: 0.319, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 3.22011, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0365}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.21433, k_i: 1.95699, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0662, common x0.6: 0.4784, common x1.4: 0.3575, CL_delta_e x0.6: -0.0768,
          CL_delta_e x1.4: 0.5036}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.21433, k_i: 0.703156, omega_d: 1.76777}
        objective: 22000013.446529113
        modes: {nominal: -0.0645, common x0.6: 0.2358, common x1.4: 0.3593, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4, CM_alpha x0.6: -0.065, CM_alpha x1.4: -0.0644, c_e x0.6: 0.1471,
          c_e x1.4: -0.0794}
        stage: refine
      - gains: {k1: 1.19107, k2: 2.04134, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0632}
        stage: refine
      - gains: {k1: 0.893175, k2: 2.04134, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 20000010.256173834
        modes: {nominal: -0.0833, common x0.6: 0.344, common x1.4: 0.1996, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3021, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3123, c_e x1.4: -0.0833}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.67027, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0192}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 1.83623, k_i: 1.17306, omega_d: 1.76777}
        objective: 20000010.46886155
        modes: {nominal: -0.0833, common x0.6: 0.3429, common x1.4: 0.3051, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4571, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.3001, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.3573, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 19000009.17948076
        modes: {nominal: -0.0606, common x0.6: 0.333, common x1.4: 0.3672, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4709, CM_alpha x0.6: -0.061, CM_alpha x1.4: -0.0604,
          c_e x0.6: 0.2326, c_e x1.4: -0.072}
        stage: refine
      - gains: {k1: 1.03142, k2: 1.76772, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 21000009.8569014
        modes: {nominal: -0.0691, common x0.6: 0.3442, common x1.4: 0.3513, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4045, CM_alpha x0.6: -0.0695, CM_alpha x1.4: -0.0689,
          c_e x0.6: 0.2965, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.21433, k_i: 1.51515, omega_d: 1.76777}
        objective: 20000007.846508723
        modes: {nominal: -0.0656, common x0.6: 0.4052, common x1.4: 0.3581, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4651, CM_alpha x0.6: -0.0661, CM_alpha x1.4: -0.0654,
          c_e x0.6: 0.3446, c_e x1.4: -0.0786}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.04134, k3: 2.21433, k_i: 0.908209, omega_d: 1.76777}
        objective: 20000011.374389112
        modes: {nominal: -0.0648, common x0.6: 0.2828, common x1.4: 0.359, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4158, CM_alpha x0.6: -0.0653, CM_alpha x1.4: -0.0646,
          c_e x0.6: 0.2024, c_e x1.4: -0.0792}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.3573, k3: 2.67027, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0145}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.3573, k3: 1.83623, k_i: 1.17306, omega_d: 1.76777}
        objective: 19000010.083894953
        modes: {nominal: -0.0833, common x0.6: 0.3366, common x1.4: 0.3135, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4909, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2672, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.3573, k3: 2.43164, k_i: 1.17306, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0387}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.3573, k3: 2.01644, k_i: 1.17306, omega_d: 1.76777}
        objective: 19000009.609326094
        modes: {nominal: -0.0805, common x0.6: 0.3351, common x1.4: 0.339, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4813, CM_alpha x0.6: -0.081, CM_alpha x1.4: -0.0804,
          c_e x0.6: 0.2512, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.53317, k3: 2.21433, k_i: 1.17306, omega_d: 1.76777}
        objective: 19000008.867291607
        modes: {nominal: -0.058, common x0.6: 0.3292, common x1.4: 0.3719, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4884, CM_alpha x0.6: -0.0585, CM_alpha x1.4: -0.0579,
          c_e x0.6: 0.212, c_e x1.4: -0.0682}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.53317, k3: 2.21433, k_i: 1.33318, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0583, common x0.6: 0.3617, common x1.4: 0.3717, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5015}
        stage: refine
      - gains: {k1: 1.03142, k2: 2.53317, k3: 2.26676, k_i: 1.17306, omega_d: 1.76777}
        objective: 19000008.773003165
        modes: {nominal: -0.0527, common x0.6: 0.3285, common x1.4: 0.3794, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4857, CM_alpha x0.6: -0.0532, CM_alpha x1.4: -0.0526,
          c_e x0.6: 0.2067, c_e x1.4: -0.0629}
        stage: refine
    velocity:
      gains: {k_I: 0.0566765, k_P: 1.17758}
      objective: 18000001.466912806
      departed: 18
      mean_cost: 1.4669128060340881
      flown: 32
      refused_by_margin: 11
      wall_s: 221.3
      partner: {k1: 1.03142, k2: 2.53317, k3: 2.26676, k_i: 1.17306, omega_d: 1.76777}
      history:
      - gains: {k_I: 2.45913, k_P: 0.561521}
        objective: 21000000.890516616
        modes: {nominal: -0.0522, common x0.6: 0.3622, common x1.4: 0.3808, CL_delta_e x0.6: -0.0558,
          CL_delta_e x1.4: 0.388, CM_alpha x0.6: -0.0526, CM_alpha x1.4: -0.0519,
          c_e x0.6: 0.3494, c_e x1.4: -0.0625}
        stage: initial
      - gains: {k_I: 0.61609, k_P: 2.01054}
        objective: null
        modes: {nominal: -0.0531, common x0.6: 0.3321, common x1.4: 0.3785, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5391}
        stage: initial
      - gains: {k_I: 0.0794762, k_P: 0.187076}
        objective: 18000004.716517475
        modes: {nominal: -0.0519, common x0.6: 0.2831, common x1.4: 0.3814, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4074, CM_alpha x0.6: -0.0524, CM_alpha x1.4: -0.0517,
          c_e x0.6: 0.0701, c_e x1.4: -0.0623}
        stage: initial
      - gains: {k_I: 1.30169, k_P: 0.130755}
        objective: 22000002.269227155
        modes: {nominal: -0.0519, common x0.6: 0.2973, common x1.4: 0.3815, CL_delta_e x0.6: -0.055,
          CL_delta_e x1.4: 0.3822, CM_alpha x0.6: -0.0359, CM_alpha x1.4: -0.0517,
          c_e x0.6: 0.1243, c_e x1.4: -0.0539}
        stage: initial
      - gains: {k_I: 0.193401, k_P: 0.988336}
        objective: 19000001.668038286
        modes: {nominal: -0.0525, common x0.6: 0.3094, common x1.4: 0.3801, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4571, CM_alpha x0.6: -0.0529, CM_alpha x1.4: -0.0523,
          c_e x0.6: 0.1546, c_e x1.4: -0.0627}
        stage: initial
      - gains: {k_I: 0.0850782, k_P: 0.189323}
        objective: 18000004.736312054
        modes: {nominal: -0.0519, common x0.6: 0.2832, common x1.4: 0.3814, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4075, CM_alpha x0.6: -0.0524, CM_alpha x1.4: -0.0517,
          c_e x0.6: 0.0705, c_e x1.4: -0.0623}
        stage: initial
      - gains: {k_I: 2.30331, k_P: 0.483031}
        objective: 21000001.07388555
        modes: {nominal: -0.0521, common x0.6: 0.3543, common x1.4: 0.381, CL_delta_e x0.6: -0.0585,
          CL_delta_e x1.4: 0.3852, CM_alpha x0.6: -0.0526, CM_alpha x1.4: -0.0519,
          c_e x0.6: 0.3374, c_e x1.4: -0.0624}
        stage: initial
      - gains: {k_I: 0.237102, k_P: 0.392991}
        objective: 18000003.219996635
        modes: {nominal: -0.0521, common x0.6: 0.2919, common x1.4: 0.3811, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4161, CM_alpha x0.6: -0.0526, CM_alpha x1.4: -0.0519,
          c_e x0.6: 0.1006, c_e x1.4: -0.0624}
        stage: initial
      - gains: {k_I: 1.0722, k_P: 0.288534}
        objective: 20000002.171835557
        modes: {nominal: -0.052, common x0.6: 0.3004, common x1.4: 0.3813, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3953, CM_alpha x0.6: -0.0525, CM_alpha x1.4: -0.0518,
          c_e x0.6: 0.1348, c_e x1.4: -0.0623}
        stage: initial
      - gains: {k_I: 0.126063, k_P: 1.80077}
        objective: null
        modes: {nominal: -0.053, common x0.6: 0.3233, common x1.4: 0.3788, CL_delta_e x0.6: -0.0726,
          CL_delta_e x1.4: 0.5249}
        stage: initial
      - gains: {k_I: 0.442166, k_P: 2.72645}
        objective: null
        modes: {nominal: -0.0536, common x0.6: 0.3343, common x1.4: 0.3773, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6059}
        stage: initial
      - gains: {k_I: 0.175665, k_P: 0.119939}
        objective: 18000005.839318454
        modes: {nominal: -0.0519, common x0.6: 0.2812, common x1.4: 0.3815, CL_delta_e x0.6: -0.053,
          CL_delta_e x1.4: 0.4023, CM_alpha x0.6: -0.0524, CM_alpha x1.4: -0.0517,
          c_e x0.6: 0.0626, c_e x1.4: -0.0564}
        stage: initial
      - gains: {k_I: 1.40303, k_P: 0.753085}
        objective: 20000001.109464545
        modes: {nominal: -0.0523, common x0.6: 0.3275, common x1.4: 0.3805, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4207, CM_alpha x0.6: -0.0528, CM_alpha x1.4: -0.0521,
          c_e x0.6: 0.2278, c_e x1.4: -0.0626}
        stage: initial
      - gains: {k_I: 0.688505, k_P: 1.58304}
        objective: 19000001.001990873
        modes: {nominal: -0.0528, common x0.6: 0.3285, common x1.4: 0.3792, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4997, CM_alpha x0.6: -0.0533, CM_alpha x1.4: -0.0527,
          c_e x0.6: 0.2033, c_e x1.4: -0.063}
        stage: initial
      - gains: {k_I: 0.0623848, k_P: 1.16204}
        objective: 18000001.485151574
        modes: {nominal: -0.0526, common x0.6: 0.3116, common x1.4: 0.3799, CL_delta_e x0.6: -0.0559,
          CL_delta_e x1.4: 0.4722, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.1588, c_e x1.4: -0.0559}
        stage: initial
      - gains: {k_I: 0.369646, k_P: 0.344126}
        objective: 18000003.45487828
        modes: {nominal: -0.052, common x0.6: 0.2915, common x1.4: 0.3812, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.411, CM_alpha x0.6: -0.0525, CM_alpha x1.4: -0.0518,
          c_e x0.6: 0.0991, c_e x1.4: -0.0624}
        stage: initial
      - gains: {k_I: 0.297059, k_P: 0.362204}
        objective: 18000003.348588124
        modes: {nominal: -0.052, common x0.6: 0.2914, common x1.4: 0.3811, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4133, CM_alpha x0.6: -0.0525, CM_alpha x1.4: -0.0518,
          c_e x0.6: 0.0988, c_e x1.4: -0.0624}
        stage: initial
      - gains: {k_I: 0.451548, k_P: 1.29205}
        objective: 19000001.26776145
        modes: {nominal: -0.0527, common x0.6: 0.32, common x1.4: 0.3797, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4776, CM_alpha x0.6: -0.0531, CM_alpha x1.4: -0.0525,
          c_e x0.6: 0.1834, c_e x1.4: -0.0628}
        stage: initial
      - gains: {k_I: 2.67573, k_P: 1.89006}
        objective: null
        modes: {nominal: -0.053, common x0.6: 0.3642, common x1.4: 0.3787, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.508}
        stage: initial
      - gains: {k_I: 0.612521, k_P: 0.13093}
        objective: 22000004.175655276
        modes: {nominal: -0.0519, common x0.6: 0.2852, common x1.4: 0.3815, CL_delta_e x0.6: -0.0514,
          CL_delta_e x1.4: 0.395, CM_alpha x0.6: -0.0524, CM_alpha x1.4: -0.0517,
          c_e x0.6: 0.0729, c_e x1.4: -0.0571}
        stage: initial
      - gains: {k_I: 0.104075, k_P: 1.16204}
        objective: 19000001.45256403
        modes: {nominal: -0.0526, common x0.6: 0.3122, common x1.4: 0.3799, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4717, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.1607, c_e x1.4: -0.0628}
        stage: refine
      - gains: {k_I: 0.05, k_P: 1.16204}
        objective: null
        modes: {nominal: -0.0439}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 1.77771}
        objective: null
        modes: {nominal: -0.0355}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 0.759592}
        objective: 18000002.037229363
        modes: {nominal: -0.0523, common x0.6: 0.3016, common x1.4: 0.3805, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4425, CM_alpha x0.6: -0.0528, CM_alpha x1.4: -0.0521,
          c_e x0.6: 0.1315, c_e x1.4: -0.0626}
        stage: refine
      - gains: {k_I: 0.0805774, k_P: 1.16204}
        objective: 19000001.446547244
        modes: {nominal: -0.0526, common x0.6: 0.3119, common x1.4: 0.3799, CL_delta_e x0.6: -0.0735,
          CL_delta_e x1.4: 0.472, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524, c_e x0.6: 0.1596,
          c_e x1.4: -0.0628}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 1.43728}
        objective: null
        modes: {nominal: -0.0444}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 0.939508}
        objective: 18000001.746923752
        modes: {nominal: -0.0524, common x0.6: 0.3064, common x1.4: 0.3802, CL_delta_e x0.6: -0.0712,
          CL_delta_e x1.4: 0.4553, CM_alpha x0.6: -0.0529, CM_alpha x1.4: -0.0522,
          c_e x0.6: 0.1453, c_e x1.4: -0.0627}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 1.29235}
        objective: null
        modes: {nominal: -0.0498}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 1.04487}
        objective: 18000001.612281837
        modes: {nominal: -0.0525, common x0.6: 0.309, common x1.4: 0.38, CL_delta_e x0.6: -0.063,
          CL_delta_e x1.4: 0.4632, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0523,
          c_e x0.6: 0.1521, c_e x1.4: -0.0627}
        stage: refine
      - gains: {k_I: 0.0709, k_P: 1.16204}
        objective: 19000001.443430588
        modes: {nominal: -0.0526, common x0.6: 0.3117, common x1.4: 0.3799, CL_delta_e x0.6: -0.0646,
          CL_delta_e x1.4: 0.4721, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.1592, c_e x1.4: -0.0628}
        stage: refine
      - gains: {k_I: 0.0548923, k_P: 1.16204}
        objective: null
        modes: {nominal: -0.049}
        stage: refine
      - gains: {k_I: 0.0665062, k_P: 1.16204}
        objective: 19000001.441891067
        modes: {nominal: -0.0526, common x0.6: 0.3117, common x1.4: 0.3799, CL_delta_e x0.6: -0.0611,
          CL_delta_e x1.4: 0.4722, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.159, c_e x1.4: -0.0611}
        stage: refine
      - gains: {k_I: 0.0585188, k_P: 1.16204}
        objective: 18000001.483022485
        modes: {nominal: -0.0525, common x0.6: 0.3116, common x1.4: 0.3799, CL_delta_e x0.6: -0.0525,
          CL_delta_e x1.4: 0.4723, CM_alpha x0.6: -0.0525, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.1586, c_e x1.4: -0.0525}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 1.22546}
        objective: 19000001.378488608
        modes: {nominal: -0.0526, common x0.6: 0.313, common x1.4: 0.3798, CL_delta_e x0.6: -0.0527,
          CL_delta_e x1.4: 0.4773, CM_alpha x0.6: -0.0527, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.162, c_e x1.4: -0.0527}
        stage: refine
      - gains: {k_I: 0.0623848, k_P: 1.1019}
        objective: 18000001.54762295
        modes: {nominal: -0.0525, common x0.6: 0.3103, common x1.4: 0.38, CL_delta_e x0.6: -0.0593,
          CL_delta_e x1.4: 0.4676, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0523,
          c_e x0.6: 0.1555, c_e x1.4: -0.0593}
        stage: refine
      - gains: {k_I: 0.0585188, k_P: 1.22546}
        objective: null
        modes: {nominal: -0.0495}
        stage: refine
      - gains: {k_I: 0.0585188, k_P: 1.1019}
        objective: 18000001.54557848
        modes: {nominal: -0.0525, common x0.6: 0.3102, common x1.4: 0.38, CL_delta_e x0.6: -0.0556,
          CL_delta_e x1.4: 0.4676, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0523,
          c_e x0.6: 0.1553, c_e x1.4: -0.0556}
        stage: refine
      - gains: {k_I: 0.0604209, k_P: 1.16204}
        objective: 18000001.484012295
        modes: {nominal: -0.0526, common x0.6: 0.3116, common x1.4: 0.3799, CL_delta_e x0.6: -0.0542,
          CL_delta_e x1.4: 0.4723, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.1587, c_e x1.4: -0.0542}
        stage: refine
      - gains: {k_I: 0.0566765, k_P: 1.16204}
        objective: 18000001.48208857
        modes: {nominal: -0.0507, common x0.6: 0.3115, common x1.4: 0.3799, CL_delta_e x0.6: -0.0507,
          CL_delta_e x1.4: 0.4723, CM_alpha x0.6: -0.0507, CM_alpha x1.4: -0.0507,
          c_e x0.6: 0.1586, c_e x1.4: -0.0508}
        stage: refine
      - gains: {k_I: 0.0585188, k_P: 1.19333}
        objective: 19000001.407809798
        modes: {nominal: -0.051, common x0.6: 0.3122, common x1.4: 0.3798, CL_delta_e x0.6: -0.051,
          CL_delta_e x1.4: 0.4748, CM_alpha x0.6: -0.051, CM_alpha x1.4: -0.051, c_e x0.6: 0.1603,
          c_e x1.4: -0.051}
        stage: refine
      - gains: {k_I: 0.0585188, k_P: 1.13157}
        objective: 18000001.51402634
        modes: {nominal: -0.0525, common x0.6: 0.3109, common x1.4: 0.3799, CL_delta_e x0.6: -0.054,
          CL_delta_e x1.4: 0.4699, CM_alpha x0.6: -0.053, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.157, c_e x1.4: -0.054}
        stage: refine
      - gains: {k_I: 0.0566765, k_P: 1.19333}
        objective: null
        modes: {nominal: -0.0493}
        stage: refine
      - gains: {k_I: 0.0566765, k_P: 1.17758}
        objective: 18000001.466912806
        modes: {nominal: -0.05, common x0.6: 0.3119, common x1.4: 0.3798, CL_delta_e x0.6: -0.05,
          CL_delta_e x1.4: 0.4735, CM_alpha x0.6: -0.05, CM_alpha x1.4: -0.05, c_e x0.6: 0.1594,
          c_e x1.4: -0.05}
        stage: refine
    pair: {objective: 18000010.985352386, departed: 18, velocity_mean: 1.4669128060340881,
      altitude_mean: 9.518439579755068}
  14:
    altitude:
      gains: {k1: 1.10056, k2: 2.15694, k3: 1.65446, k_i: 0.502685, omega_d: 1.76777}
      objective: 23000017.05978959
      departed: 23
      mean_cost: 17.059789590537548
      flown: 32
      refused_by_margin: 163
      wall_s: 329.6
      partner: {k_I: 0.81, k_P: 1.44}
      history:
      - gains: {k1: 1.6355, k2: 0.386604, k3: 0.689495, k_i: 0.100702, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.2286}
        stage: initial
      - gains: {k1: 0.33811, k2: 1.63759, k3: 5.70023, k_i: 0.0727818, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0833, common x1.4: 0.0929, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 2.3818}
        stage: initial
      - gains: {k1: 1.42867, k2: 0.974135, k3: 0.570312, k_i: 0.477585, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0689}
        stage: initial
      - gains: {k1: 0.81287, k2: 0.792812, k3: 1.91223, k_i: 0.685045, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1101, common x1.4: 0.407, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.5977}
        stage: initial
      - gains: {k1: 0.975168, k2: 0.477437, k3: 9.02764, k_i: 1.65326, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.5774}
        stage: initial
      - gains: {k1: 1.80402, k2: 1.20371, k3: 6.62754, k_i: 1.35599, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.9977}
        stage: initial
      - gains: {k1: 2.26709, k2: 2.00595, k3: 0.990338, k_i: 0.370232, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.7803}
        stage: initial
      - gains: {k1: 0.496959, k2: 0.315995, k3: 0.820728, k_i: 1.86751, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.025}
        stage: initial
      - gains: {k1: 0.618796, k2: 0.915769, k3: 1.17237, k_i: 2.68896, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0147}
        stage: initial
      - gains: {k1: 0.863271, k2: 2.57164, k3: 2.30783, k_i: 1.06379, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2248, common x1.4: 0.2005, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1372}
        stage: initial
      - gains: {k1: 0.570228, k2: 2.81762, k3: 1.50104, k_i: 0.155005, omega_d: 1.25}
        objective: 28000032.134169105
        modes: {nominal: -0.0833, common x0.6: 0.0968, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.208, c_e x1.4: -0.0826}
        stage: initial
      - gains: {k1: 1.1407, k2: 0.403733, k3: 3.28051, k_i: 0.0623102, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.0892}
        stage: initial
      - gains: {k1: 0.374881, k2: 0.606523, k3: 4.08179, k_i: 0.596676, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0163, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.5647}
        stage: initial
      - gains: {k1: 0.445417, k2: 1.34585, k3: 1.84644, k_i: 0.138139, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: 0.3312, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 2.0329}
        stage: initial
      - gains: {k1: 2.21546, k2: 1.83413, k3: 6.88286, k_i: 0.187167, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.3508}
        stage: initial
      - gains: {k1: 2.87199, k2: 0.629845, k3: 3.06608, k_i: 0.281973, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.4638}
        stage: initial
      - gains: {k1: 0.456355, k2: 0.414178, k3: 5.03015, k_i: 2.47245, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0296}
        stage: initial
      - gains: {k1: 0.69824, k2: 0.747087, k3: 2.28453, k_i: 0.120639, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0831, common x1.4: 0.2827, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 1.448}
        stage: initial
      - gains: {k1: 1.18776, k2: 0.351119, k3: 0.664562, k_i: 1.1167, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2926, common x1.4: 0.6303}
        stage: initial
      - gains: {k1: 1.63554, k2: 1.00541, k3: 8.26913, k_i: 0.293739, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.0402}
        stage: initial
      - gains: {k1: 0.556915, k2: 2.18918, k3: 2.16927, k_i: 2.19746, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5492}
        stage: initial
      - gains: {k1: 1.0588, k2: 1.67368, k3: 0.523611, k_i: 0.893989, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1207, common x1.4: 0.724}
        stage: initial
      - gains: {k1: 2.84202, k2: 0.46516, k3: 9.60603, k_i: 0.0967781, omega_d: 3.53553}
        objective: null
        modes: {nominal: 2.1343}
        stage: initial
      - gains: {k1: 0.335152, k2: 1.22568, k3: 1.85273, k_i: 0.0710692, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0831, common x1.4: 0.0256, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 4.6247}
        stage: initial
      - gains: {k1: 0.463823, k2: 2.86532, k3: 0.839649, k_i: 0.784869, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0533, common x1.4: 0.4538, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.9556}
        stage: initial
      - gains: {k1: 2.53492, k2: 2.28547, k3: 3.24571, k_i: 0.473514, omega_d: 1.25}
        objective: null
        modes: {nominal: 1.2315}
        stage: initial
      - gains: {k1: 1.70682, k2: 0.6335, k3: 1.17574, k_i: 0.0630578, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.3536}
        stage: initial
      - gains: {k1: 2.03817, k2: 0.604265, k3: 1.37419, k_i: 0.151689, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.6265}
        stage: initial
      - gains: {k1: 0.863695, k2: 0.923505, k3: 4.49013, k_i: 0.189757, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0193}
        stage: initial
      - gains: {k1: 1.38411, k2: 1.84673, k3: 5.72315, k_i: 0.324955, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.5962}
        stage: initial
      - gains: {k1: 0.725009, k2: 0.300211, k3: 0.902067, k_i: 1.45303, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3884, common x1.4: 0.4385, CL_delta_e x0.6: 0.0117,
          CL_delta_e x1.4: 0.765}
        stage: initial
      - gains: {k1: 0.350068, k2: 1.30017, k3: 3.8252, k_i: 0.529313, omega_d: 1.76777}
        objective: 27000026.445232403
        modes: {nominal: -0.0833, common x0.6: 0.131, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0831, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.2112, c_e x1.4: -0.0832}
        stage: initial
      - gains: {k1: 1.37876, k2: 0.493753, k3: 1.20486, k_i: 2.11093, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.0773}
        stage: initial
      - gains: {k1: 1.25196, k2: 0.641919, k3: 9.88182, k_i: 0.0587129, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.8706}
        stage: initial
      - gains: {k1: 0.553461, k2: 0.433421, k3: 1.80782, k_i: 0.236847, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0094, common x1.4: 0.3002, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.2916}
        stage: initial
      - gains: {k1: 0.339976, k2: 2.38203, k3: 2.08057, k_i: 0.457561, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.2532, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.1104}
        stage: initial
      - gains: {k1: 1.8196, k2: 0.584599, k3: 0.58061, k_i: 0.621406, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.3401}
        stage: initial
      - gains: {k1: 2.94904, k2: 0.325158, k3: 3.48068, k_i: 2.50978, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.5713}
        stage: initial
      - gains: {k1: 0.371559, k2: 0.904485, k3: 4.49576, k_i: 0.0666218, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0832, common x1.4: -0.0571, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 2.3188}
        stage: initial
      - gains: {k1: 1.02498, k2: 2.86809, k3: 1.49865, k_i: 0.145819, omega_d: 1.25}
        objective: 27000024.22978976
        modes: {nominal: -0.0833, common x0.6: 0.1216, common x1.4: 0.2668, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0818, CM_alpha x1.4: -0.0846,
          c_e x0.6: 0.1288, c_e x1.4: -0.0822}
        stage: initial
      - gains: {k1: 2.52173, k2: 1.21702, k3: 0.965117, k_i: 0.215818, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.9936}
        stage: initial
      - gains: {k1: 0.689841, k2: 1.04637, k3: 4.93869, k_i: 0.821655, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0644, common x0.6: -0.079, common x1.4: 0.336, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.4118}
        stage: initial
      - gains: {k1: 0.47879, k2: 1.33234, k3: 0.807185, k_i: 1.07052, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2817, common x1.4: 0.5191}
        stage: initial
      - gains: {k1: 0.732908, k2: 0.818773, k3: 6.14314, k_i: 0.129164, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.1044}
        stage: initial
      - gains: {k1: 0.941338, k2: 0.347853, k3: 2.57772, k_i: 0.304522, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0092, common x1.4: 0.261, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.8312}
        stage: initial
      - gains: {k1: 1.60297, k2: 1.56613, k3: 2.93482, k_i: 1.17907, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.4648}
        stage: initial
      - gains: {k1: 0.451909, k2: 1.85423, k3: 0.664052, k_i: 1.70275, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0501, common x0.6: 0.498, common x1.4: -0.0833, CL_delta_e x0.6: 0.1794,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: 0.2528,
          c_e x0.6: 0.6702}
        stage: initial
      - gains: {k1: 1.97998, k2: 2.10109, k3: 8.28823, k_i: 0.0964705, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.3574}
        stage: initial
      - gains: {k1: 1.44859, k2: 0.450529, k3: 9.39355, k_i: 0.146754, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.949}
        stage: initial
      - gains: {k1: 0.939434, k2: 2.7839, k3: 5.90419, k_i: 0.910213, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.2432}
        stage: initial
      - gains: {k1: 0.57577, k2: 0.655454, k3: 0.679146, k_i: 0.0551467, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0827, common x0.6: 0.0554, common x1.4: 0.513}
        stage: initial
      - gains: {k1: 0.404796, k2: 0.596385, k3: 0.849468, k_i: 1.12775, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4092, common x1.4: 0.0969, CL_delta_e x0.6: 0.0781,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0829, CM_alpha x1.4: 0.2362,
          c_e x0.6: 0.5974}
        stage: initial
      - gains: {k1: 0.638165, k2: 2.16918, k3: 2.87008, k_i: 2.00523, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2851, common x1.4: 0.0606, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.0008}
        stage: initial
      - gains: {k1: 2.07146, k2: 0.765761, k3: 2.59061, k_i: 2.73061, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.6642}
        stage: initial
      - gains: {k1: 1.70837, k2: 0.322963, k3: 1.70534, k_i: 0.0905605, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.4015}
        stage: initial
      - gains: {k1: 1.05074, k2: 2.56119, k3: 1.93735, k_i: 0.335314, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.065, common x0.6: 0.054, common x1.4: 0.3646, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.2833}
        stage: initial
      - gains: {k1: 0.752729, k2: 1.03126, k3: 0.533977, k_i: 0.714497, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2349, common x1.4: 0.4544, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.8847}
        stage: initial
      - gains: {k1: 2.64694, k2: 0.394845, k3: 1.28143, k_i: 0.0698352, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.1169}
        stage: initial
      - gains: {k1: 0.334681, k2: 1.47649, k3: 5.52963, k_i: 0.18627, omega_d: 1.76777}
        objective: 25000029.80530113
        modes: {nominal: -0.0833, common x0.6: -0.0463, common x1.4: 0.0243, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0836,
          c_e x0.6: -0.0838, c_e x1.4: -0.083}
        stage: initial
      - gains: {k1: 2.30314, k2: 0.491402, k3: 1.0114, k_i: 0.553198, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.8149}
        stage: initial
      - gains: {k1: 1.5958, k2: 1.17644, k3: 7.75355, k_i: 1.74993, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.9586}
        stage: initial
      - gains: {k1: 0.367641, k2: 1.76489, k3: 1.21873, k_i: 0.46381, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0016, common x1.4: 0.3221, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.3725}
        stage: initial
      - gains: {k1: 0.486216, k2: 0.938819, k3: 4.52209, k_i: 0.262759, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.0504, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.4365}
        stage: initial
      - gains: {k1: 1.14038, k2: 1.31664, k3: 3.61771, k_i: 0.126067, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.1661}
        stage: initial
      - gains: {k1: 0.842674, k2: 1.05277, k3: 1.26407, k_i: 1.37842, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2759, common x1.4: 0.5238}
        stage: initial
      - gains: {k1: 0.402836, k2: 0.440021, k3: 9.17051, k_i: 0.220194, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1523}
        stage: initial
      - gains: {k1: 1.07931, k2: 0.70388, k3: 2.72646, k_i: 0.267599, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0101}
        stage: initial
      - gains: {k1: 2.4845, k2: 1.60892, k3: 0.58668, k_i: 0.488195, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.9433}
        stage: initial
      - gains: {k1: 1.24873, k2: 0.566897, k3: 1.49019, k_i: 0.0705731, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.0175}
        stage: initial
      - gains: {k1: 2.1681, k2: 0.916935, k3: 6.24087, k_i: 0.168245, omega_d: 7.07107}
        objective: null
        modes: {nominal: 1.2046}
        stage: initial
      - gains: {k1: 0.336485, k2: 1.18067, k3: 4.717, k_i: 0.110948, omega_d: 1.76777}
        objective: 26000034.793193433
        modes: {nominal: -0.0833, common x0.6: -0.0505, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0822, CM_alpha x1.4: -0.0842,
          c_e x0.6: -0.067, c_e x1.4: -0.0826}
        stage: initial
      - gains: {k1: 0.591716, k2: 1.79122, k3: 0.685277, k_i: 0.809592, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2183, common x1.4: 0.3359, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.8466}
        stage: initial
      - gains: {k1: 0.651117, k2: 2.39549, k3: 3.38821, k_i: 0.973895, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.1811, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.3702}
        stage: initial
      - gains: {k1: 0.368617, k2: 0.312644, k3: 0.861677, k_i: 2.43228, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.1568}
        stage: initial
      - gains: {k1: 2.63948, k2: 2.97764, k3: 2.09877, k_i: 0.550128, omega_d: 10.0}
        objective: null
        modes: {nominal: 1.1241}
        stage: initial
      - gains: {k1: 0.807609, k2: 1.40664, k3: 6.88185, k_i: 1.61509, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.2512}
        stage: initial
      - gains: {k1: 1.5228, k2: 1.9989, k3: 1.79875, k_i: 0.0534634, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.294}
        stage: initial
      - gains: {k1: 1.69489, k2: 0.751868, k3: 4.74033, k_i: 0.3003, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.7125}
        stage: initial
      - gains: {k1: 1.33497, k2: 0.479944, k3: 1.04977, k_i: 0.100857, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.0368}
        stage: initial
      - gains: {k1: 0.469486, k2: 0.391154, k3: 2.39051, k_i: 1.84392, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0748, common x0.6: 0.4945, common x1.4: -0.0833, CL_delta_e x0.6: 0.1469,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0831, CM_alpha x1.4: 0.1763,
          c_e x0.6: 0.613}
        stage: initial
      - gains: {k1: 0.80618, k2: 0.416154, k3: 1.22595, k_i: 0.0628686, omega_d: 1.76777}
        objective: 31000010.77816903
        modes: {nominal: -0.0809, common x0.6: 0.1016, common x1.4: 0.1156, CL_delta_e x0.6: -0.0804,
          CL_delta_e x1.4: -0.0196, CM_alpha x0.6: -0.0657, CM_alpha x1.4: -0.0763,
          c_e x0.6: 0.2637, c_e x1.4: -0.0695}
        stage: initial
      - gains: {k1: 2.22519, k2: 2.90029, k3: 0.703578, k_i: 0.173693, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.6754}
        stage: initial
      - gains: {k1: 1.6752, k2: 1.0734, k3: 5.52686, k_i: 0.13611, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.675}
        stage: initial
      - gains: {k1: 0.843632, k2: 0.315225, k3: 0.860852, k_i: 0.0985185, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.083, common x0.6: 0.1092, common x1.4: 0.4017, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 0.8038}
        stage: initial
      - gains: {k1: 0.393908, k2: 1.41099, k3: 8.2249, k_i: 0.535664, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.042}
        stage: initial
      - gains: {k1: 0.676902, k2: 0.896996, k3: 1.90099, k_i: 0.068587, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0827, common x1.4: 0.3344, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 2.7136}
        stage: initial
      - gains: {k1: 1.10056, k2: 1.61747, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000022.29584624
        modes: {nominal: -0.0833, common x0.6: 0.2008, common x1.4: 0.3283, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4364, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.1854, c_e x1.4: -0.083}
        stage: initial
      - gains: {k1: 1.70413, k2: 0.696827, k3: 9.58468, k_i: 2.50294, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.2216}
        stage: initial
      - gains: {k1: 0.326051, k2: 1.24017, k3: 2.41967, k_i: 1.34293, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3222, common x1.4: 0.1613, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.2342}
        stage: initial
      - gains: {k1: 1.38774, k2: 1.84916, k3: 3.9891, k_i: 1.02159, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.4132}
        stage: initial
      - gains: {k1: 0.429433, k2: 0.384746, k3: 0.571362, k_i: 0.264611, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1828, common x1.4: 0.3528, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.4139}
        stage: initial
      - gains: {k1: 2.58489, k2: 0.595715, k3: 0.963702, k_i: 2.00816, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.0272}
        stage: initial
      - gains: {k1: 0.571569, k2: 2.50497, k3: 1.82622, k_i: 1.56302, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2431, common x1.4: 0.403, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.3993}
        stage: initial
      - gains: {k1: 2.72464, k2: 0.80319, k3: 3.53678, k_i: 0.321931, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.4225}
        stage: initial
      - gains: {k1: 0.497801, k2: 0.509211, k3: 2.99397, k_i: 0.196572, omega_d: 1.25}
        objective: 31000005.26085671
        modes: {nominal: -0.0833, common x0.6: 0.1273, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0817, CM_alpha x1.4: -0.0847,
          c_e x0.6: 0.3034, c_e x1.4: -0.0822}
        stage: initial
      - gains: {k1: 0.997048, k2: 2.2011, k3: 6.25, k_i: 0.722664, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.3233}
        stage: initial
      - gains: {k1: 2.28391, k2: 1.38989, k3: 2.084, k_i: 0.416427, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.924}
        stage: initial
      - gains: {k1: 0.554763, k2: 0.973371, k3: 3.17887, k_i: 0.359873, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0278, common x1.4: -0.0746, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5594}
        stage: initial
      - gains: {k1: 2.1041, k2: 0.363298, k3: 1.58546, k_i: 0.109309, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.7058}
        stage: initial
      - gains: {k1: 0.93485, k2: 0.748997, k3: 3.42583, k_i: 0.241067, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0219}
        stage: initial
      - gains: {k1: 0.625217, k2: 0.834772, k3: 4.18138, k_i: 0.0546584, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0827, common x0.6: -0.0826, common x1.4: 0.1455, CL_delta_e x0.6: -0.0826,
          CL_delta_e x1.4: 1.3182}
        stage: initial
      - gains: {k1: 0.316035, k2: 0.41159, k3: 5.93116, k_i: 0.0847201, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0831, common x1.4: 0.0455, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 2.1191}
        stage: initial
      - gains: {k1: 1.44819, k2: 1.86486, k3: 6.9598, k_i: 2.82941, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.7465}
        stage: initial
      - gains: {k1: 1.9438, k2: 0.521312, k3: 9.55683, k_i: 0.0750018, omega_d: 10.0}
        objective: null
        modes: {nominal: 1.2173}
        stage: initial
      - gains: {k1: 1.53969, k2: 0.583318, k3: 0.732961, k_i: 0.804432, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.1716}
        stage: initial
      - gains: {k1: 0.740332, k2: 0.628091, k3: 0.59419, k_i: 1.15703, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3257, common x1.4: 0.5976}
        stage: initial
      - gains: {k1: 0.985791, k2: 1.16998, k3: 5.22476, k_i: 0.911914, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.1912}
        stage: initial
      - gains: {k1: 2.75951, k2: 2.47151, k3: 2.58527, k_i: 0.517787, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.3836}
        stage: initial
      - gains: {k1: 0.502649, k2: 2.64092, k3: 0.877166, k_i: 0.195609, omega_d: 1.25}
        objective: 31000004.191326674
        modes: {nominal: -0.0833, common x0.6: 0.1192, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0822, CM_alpha x1.4: -0.0843,
          c_e x0.6: 0.2873, c_e x1.4: -0.0825}
        stage: initial
      - gains: {k1: 0.408556, k2: 0.344141, k3: 0.605972, k_i: 2.32045, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1212}
        stage: initial
      - gains: {k1: 0.360517, k2: 2.0307, k3: 1.4429, k_i: 1.64822, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3571, common x1.4: 0.3979, CL_delta_e x0.6: -0.0502,
          CL_delta_e x1.4: 2.1334}
        stage: initial
      - gains: {k1: 1.22986, k2: 1.6173, k3: 1.14084, k_i: 0.173319, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0166}
        stage: initial
      - gains: {k1: 0.40914, k2: 0.896681, k3: 1.04732, k_i: 0.620195, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1917, common x1.4: 0.35, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.4951}
        stage: initial
      - gains: {k1: 2.83373, k2: 0.702018, k3: 3.56661, k_i: 2.30708, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.5039}
        stage: initial
      - gains: {k1: 0.30236, k2: 0.424564, k3: 6.53561, k_i: 0.758717, omega_d: 1.76777}
        objective: 26000019.140364226
        modes: {nominal: -0.0833, common x0.6: 0.2029, common x1.4: 0.1036, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0835,
          c_e x0.6: 0.2581, c_e x1.4: -0.0831}
        stage: initial
      - gains: {k1: 1.87069, k2: 1.41682, k3: 2.2723, k_i: 0.109253, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.6099}
        stage: initial
      - gains: {k1: 1.15882, k2: 1.20659, k3: 0.834314, k_i: 1.16951, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2764, common x1.4: 0.5793}
        stage: initial
      - gains: {k1: 1.05173, k2: 0.501488, k3: 7.10249, k_i: 0.0669782, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.3816}
        stage: initial
      - gains: {k1: 2.09593, k2: 0.773426, k3: 1.46224, k_i: 0.0945919, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.6944}
        stage: initial
      - gains: {k1: 0.587742, k2: 0.300339, k3: 0.64104, k_i: 1.67333, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0092}
        stage: initial
      - gains: {k1: 0.926081, k2: 1.72555, k3: 2.7775, k_i: 0.302337, omega_d: 1.25}
        objective: 28000019.556838244
        modes: {nominal: -0.0833, common x0.6: 0.1629, common x1.4: 0.3051, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0728, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.1948, c_e x1.4: -0.083}
        stage: initial
      - gains: {k1: 0.651178, k2: 1.58167, k3: 1.59553, k_i: 0.0631812, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0829, common x0.6: -0.0828, common x1.4: 0.3608, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 1.5688}
        stage: initial
      - gains: {k1: 0.525393, k2: 0.595904, k3: 0.559845, k_i: 0.274234, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1527, common x1.4: 0.2011, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.6311}
        stage: initial
      - gains: {k1: 1.51799, k2: 0.387407, k3: 4.34251, k_i: 0.213135, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.5139}
        stage: initial
      - gains: {k1: 2.45663, k2: 1.05868, k3: 1.94391, k_i: 0.400658, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.0432}
        stage: initial
      - gains: {k1: 1.27345, k2: 2.69277, k3: 9.76221, k_i: 0.936469, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.9427}
        stage: initial
      - gains: {k1: 0.356723, k2: 2.333, k3: 1.0908, k_i: 2.63559, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0281}
        stage: initial
      - gains: {k1: 0.769373, k2: 2.08054, k3: 5.59887, k_i: 0.151091, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0798}
        stage: initial
      - gains: {k1: 1.22965, k2: 1.54966, k3: 1.49563, k_i: 0.0735975, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.0224}
        stage: initial
      - gains: {k1: 1.00934, k2: 0.899972, k3: 2.05668, k_i: 1.63399, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3764, common x1.4: 0.3533, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.0876}
        stage: initial
      - gains: {k1: 1.41235, k2: 0.973841, k3: 2.31639, k_i: 1.84573, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.2281}
        stage: initial
      - gains: {k1: 0.644679, k2: 1.91466, k3: 5.10425, k_i: 0.483702, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0755, common x0.6: -0.0198, common x1.4: 0.3352, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7068}
        stage: initial
      - gains: {k1: 0.345322, k2: 2.18451, k3: 3.51445, k_i: 0.277765, omega_d: 1.76777}
        objective: 25000029.604075674
        modes: {nominal: -0.0833, common x0.6: 0.0034, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.0019, c_e x1.4: -0.0831}
        stage: initial
      - gains: {k1: 0.850633, k2: 0.724267, k3: 8.62671, k_i: 1.32801, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.4011}
        stage: initial
      - gains: {k1: 1.8583, k2: 1.3642, k3: 0.868713, k_i: 0.347725, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.4605}
        stage: initial
      - gains: {k1: 1.64395, k2: 2.85078, k3: 1.09789, k_i: 2.6945, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.3487}
        stage: initial
      - gains: {k1: 0.553994, k2: 0.40269, k3: 0.618205, k_i: 0.714326, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.302, common x1.4: 0.3607, CL_delta_e x0.6: -0.0318,
          CL_delta_e x1.4: 0.5996}
        stage: initial
      - gains: {k1: 0.811555, k2: 0.685831, k3: 8.0063, k_i: 0.117392, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.3454}
        stage: initial
      - gains: {k1: 0.503772, k2: 0.300777, k3: 3.21215, k_i: 0.0853046, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0829, common x1.4: 0.0642, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 1.1656}
        stage: initial
      - gains: {k1: 0.38893, k2: 0.589652, k3: 6.8523, k_i: 0.210622, omega_d: 1.76777}
        objective: 26000029.414411742
        modes: {nominal: -0.0833, common x0.6: -0.0545, common x1.4: 0.2493, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0825, CM_alpha x1.4: -0.0839,
          c_e x0.6: -0.0804, c_e x1.4: -0.0828}
        stage: initial
      - gains: {k1: 0.420036, k2: 0.50993, k3: 4.12441, k_i: 0.157851, omega_d: 1.76777}
        objective: 29000034.074206483
        modes: {nominal: -0.0833, common x0.6: -0.0246, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0816, CM_alpha x1.4: -0.0849,
          c_e x0.6: 0.0363, c_e x1.4: -0.0821}
        stage: initial
      - gains: {k1: 1.99026, k2: 1.24019, k3: 0.576785, k_i: 0.946317, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.5256}
        stage: initial
      - gains: {k1: 2.51801, k2: 2.56682, k3: 1.65058, k_i: 0.516078, omega_d: 1.25}
        objective: null
        modes: {nominal: 1.0682}
        stage: initial
      - gains: {k1: 2.66184, k2: 0.38663, k3: 1.03116, k_i: 0.0568352, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.8964}
        stage: initial
      - gains: {k1: 1.93185, k2: 0.76835, k3: 0.608218, k_i: 0.151968, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.4331}
        stage: initial
      - gains: {k1: 1.63468, k2: 2.02278, k3: 0.774927, k_i: 0.052378, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.2753}
        stage: initial
      - gains: {k1: 1.32368, k2: 1.91013, k3: 5.49473, k_i: 0.649258, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.5012}
        stage: initial
      - gains: {k1: 0.716216, k2: 0.318177, k3: 1.87906, k_i: 0.214084, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0255, common x1.4: 0.1977, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.6541}
        stage: initial
      - gains: {k1: 1.14018, k2: 0.644534, k3: 1.01217, k_i: 0.478098, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.112, common x1.4: 0.6559}
        stage: initial
      - gains: {k1: 2.13772, k2: 0.575996, k3: 1.52186, k_i: 1.82399, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.7275}
        stage: initial
      - gains: {k1: 0.313481, k2: 0.40577, k3: 4.45397, k_i: 1.47028, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0689, common x0.6: 0.3167, common x1.4: -0.0833, CL_delta_e x0.6: -0.0115,
          CL_delta_e x1.4: 1.0109}
        stage: initial
      - gains: {k1: 2.30669, k2: 0.870722, k3: 1.20388, k_i: 0.623802, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.8343}
        stage: initial
      - gains: {k1: 0.954193, k2: 2.69241, k3: 3.5676, k_i: 1.38202, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0511}
        stage: initial
      - gains: {k1: 0.436298, k2: 1.09711, k3: 2.74353, k_i: 0.375064, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0718, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.4862}
        stage: initial
      - gains: {k1: 0.501775, k2: 0.474237, k3: 7.54505, k_i: 0.098725, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.0311}
        stage: initial
      - gains: {k1: 0.675526, k2: 1.03519, k3: 6.61363, k_i: 0.0735926, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0915}
        stage: initial
      - gains: {k1: 0.349822, k2: 1.29907, k3: 0.546835, k_i: 2.37967, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0591}
        stage: initial
      - gains: {k1: 2.83571, k2: 1.50843, k3: 9.65941, k_i: 0.940336, omega_d: 7.07107}
        objective: null
        modes: {nominal: 2.1312}
        stage: initial
      - gains: {k1: 0.831875, k2: 0.366556, k3: 1.74922, k_i: 0.27754, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.016, common x1.4: 0.3837, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.7635}
        stage: initial
      - gains: {k1: 0.533626, k2: 2.33328, k3: 2.26258, k_i: 0.131406, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0374, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7532}
        stage: initial
      - gains: {k1: 1.10056, k2: 1.61747, k3: 1.5066, k_i: 0.812218, omega_d: 1.76777}
        objective: 25000015.345533285
        modes: {nominal: -0.0833, common x0.6: 0.2742, common x1.4: 0.3278, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4617, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.2672, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.10056, k2: 1.61747, k3: 1.5066, k_i: 0.291833, omega_d: 1.76777}
        objective: 24000025.603336
        modes: {nominal: -0.0833, common x0.6: 0.1555, common x1.4: 0.3286, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4216, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.1301, c_e x1.4: -0.0827}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000018.265749395
        modes: {nominal: -0.0778, common x0.6: 0.1903, common x1.4: 0.3425, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4999, CM_alpha x0.6: -0.0784, CM_alpha x1.4: -0.0776,
          c_e x0.6: 0.1234, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.10056, k2: 1.21294, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 28000017.746751763
        modes: {nominal: -0.0833, common x0.6: 0.2058, common x1.4: 0.3178, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3824, CM_alpha x0.6: -0.0827, CM_alpha x1.4: -0.0838,
          c_e x0.6: 0.2284, c_e x1.4: -0.0829}
        stage: refine
      - gains: {k1: 1.10056, k2: 1.61747, k3: 1.5066, k_i: 0.48686, omega_d: 1.25}
        objective: 28000020.092253253
        modes: {nominal: -0.0833, common x0.6: 0.236, common x1.4: 0.3248, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0534, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.3116, c_e x1.4: -0.083}
        stage: refine
      - gains: {k1: 1.10056, k2: 1.61747, k3: 2.19092, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0172}
        stage: refine
      - gains: {k1: 1.10056, k2: 1.61747, k3: 1.03602, k_i: 0.48686, omega_d: 1.76777}
        objective: 28000018.463599388
        modes: {nominal: -0.0833, common x0.6: 0.1982, common x1.4: 0.2627, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4621, CM_alpha x0.6: -0.0827, CM_alpha x1.4: -0.0839,
          c_e x0.6: 0.2243, c_e x1.4: -0.0829}
        stage: refine
      - gains: {k1: 1.46763, k2: 1.61747, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.2093}
        stage: refine
      - gains: {k1: 0.825307, k2: 1.61747, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 28000018.737301927
        modes: {nominal: -0.0833, common x0.6: 0.1932, common x1.4: 0.0267, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1765, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0837,
          c_e x0.6: 0.2444, c_e x1.4: -0.083}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.5066, k_i: 0.812218, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0783, common x0.6: 0.2641, common x1.4: 0.3419, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5255}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.5066, k_i: 0.291833, omega_d: 1.76777}
        objective: 23000022.093508173
        modes: {nominal: -0.0776, common x0.6: 0.1453, common x1.4: 0.3428, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.485, CM_alpha x0.6: -0.0781, CM_alpha x1.4: -0.0774,
          c_e x0.6: 0.0668, c_e x1.4: -0.0828}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.5066, k_i: 0.48686, omega_d: 1.25}
        objective: 27000025.213162005
        modes: {nominal: -0.0793, common x0.6: 0.2215, common x1.4: 0.3371, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0495, CM_alpha x0.6: -0.0798, CM_alpha x1.4: -0.079,
          c_e x0.6: 0.2657, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.87632, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0674, common x0.6: 0.1731, common x1.4: 0.3617, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5689}
        stage: refine
      - gains: {k1: 1.46763, k2: 2.15694, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.2178}
        stage: refine
      - gains: {k1: 0.825307, k2: 2.15694, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 24000020.620181262
        modes: {nominal: -0.0833, common x0.6: 0.1785, common x1.4: 0.0248, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.2377, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.1875, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 2.19092, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0093}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.03602, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1855, common x1.4: 0.2764, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5256}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.49079, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.073, common x0.6: 0.1825, common x1.4: 0.3513, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5341}
        stage: refine
      - gains: {k1: 1.10056, k2: 1.86783, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000020.02593456
        modes: {nominal: -0.082, common x0.6: 0.1963, common x1.4: 0.3348, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4671, CM_alpha x0.6: -0.0825, CM_alpha x1.4: -0.0818,
          c_e x0.6: 0.1571, c_e x1.4: -0.083}
        stage: refine
      - gains: {k1: 1.27091, k2: 2.15694, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0594}
        stage: refine
      - gains: {k1: 0.95305, k2: 2.15694, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000020.53614095
        modes: {nominal: -0.0833, common x0.6: 0.1844, common x1.4: 0.1722, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3596, CM_alpha x0.6: -0.0829, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.1586, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.81683, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0468}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.24935, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1888, common x1.4: 0.3063, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5139}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.31786, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0755, common x0.6: 0.1866, common x1.4: 0.3467, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5169}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.00719, k3: 1.5066, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000019.113203127
        modes: {nominal: -0.08, common x0.6: 0.1935, common x1.4: 0.3385, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4833, CM_alpha x0.6: -0.0805, CM_alpha x1.4: -0.0798,
          c_e x0.6: 0.141, c_e x1.4: -0.083}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.65446, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000017.30374605
        modes: {nominal: -0.0631, common x0.6: 0.1902, common x1.4: 0.3633, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4919, CM_alpha x0.6: -0.0636, CM_alpha x1.4: -0.0629,
          c_e x0.6: 0.1095, c_e x1.4: -0.0804}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.37196, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1898, common x1.4: 0.3235, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5072}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.5066, k_i: 0.553313, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0779, common x0.6: 0.2056, common x1.4: 0.3423, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.505}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.5066, k_i: 0.428387, omega_d: 1.76777}
        objective: 23000019.28964647
        modes: {nominal: -0.0778, common x0.6: 0.1767, common x1.4: 0.3425, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4954, CM_alpha x0.6: -0.0783, CM_alpha x1.4: -0.0775,
          c_e x0.6: 0.1068, c_e x1.4: -0.083}
        stage: refine
      - gains: {k1: 1.18268, k2: 2.15694, k3: 1.65446, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0031}
        stage: refine
      - gains: {k1: 1.02415, k2: 2.15694, k3: 1.65446, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000018.124939185
        modes: {nominal: -0.0833, common x0.6: 0.187, common x1.4: 0.2751, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4193, CM_alpha x0.6: -0.083, CM_alpha x1.4: -0.0836,
          c_e x0.6: 0.1283, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.31786, k3: 1.65446, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0607, common x0.6: 0.1866, common x1.4: 0.3676, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5089}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.23595, k3: 1.65446, k_i: 0.48686, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0619, common x0.6: 0.1884, common x1.4: 0.3654, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5003}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.08071, k3: 1.65446, k_i: 0.48686, omega_d: 1.76777}
        objective: 23000017.686116956
        modes: {nominal: -0.0642, common x0.6: 0.1918, common x1.4: 0.3612, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4835, CM_alpha x0.6: -0.0647, CM_alpha x1.4: -0.064,
          c_e x0.6: 0.1186, c_e x1.4: -0.0821}
        stage: refine
      - gains: {k1: 1.10056, k2: 2.15694, k3: 1.65446, k_i: 0.502685, omega_d: 1.76777}
        objective: 23000017.05978959
        modes: {nominal: -0.0631, common x0.6: 0.1938, common x1.4: 0.3632, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4931, CM_alpha x0.6: -0.0636, CM_alpha x1.4: -0.0629,
          c_e x0.6: 0.1139, c_e x1.4: -0.0804}
        stage: refine
    velocity:
      gains: {k_I: 3.0, k_P: 1.73702}
      objective: 23000000.44368105
      departed: 23
      mean_cost: 0.4436810500919819
      flown: 31
      refused_by_margin: 15
      wall_s: 221.9
      partner: {k1: 1.10056, k2: 2.15694, k3: 1.65446, k_i: 0.502685, omega_d: 1.76777}
      history:
      - gains: {k_I: 1.44814, k_P: 0.171896}
        objective: null
        modes: {nominal: -0.0415}
        stage: initial
      - gains: {k_I: 0.641392, k_P: 2.84642}
        objective: null
        modes: {nominal: -0.064, common x0.6: 0.2037, common x1.4: 0.361, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6128}
        stage: initial
      - gains: {k_I: 1.27895, k_P: 0.107975}
        objective: null
        modes: {nominal: -0.0179}
        stage: initial
      - gains: {k_I: 0.332068, k_P: 0.293406}
        objective: 24000003.21413058
        modes: {nominal: -0.0623, common x0.6: 0.1466, common x1.4: 0.365, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4189, CM_alpha x0.6: -0.0629, CM_alpha x1.4: -0.0621,
          c_e x0.6: -0.0072, c_e x1.4: -0.0799}
        stage: initial
      - gains: {k_I: 0.273947, k_P: 1.9081}
        objective: null
        modes: {nominal: -0.0634, common x0.6: 0.1918, common x1.4: 0.3625, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5365}
        stage: initial
      - gains: {k_I: 0.217563, k_P: 1.01278}
        objective: 23000001.576849427
        modes: {nominal: -0.0628, common x0.6: 0.1725, common x1.4: 0.3639, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4669, CM_alpha x0.6: -0.0633, CM_alpha x1.4: -0.0626,
          c_e x0.6: 0.0641, c_e x1.4: -0.0802}
        stage: initial
      - gains: {k_I: 0.410643, k_P: 0.628907}
        objective: 24000002.071486015
        modes: {nominal: -0.0626, common x0.6: 0.1619, common x1.4: 0.3645, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.438, CM_alpha x0.6: -0.0631, CM_alpha x1.4: -0.0623,
          c_e x0.6: 0.0433, c_e x1.4: -0.08}
        stage: initial
      - gains: {k_I: 0.727363, k_P: 0.26432}
        objective: 24000003.808669105
        modes: {nominal: -0.0623, common x0.6: 0.148, common x1.4: 0.3651, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4112, CM_alpha x0.6: -0.0629, CM_alpha x1.4: -0.0621,
          c_e x0.6: 0.003, c_e x1.4: -0.0798}
        stage: initial
      - gains: {k_I: 0.0618473, k_P: 1.13352}
        objective: 23000001.420270823
        modes: {nominal: -0.0575, common x0.6: 0.1737, common x1.4: 0.3637, CL_delta_e x0.6: -0.0575,
          CL_delta_e x1.4: 0.4775, CM_alpha x0.6: -0.0575, CM_alpha x1.4: -0.0575,
          c_e x0.6: 0.0632, c_e x1.4: -0.0575}
        stage: initial
      - gains: {k_I: 2.94402, k_P: 0.1485}
        objective: null
        modes: {nominal: 0.0584}
        stage: initial
      - gains: {k_I: 0.130946, k_P: 1.97334}
        objective: null
        modes: {nominal: -0.0634, common x0.6: 0.1906, common x1.4: 0.3624, CL_delta_e x0.6: -0.0688,
          CL_delta_e x1.4: 0.5429}
        stage: initial
      - gains: {k_I: 0.0982905, k_P: 0.493246}
        objective: 24000002.557738807
        modes: {nominal: -0.0625, common x0.6: 0.1535, common x1.4: 0.3647, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4339, CM_alpha x0.6: -0.063, CM_alpha x1.4: -0.0622,
          c_e x0.6: 0.0129, c_e x1.4: -0.08}
        stage: initial
      - gains: {k_I: 1.87257, k_P: 1.29029}
        objective: 23000000.725144915
        modes: {nominal: -0.063, common x0.6: 0.2203, common x1.4: 0.3635, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.469, CM_alpha x0.6: -0.0635, CM_alpha x1.4: -0.0628,
          c_e x0.6: 0.1843, c_e x1.4: -0.0803}
        stage: initial
      - gains: {k_I: 0.961012, k_P: 0.220339}
        objective: 24000003.992766835
        modes: {nominal: -0.0623, common x0.6: 0.1479, common x1.4: 0.3652, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4051, CM_alpha x0.6: -0.0629, CM_alpha x1.4: -0.062,
          c_e x0.6: 0.0148, c_e x1.4: -0.0798}
        stage: initial
      - gains: {k_I: 0.156829, k_P: 0.721868}
        objective: 23000002.066666733
        modes: {nominal: -0.0626, common x0.6: 0.1624, common x1.4: 0.3644, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4476, CM_alpha x0.6: -0.0632, CM_alpha x1.4: -0.0624,
          c_e x0.6: 0.0389, c_e x1.4: -0.0801}
        stage: initial
      - gains: {k_I: 0.0773042, k_P: 0.418671}
        objective: 24000002.808111146
        modes: {nominal: -0.0624, common x0.6: 0.1505, common x1.4: 0.3648, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4298, CM_alpha x0.6: -0.063, CM_alpha x1.4: -0.0622,
          c_e x0.6: 0.0035, c_e x1.4: -0.0799}
        stage: initial
      - gains: {k_I: 0.459906, k_P: 1.20189}
        objective: 23000001.296525452
        modes: {nominal: -0.0629, common x0.6: 0.1817, common x1.4: 0.3636, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4781, CM_alpha x0.6: -0.0634, CM_alpha x1.4: -0.0627,
          c_e x0.6: 0.0873, c_e x1.4: -0.0803}
        stage: initial
      - gains: {k_I: 1.82893, k_P: 0.43292}
        objective: 24000001.127803244
        modes: {nominal: -0.0624, common x0.6: 0.1983, common x1.4: 0.3648, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4042, CM_alpha x0.6: -0.063, CM_alpha x1.4: -0.0622,
          c_e x0.6: 0.2374, c_e x1.4: -0.0799}
        stage: initial
      - gains: {k_I: 0.0506059, k_P: 2.69532}
        objective: null
        modes: {nominal: -0.019}
        stage: initial
      - gains: {k_I: 1.24533, k_P: 2.05948}
        objective: null
        modes: {nominal: -0.0635, common x0.6: 0.2095, common x1.4: 0.3623, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.542}
        stage: initial
      - gains: {k_I: 2.51695, k_P: 0.82544}
        objective: 23000000.721252996
        modes: {nominal: -0.0627, common x0.6: 0.2461, common x1.4: 0.3642, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4222, CM_alpha x0.6: -0.0632, CM_alpha x1.4: -0.0624,
          c_e x0.6: 0.2596, c_e x1.4: -0.0801}
        stage: initial
      - gains: {k_I: 0.102189, k_P: 0.14613}
        objective: 23000005.28188557
        modes: {nominal: -0.0623, common x0.6: 0.1396, common x1.4: 0.3653, CL_delta_e x0.6: -0.0692,
          CL_delta_e x1.4: 0.4146, CM_alpha x0.6: -0.0628, CM_alpha x1.4: -0.062,
          c_e x0.6: -0.0318, c_e x1.4: -0.0711}
        stage: initial
      - gains: {k_I: 0.507146, k_P: 0.104979}
        objective: null
        modes: {nominal: -0.0425}
        stage: initial
      - gains: {k_I: 0.137335, k_P: 0.864635}
        objective: 23000001.79471286
        modes: {nominal: -0.0627, common x0.6: 0.1669, common x1.4: 0.3641, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4574, CM_alpha x0.6: -0.0632, CM_alpha x1.4: -0.0625,
          c_e x0.6: 0.0499, c_e x1.4: -0.0801}
        stage: initial
      - gains: {k_I: 0.240888, k_P: 1.41163}
        objective: 23000001.182952076
        modes: {nominal: -0.0631, common x0.6: 0.1829, common x1.4: 0.3633, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4967, CM_alpha x0.6: -0.0636, CM_alpha x1.4: -0.0629,
          c_e x0.6: 0.0831, c_e x1.4: -0.0804}
        stage: initial
      - gains: {k_I: 3.0, k_P: 0.82544}
        objective: 23000000.650694564
        modes: {nominal: -0.0627, common x0.6: 0.2672, common x1.4: 0.3642, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4152, CM_alpha x0.6: -0.0632, CM_alpha x1.4: -0.0624,
          c_e x0.6: 0.2835, c_e x1.4: -0.0801}
        stage: refine
      - gains: {k_I: 1.50871, k_P: 0.82544}
        objective: 23000001.10222842
        modes: {nominal: -0.0627, common x0.6: 0.1984, common x1.4: 0.3642, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4364, CM_alpha x0.6: -0.0632, CM_alpha x1.4: -0.0624,
          c_e x0.6: 0.1718, c_e x1.4: -0.0801}
        stage: refine
      - gains: {k_I: 2.51695, k_P: 1.26277}
        objective: 23000000.583491866
        modes: {nominal: -0.063, common x0.6: 0.2416, common x1.4: 0.3635, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4591, CM_alpha x0.6: -0.0635, CM_alpha x1.4: -0.0627,
          c_e x0.6: 0.2213, c_e x1.4: -0.0803}
        stage: refine
      - gains: {k_I: 2.51695, k_P: 0.539567}
        objective: 23000000.93419106
        modes: {nominal: -0.0625, common x0.6: 0.2491, common x1.4: 0.3647, CL_delta_e x0.6: -0.0599,
          CL_delta_e x1.4: 0.4006, CM_alpha x0.6: -0.063, CM_alpha x1.4: -0.0622,
          c_e x0.6: 0.2921, c_e x1.4: -0.08}
        stage: refine
      - gains: {k_I: 2.51695, k_P: 1.93182}
        objective: null
        modes: {nominal: -0.0634, common x0.6: 0.2348, common x1.4: 0.3625, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5207}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.26277}
        objective: 23000000.505424358
        modes: {nominal: -0.063, common x0.6: 0.2563, common x1.4: 0.3635, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4532, CM_alpha x0.6: -0.0635, CM_alpha x1.4: -0.0627,
          c_e x0.6: 0.2402, c_e x1.4: -0.0803}
        stage: refine
      - gains: {k_I: 1.50871, k_P: 1.26277}
        objective: 23000000.847655993
        modes: {nominal: -0.063, common x0.6: 0.2085, common x1.4: 0.3635, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4709, CM_alpha x0.6: -0.0635, CM_alpha x1.4: -0.0627,
          c_e x0.6: 0.1608, c_e x1.4: -0.0803}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.93182}
        objective: null
        modes: {nominal: -0.0634, common x0.6: 0.2438, common x1.4: 0.3625, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5169}
        stage: refine
      - gains: {k_I: 1.79826, k_P: 1.26277}
        objective: 23000000.754924785
        modes: {nominal: -0.063, common x0.6: 0.2177, common x1.4: 0.3635, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4675, CM_alpha x0.6: -0.0635, CM_alpha x1.4: -0.0627,
          c_e x0.6: 0.1808, c_e x1.4: -0.0803}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.56187}
        objective: 23000000.462996244
        modes: {nominal: -0.0632, common x0.6: 0.2502, common x1.4: 0.3631, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4812, CM_alpha x0.6: -0.0637, CM_alpha x1.4: -0.0629,
          c_e x0.6: 0.2165, c_e x1.4: -0.0805}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.02095}
        objective: 23000000.56375356
        modes: {nominal: -0.0628, common x0.6: 0.2619, common x1.4: 0.3639, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4317, CM_alpha x0.6: -0.0633, CM_alpha x1.4: -0.0626,
          c_e x0.6: 0.2627, c_e x1.4: -0.0802}
        stage: refine
      - gains: {k_I: 2.32267, k_P: 1.26277}
        objective: 23000000.622385804
        modes: {nominal: -0.063, common x0.6: 0.2352, common x1.4: 0.3635, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4614, CM_alpha x0.6: -0.0635, CM_alpha x1.4: -0.0627,
          c_e x0.6: 0.2118, c_e x1.4: -0.0803}
        stage: refine
      - gains: {k_I: 2.32267, k_P: 1.56187}
        objective: 23000000.563894108
        modes: {nominal: -0.0632, common x0.6: 0.2335, common x1.4: 0.3631, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4881, CM_alpha x0.6: -0.0637, CM_alpha x1.4: -0.063,
          c_e x0.6: 0.193, c_e x1.4: -0.0805}
        stage: refine
      - gains: {k_I: 2.6397, k_P: 1.56187}
        objective: 23000000.512020625
        modes: {nominal: -0.0632, common x0.6: 0.2417, common x1.4: 0.3631, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4849, CM_alpha x0.6: -0.0637, CM_alpha x1.4: -0.0629,
          c_e x0.6: 0.2052, c_e x1.4: -0.0805}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.73702}
        objective: 23000000.44368105
        modes: {nominal: -0.0633, common x0.6: 0.2471, common x1.4: 0.3628, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.498, CM_alpha x0.6: -0.0638, CM_alpha x1.4: -0.0631,
          c_e x0.6: 0.2045, c_e x1.4: -0.0805}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.40438}
        objective: 23000000.483248033
        modes: {nominal: -0.0631, common x0.6: 0.2533, common x1.4: 0.3633, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4663, CM_alpha x0.6: -0.0636, CM_alpha x1.4: -0.0628,
          c_e x0.6: 0.2285, c_e x1.4: -0.0804}
        stage: refine
      - gains: {k_I: 2.6397, k_P: 1.73702}
        objective: null
        modes: {nominal: -0.0633, common x0.6: 0.2395, common x1.4: 0.3628, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5013}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.83183}
        objective: null
        modes: {nominal: -0.0633, common x0.6: 0.2454, common x1.4: 0.3626, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5072}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.64712}
        objective: 23000000.453264933
        modes: {nominal: -0.0632, common x0.6: 0.2486, common x1.4: 0.3629, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4893, CM_alpha x0.6: -0.0637, CM_alpha x1.4: -0.063,
          c_e x0.6: 0.2105, c_e x1.4: -0.0805}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.7838}
        objective: null
        modes: {nominal: -0.0633, common x0.6: 0.2463, common x1.4: 0.3627, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5025}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.76026}
        objective: null
        modes: {nominal: -0.0633, common x0.6: 0.2467, common x1.4: 0.3628, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5002}
        stage: refine
    pair: {objective: 23000017.502636366, departed: 23, velocity_mean: 0.4436810500919819,
      altitude_mean: 17.058955311775208}
  15:
    altitude:
      gains: {k1: 0.546054, k2: 0.854719, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
      objective: 18000005.737438016
      departed: 18
      mean_cost: 5.737438015639782
      flown: 32
      refused_by_margin: 177
      wall_s: 364.0
      partner: {k_I: 0.81, k_P: 1.44}
      history:
      - gains: {k1: 0.353803, k2: 0.608009, k3: 1.42343, k_i: 0.302922, omega_d: 2.5}
        objective: 31000005.72954914
        modes: {nominal: -0.0833, common x0.6: 0.0926, common x1.4: 0.1287, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4035, CM_alpha x0.6: -0.082, CM_alpha x1.4: -0.0845,
          c_e x0.6: 0.3239, c_e x1.4: -0.0824}
        stage: initial
      - gains: {k1: 1.89661, k2: 0.648958, k3: 1.55949, k_i: 0.106142, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.5449}
        stage: initial
      - gains: {k1: 0.33145, k2: 0.451708, k3: 5.15159, k_i: 0.191542, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: -0.0312, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.1714}
        stage: initial
      - gains: {k1: 1.5504, k2: 0.488631, k3: 0.915708, k_i: 2.611, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1985}
        stage: initial
      - gains: {k1: 2.67455, k2: 1.94755, k3: 3.11641, k_i: 0.557289, omega_d: 7.07107}
        objective: null
        modes: {nominal: 1.327}
        stage: initial
      - gains: {k1: 0.525043, k2: 0.852884, k3: 0.806747, k_i: 0.0725929, omega_d: 1.76777}
        objective: 31000012.152943943
        modes: {nominal: -0.0831, common x0.6: 0.0932, common x1.4: 0.0578, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: -0.0831, CM_alpha x0.6: -0.0751, CM_alpha x1.4: -0.1082,
          c_e x0.6: 0.2952, c_e x1.4: -0.0776}
        stage: initial
      - gains: {k1: 1.15191, k2: 0.783717, k3: 0.533304, k_i: 1.99649, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4697, common x1.4: 0.328, CL_delta_e x0.6: 0.1054,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0831, CM_alpha x1.4: 0.1098,
          c_e x0.6: 0.6054}
        stage: initial
      - gains: {k1: 0.447675, k2: 2.38411, k3: 8.78207, k_i: 0.247293, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1619}
        stage: initial
      - gains: {k1: 1.01481, k2: 0.337373, k3: 0.643231, k_i: 0.123527, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0831, common x0.6: 0.1234, common x1.4: 0.6349}
        stage: initial
      - gains: {k1: 0.842121, k2: 2.69728, k3: 3.61524, k_i: 1.13472, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0327}
        stage: initial
      - gains: {k1: 0.738379, k2: 0.384189, k3: 1.15406, k_i: 0.913703, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2536, common x1.4: 0.4362, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.712}
        stage: initial
      - gains: {k1: 1.41426, k2: 1.00741, k3: 4.65249, k_i: 0.050577, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.4821}
        stage: initial
      - gains: {k1: 2.05815, k2: 1.65607, k3: 2.64624, k_i: 0.396207, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.6905}
        stage: initial
      - gains: {k1: 0.689574, k2: 1.09962, k3: 1.92566, k_i: 1.41266, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4203, common x1.4: 0.0121, CL_delta_e x0.6: -0.0783,
          CL_delta_e x1.4: 0.0163, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0703,
          c_e x0.6: 0.5067}
        stage: initial
      - gains: {k1: 2.59714, k2: 1.96827, k3: 7.15304, k_i: 0.704768, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.7367}
        stage: initial
      - gains: {k1: 0.559511, k2: 1.43358, k3: 6.49253, k_i: 0.178241, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0129}
        stage: initial
      - gains: {k1: 0.995277, k2: 2.77524, k3: 1.40508, k_i: 0.42079, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.4666, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.0894}
        stage: initial
      - gains: {k1: 1.18714, k2: 0.346122, k3: 3.50273, k_i: 0.204198, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.1626}
        stage: initial
      - gains: {k1: 0.655506, k2: 2.21011, k3: 1.62248, k_i: 0.120649, omega_d: 1.76777}
        objective: 27000030.083716687
        modes: {nominal: -0.0832, common x0.6: 0.0559, common x1.4: -0.0832, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.052, CM_alpha x0.6: -0.0814, CM_alpha x1.4: -0.085, c_e x0.6: 0.06,
          c_e x1.4: -0.082}
        stage: initial
      - gains: {k1: 2.92076, k2: 0.47377, k3: 7.45178, k_i: 0.831786, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.9549}
        stage: initial
      - gains: {k1: 0.314965, k2: 0.866874, k3: 5.17247, k_i: 0.311431, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0239, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.2365}
        stage: initial
      - gains: {k1: 2.18292, k2: 2.41826, k3: 2.30609, k_i: 0.0724331, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.8764}
        stage: initial
      - gains: {k1: 0.546054, k2: 0.347695, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: 19000005.219165407
        modes: {nominal: -0.0761, common x0.6: 0.4791, common x1.4: 0.319, CL_delta_e x0.6: 0.044,
          CL_delta_e x1.4: 0.4376, CM_alpha x0.6: -0.0761, CM_alpha x1.4: -0.0552,
          c_e x0.6: 0.3615, c_e x1.4: -0.0832}
        stage: initial
      - gains: {k1: 0.912393, k2: 0.768861, k3: 1.07629, k_i: 2.93049, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5094}
        stage: initial
      - gains: {k1: 1.36525, k2: 1.23922, k3: 2.05322, k_i: 1.2331, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1775}
        stage: initial
      - gains: {k1: 0.750742, k2: 0.692254, k3: 0.700968, k_i: 0.287854, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1146, common x1.4: 0.301, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.3655}
        stage: initial
      - gains: {k1: 0.459103, k2: 1.08941, k3: 1.04711, k_i: 0.0872811, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.057, common x1.4: 0.4427, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 2.0272}
        stage: initial
      - gains: {k1: 2.3212, k2: 1.37096, k3: 0.826666, k_i: 0.0610642, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.7795}
        stage: initial
      - gains: {k1: 0.375891, k2: 1.82083, k3: 0.528263, k_i: 1.65406, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.07, common x0.6: 0.3864, common x1.4: 0.5399}
        stage: initial
      - gains: {k1: 1.82189, k2: 0.455523, k3: 9.69883, k_i: 0.14849, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.3177}
        stage: initial
      - gains: {k1: 0.487743, k2: 0.579387, k3: 2.7311, k_i: 0.889633, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1646, common x1.4: 0.137, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.4509}
        stage: initial
      - gains: {k1: 1.52873, k2: 1.5589, k3: 4.69427, k_i: 0.559929, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.5769}
        stage: initial
      - gains: {k1: 1.38227, k2: 0.320509, k3: 3.62915, k_i: 0.620276, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.3315}
        stage: initial
      - gains: {k1: 0.741944, k2: 0.788774, k3: 7.83667, k_i: 0.115793, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.2803}
        stage: initial
      - gains: {k1: 0.642822, k2: 0.437882, k3: 1.14499, k_i: 2.42278, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0255}
        stage: initial
      - gains: {k1: 0.478921, k2: 1.93086, k3: 1.82504, k_i: 2.3217, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4343, common x1.4: 0.142, CL_delta_e x0.6: 0.0116,
          CL_delta_e x1.4: 4.2837}
        stage: initial
      - gains: {k1: 1.98334, k2: 0.822708, k3: 4.90522, k_i: 0.957298, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.9561}
        stage: initial
      - gains: {k1: 1.63841, k2: 1.56845, k3: 9.93042, k_i: 0.451238, omega_d: 7.07107}
        objective: null
        modes: {nominal: 1.1974}
        stage: initial
      - gains: {k1: 1.08635, k2: 0.48953, k3: 1.43865, k_i: 0.744431, omega_d: 1.25}
        objective: 30000025.85933343
        modes: {nominal: -0.0833, common x0.6: 0.3052, common x1.4: 0.2739, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0811, CM_alpha x0.6: -0.0827, CM_alpha x1.4: -0.0838,
          c_e x0.6: 0.447, c_e x1.4: -0.0829}
        stage: initial
      - gains: {k1: 1.72673, k2: 2.83778, k3: 0.903074, k_i: 0.0996256, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.3914}
        stage: initial
      - gains: {k1: 0.385745, k2: 2.28066, k3: 0.642416, k_i: 1.10787, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3058, common x1.4: 0.2386, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7338}
        stage: initial
      - gains: {k1: 2.67678, k2: 0.347096, k3: 2.66242, k_i: 0.176968, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.2758}
        stage: initial
      - gains: {k1: 0.535436, k2: 1.25258, k3: 2.87829, k_i: 1.6916, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4853, common x1.4: -0.0833, CL_delta_e x0.6: 0.1176,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0833, CM_alpha x1.4: 0.1245,
          c_e x0.6: 0.6161}
        stage: initial
      - gains: {k1: 0.437465, k2: 0.583865, k3: 0.834591, k_i: 0.0751805, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0831, common x0.6: 0.0505, common x1.4: 0.3892, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 1.2457}
        stage: initial
      - gains: {k1: 2.31381, k2: 2.03963, k3: 5.89789, k_i: 0.340028, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.3737}
        stage: initial
      - gains: {k1: 1.19283, k2: 1.31492, k3: 2.13891, k_i: 0.054056, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.053}
        stage: initial
      - gains: {k1: 0.834651, k2: 0.650261, k3: 3.93264, k_i: 0.231206, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0562, common x0.6: -0.0832, common x1.4: 0.3207, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.1821}
        stage: initial
      - gains: {k1: 0.319375, k2: 0.983885, k3: 0.583304, k_i: 0.281005, omega_d: 1.76777}
        objective: 31000008.250875607
        modes: {nominal: -0.0833, common x0.6: 0.1665, common x1.4: 0.0148, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0817, CM_alpha x1.4: -0.0112,
          c_e x0.6: 0.4293, c_e x1.4: -0.0822}
        stage: initial
      - gains: {k1: 2.19325, k2: 1.41427, k3: 2.49625, k_i: 2.50772, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.7683}
        stage: initial
      - gains: {k1: 1.16603, k2: 0.635016, k3: 1.46774, k_i: 0.0578296, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0495}
        stage: initial
      - gains: {k1: 0.622157, k2: 0.370738, k3: 7.41915, k_i: 0.266131, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1206}
        stage: initial
      - gains: {k1: 1.40315, k2: 2.4651, k3: 1.61284, k_i: 0.066328, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.1867}
        stage: initial
      - gains: {k1: 0.480189, k2: 2.6412, k3: 1.18575, k_i: 2.06133, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.392, common x1.4: 0.4792, CL_delta_e x0.6: -0.0558,
          CL_delta_e x1.4: 2.3769}
        stage: initial
      - gains: {k1: 1.67636, k2: 0.749645, k3: 0.773083, k_i: 1.09226, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.2894}
        stage: initial
      - gains: {k1: 2.85015, k2: 0.584374, k3: 0.947658, k_i: 0.108506, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.2419}
        stage: initial
      - gains: {k1: 2.29198, k2: 1.79965, k3: 0.550455, k_i: 0.31338, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.7457}
        stage: initial
      - gains: {k1: 0.572733, k2: 0.880194, k3: 1.98199, k_i: 1.74275, omega_d: 1.25}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4983, common x1.4: -0.0833, CL_delta_e x0.6: 0.1633,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: 0.2065,
          c_e x0.6: 0.6546}
        stage: initial
      - gains: {k1: 0.387606, k2: 0.343173, k3: 8.55444, k_i: 0.167895, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0695}
        stage: initial
      - gains: {k1: 0.775207, k2: 1.04869, k3: 4.47571, k_i: 0.477168, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0229}
        stage: initial
      - gains: {k1: 0.317973, k2: 1.24344, k3: 5.11278, k_i: 0.10516, omega_d: 1.76777}
        objective: 26000032.51710141
        modes: {nominal: -0.0833, common x0.6: -0.0639, common x1.4: -0.0606, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0823, CM_alpha x1.4: -0.0841,
          c_e x0.6: -0.0846, c_e x1.4: -0.0826}
        stage: initial
      - gains: {k1: 1.72923, k2: 0.50323, k3: 0.60903, k_i: 0.56491, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.3136}
        stage: initial
      - gains: {k1: 0.962311, k2: 0.414736, k3: 6.83715, k_i: 0.840305, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.3393}
        stage: initial
      - gains: {k1: 0.837672, k2: 1.66484, k3: 3.36715, k_i: 0.196432, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0512, common x0.6: -0.0833, common x1.4: 0.2138, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 3.8839}
        stage: initial
      - gains: {k1: 0.461754, k2: 1.99062, k3: 3.10556, k_i: 0.755012, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.0636, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.422}
        stage: initial
      - gains: {k1: 2.42075, k2: 1.70348, k3: 1.60008, k_i: 0.328174, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.9728}
        stage: initial
      - gains: {k1: 1.79073, k2: 0.312527, k3: 1.29617, k_i: 0.0887272, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.4279}
        stage: initial
      - gains: {k1: 0.348802, k2: 1.62639, k3: 7.32743, k_i: 1.76524, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0265}
        stage: initial
      - gains: {k1: 1.53191, k2: 0.653993, k3: 4.14017, k_i: 0.583548, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.5074}
        stage: initial
      - gains: {k1: 0.659372, k2: 0.516611, k3: 6.34851, k_i: 0.0813615, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.063}
        stage: initial
      - gains: {k1: 0.316379, k2: 0.729382, k3: 0.567164, k_i: 0.403538, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.194, common x1.4: 0.344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.381}
        stage: initial
      - gains: {k1: 0.482739, k2: 1.05488, k3: 1.15276, k_i: 0.998541, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.363, common x1.4: 0.0414, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.083, CM_alpha x1.4: 0.0445,
          c_e x0.6: 0.5202}
        stage: initial
      - gains: {k1: 1.07442, k2: 0.555796, k3: 2.69784, k_i: 0.15938, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0021}
        stage: initial
      - gains: {k1: 0.453609, k2: 1.34282, k3: 0.882761, k_i: 0.277419, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0127, common x1.4: 0.4085, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.3904}
        stage: initial
      - gains: {k1: 0.727909, k2: 0.402186, k3: 0.64028, k_i: 0.714224, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2665, common x1.4: 0.555}
        stage: initial
      - gains: {k1: 2.908, k2: 2.84669, k3: 2.33969, k_i: 0.123684, omega_d: 10.0}
        objective: null
        modes: {nominal: 1.3434}
        stage: initial
      - gains: {k1: 1.2803, k2: 0.822356, k3: 0.741475, k_i: 2.51476, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0304}
        stage: initial
      - gains: {k1: 0.583143, k2: 2.00969, k3: 5.37842, k_i: 1.35939, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0664, common x0.6: -0.0501, common x1.4: 0.3213, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.1745}
        stage: initial
      - gains: {k1: 0.88269, k2: 2.38537, k3: 3.76408, k_i: 0.0613345, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.0057}
        stage: initial
      - gains: {k1: 1.1065, k2: 1.22873, k3: 9.81117, k_i: 2.01471, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.7825}
        stage: initial
      - gains: {k1: 2.22987, k2: 0.369659, k3: 1.99008, k_i: 0.201053, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.8386}
        stage: initial
      - gains: {k1: 0.57283, k2: 1.71869, k3: 5.76018, k_i: 2.37018, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0156}
        stage: initial
      - gains: {k1: 1.68086, k2: 0.424338, k3: 9.46582, k_i: 1.43032, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.1736}
        stage: initial
      - gains: {k1: 2.7147, k2: 2.22713, k3: 0.634065, k_i: 1.05632, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.1327}
        stage: initial
      - gains: {k1: 2.52762, k2: 0.309503, k3: 7.20777, k_i: 0.0861622, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.6219}
        stage: initial
      - gains: {k1: 1.16133, k2: 0.352324, k3: 5.47571, k_i: 0.120984, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.3435}
        stage: initial
      - gains: {k1: 0.42362, k2: 2.60073, k3: 0.525166, k_i: 0.0536383, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0828, common x1.4: 0.3949, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 1.5543}
        stage: initial
      - gains: {k1: 2.16021, k2: 0.549994, k3: 1.20061, k_i: 0.0829093, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.7196}
        stage: initial
      - gains: {k1: 0.824556, k2: 2.29637, k3: 3.98255, k_i: 0.52431, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0186}
        stage: initial
      - gains: {k1: 0.695608, k2: 1.40351, k3: 3.7576, k_i: 0.361632, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.1394, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.0767}
        stage: initial
      - gains: {k1: 0.480517, k2: 1.20628, k3: 2.13171, k_i: 2.16973, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4454, common x1.4: 0.3542, CL_delta_e x0.6: 0.0218,
          CL_delta_e x1.4: 2.09}
        stage: initial
      - gains: {k1: 1.38942, k2: 1.07709, k3: 2.54538, k_i: 0.249648, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.2327}
        stage: initial
      - gains: {k1: 0.762821, k2: 0.629972, k3: 2.71656, k_i: 0.208717, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0402, common x1.4: 0.0856, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7061}
        stage: initial
      - gains: {k1: 0.382306, k2: 1.61394, k3: 1.74799, k_i: 0.163439, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0832, common x1.4: 0.2376, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.3305}
        stage: initial
      - gains: {k1: 0.966602, k2: 0.526792, k3: 0.873311, k_i: 1.15247, omega_d: 1.76777}
        objective: 30000020.70185414
        modes: {nominal: -0.0833, common x0.6: 0.3573, common x1.4: 0.3316, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.238, CM_alpha x0.6: -0.0829, CM_alpha x1.4: 0.0074, c_e x0.6: 0.4933,
          c_e x1.4: -0.083}
        stage: initial
      - gains: {k1: 1.72943, k2: 0.918251, k3: 1.3635, k_i: 0.745045, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.3904}
        stage: initial
      - gains: {k1: 0.314081, k2: 0.801706, k3: 0.938795, k_i: 0.458952, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1671, common x1.4: 0.3124, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.3845}
        stage: initial
      - gains: {k1: 0.374549, k2: 0.74461, k3: 8.00555, k_i: 0.739382, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.001}
        stage: initial
      - gains: {k1: 1.84441, k2: 2.92609, k3: 2.22003, k_i: 0.0745782, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.6299}
        stage: initial
      - gains: {k1: 0.443133, k2: 2.019, k3: 1.33484, k_i: 1.42578, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2878, common x1.4: 0.3875, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.7683}
        stage: initial
      - gains: {k1: 0.921815, k2: 0.619667, k3: 1.69556, k_i: 0.119422, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0832, common x0.6: 0.0073, common x1.4: 0.2987, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 0.8878}
        stage: initial
      - gains: {k1: 0.526605, k2: 0.356761, k3: 3.9567, k_i: 2.66265, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0028}
        stage: initial
      - gains: {k1: 0.805921, k2: 0.329181, k3: 0.556565, k_i: 0.316236, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2031, common x1.4: 0.4456, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.7958}
        stage: initial
      - gains: {k1: 1.56221, k2: 1.13096, k3: 1.2536, k_i: 1.00264, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.2346}
        stage: initial
      - gains: {k1: 0.324157, k2: 1.73796, k3: 2.71897, k_i: 0.221586, omega_d: 2.5}
        objective: 26000034.05179253
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.474, CM_alpha x0.6: -0.0827, CM_alpha x1.4: -0.0838,
          c_e x0.6: -0.0841, c_e x1.4: -0.0829}
        stage: initial
      - gains: {k1: 0.594431, k2: 0.4216, k3: 5.31118, k_i: 0.0968654, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0669, common x0.6: -0.0831, common x1.4: 0.1723, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 4.3088}
        stage: initial
      - gains: {k1: 1.06438, k2: 0.544038, k3: 2.57009, k_i: 0.0561346, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0236}
        stage: initial
      - gains: {k1: 2.44227, k2: 0.839315, k3: 6.08473, k_i: 0.177497, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.4541}
        stage: initial
      - gains: {k1: 1.33971, k2: 0.494003, k3: 0.896427, k_i: 1.24375, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.0299}
        stage: initial
      - gains: {k1: 2.10885, k2: 1.06427, k3: 0.735013, k_i: 0.589882, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.6334}
        stage: initial
      - gains: {k1: 0.635822, k2: 1.60188, k3: 0.672139, k_i: 2.16421, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4477, common x1.4: 0.5969}
        stage: initial
      - gains: {k1: 1.10295, k2: 2.29816, k3: 3.72356, k_i: 0.486656, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1794}
        stage: initial
      - gains: {k1: 2.61931, k2: 1.44771, k3: 9.37795, k_i: 0.254404, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.9695}
        stage: initial
      - gains: {k1: 1.07483, k2: 1.37153, k3: 9.15059, k_i: 0.144421, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.6815}
        stage: initial
      - gains: {k1: 1.48824, k2: 0.306856, k3: 0.555462, k_i: 0.940286, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.083}
        stage: initial
      - gains: {k1: 1.18755, k2: 2.22046, k3: 0.750024, k_i: 0.233056, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0803, common x0.6: -0.0041, common x1.4: 0.4782, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.4182}
        stage: initial
      - gains: {k1: 0.802141, k2: 1.06119, k3: 0.629298, k_i: 0.0710517, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0826, common x0.6: 0.0018, common x1.4: 0.3667, CL_delta_e x0.6: -0.0823,
          CL_delta_e x1.4: 4.2415}
        stage: initial
      - gains: {k1: 2.56642, k2: 0.357715, k3: 1.67913, k_i: 0.200163, omega_d: 5.0}
        objective: null
        modes: {nominal: 1.0769}
        stage: initial
      - gains: {k1: 0.475113, k2: 1.10865, k3: 1.18005, k_i: 0.359945, omega_d: 1.76777}
        objective: 31000004.065221686
        modes: {nominal: -0.0833, common x0.6: 0.1648, common x1.4: -0.0227, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0824, CM_alpha x1.4: -0.0841,
          c_e x0.6: 0.3521, c_e x1.4: -0.0827}
        stage: initial
      - gains: {k1: 0.880113, k2: 1.72666, k3: 1.95163, k_i: 2.42353, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.557}
        stage: initial
      - gains: {k1: 1.35312, k2: 0.833691, k3: 3.10673, k_i: 1.65496, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.2591}
        stage: initial
      - gains: {k1: 0.458698, k2: 2.96636, k3: 5.01954, k_i: 0.0516568, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0831, common x0.6: -0.0833, common x1.4: 0.1595, CL_delta_e x0.6: -0.0831,
          CL_delta_e x1.4: 1.4532}
        stage: initial
      - gains: {k1: 0.610168, k2: 0.571565, k3: 6.57846, k_i: 2.24125, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.021}
        stage: initial
      - gains: {k1: 2.2291, k2: 2.32508, k3: 4.1093, k_i: 0.0882289, omega_d: 1.25}
        objective: null
        modes: {nominal: 1.0773}
        stage: initial
      - gains: {k1: 0.330711, k2: 0.463547, k3: 8.14123, k_i: 0.606731, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0124}
        stage: initial
      - gains: {k1: 0.367171, k2: 1.53254, k3: 3.44009, k_i: 0.126348, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: -0.0833, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 4.4368}
        stage: initial
      - gains: {k1: 0.696307, k2: 0.733578, k3: 1.29034, k_i: 0.696614, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1842, common x1.4: 0.4596, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.5077}
        stage: initial
      - gains: {k1: 2.89966, k2: 0.424981, k3: 0.934633, k_i: 1.10904, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.2855}
        stage: initial
      - gains: {k1: 1.86595, k2: 0.637138, k3: 2.66027, k_i: 0.415843, omega_d: 3.53553}
        objective: null
        modes: {nominal: 0.6324}
        stage: initial
      - gains: {k1: 0.347701, k2: 1.18971, k3: 7.50467, k_i: 0.542266, omega_d: 1.76777}
        objective: 24000018.283720363
        modes: {nominal: -0.0807, common x0.6: 0.0713, common x1.4: 0.3132, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0718, CM_alpha x0.6: -0.0806, CM_alpha x1.4: -0.0809,
          c_e x0.6: 0.0511, c_e x1.4: -0.0808}
        stage: initial
      - gains: {k1: 0.682394, k2: 0.823049, k3: 4.59656, k_i: 1.3241, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.2853, common x1.4: 0.2701, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6413}
        stage: initial
      - gains: {k1: 0.601347, k2: 1.53206, k3: 2.01092, k_i: 0.0867689, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.0832, common x0.6: -0.0832, common x1.4: 0.3157, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 2.7675}
        stage: initial
      - gains: {k1: 2.59324, k2: 0.345061, k3: 0.947829, k_i: 2.87108, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.8495}
        stage: initial
      - gains: {k1: 1.97315, k2: 2.52531, k3: 2.51542, k_i: 0.166061, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.7423}
        stage: initial
      - gains: {k1: 0.403729, k2: 0.378599, k3: 2.84578, k_i: 1.66497, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0662, common x0.6: 0.3648, common x1.4: 0.1781, CL_delta_e x0.6: 0.0254,
          CL_delta_e x1.4: 1.8228}
        stage: initial
      - gains: {k1: 1.17901, k2: 2.65279, k3: 6.64229, k_i: 0.430642, omega_d: 5.0}
        objective: null
        modes: {nominal: 0.554}
        stage: initial
      - gains: {k1: 1.3786, k2: 2.11354, k3: 3.5129, k_i: 0.0536461, omega_d: 1.25}
        objective: null
        modes: {nominal: 0.3414}
        stage: initial
      - gains: {k1: 0.726169, k2: 0.495407, k3: 0.591677, k_i: 0.312083, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.1692, common x1.4: 0.5453}
        stage: initial
      - gains: {k1: 0.465768, k2: 0.420785, k3: 1.796, k_i: 0.129708, omega_d: 2.5}
        objective: 31000008.801696997
        modes: {nominal: -0.0832, common x0.6: -0.0092, common x1.4: 0.1061, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 0.4503, CM_alpha x0.6: -0.0795, CM_alpha x1.4: -0.0874,
          c_e x0.6: 0.1913, c_e x1.4: -0.0808}
        stage: initial
      - gains: {k1: 2.73381, k2: 0.78401, k3: 1.23697, k_i: 0.75237, omega_d: 1.76777}
        objective: null
        modes: {nominal: 1.1796}
        stage: initial
      - gains: {k1: 1.82741, k2: 1.0795, k3: 0.627086, k_i: 1.04692, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.4025}
        stage: initial
      - gains: {k1: 1.55542, k2: 0.537762, k3: 9.19588, k_i: 0.27118, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.0594}
        stage: initial
      - gains: {k1: 0.826001, k2: 1.45275, k3: 5.25083, k_i: 1.84736, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.1077}
        stage: initial
      - gains: {k1: 0.329257, k2: 0.639136, k3: 0.876628, k_i: 0.2308, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.0937, common x1.4: 0.3933, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: 1.8371}
        stage: initial
      - gains: {k1: 1.08546, k2: 1.92337, k3: 1.50491, k_i: 0.0799858, omega_d: 10.0}
        objective: null
        modes: {nominal: -0.0569, common x0.6: -0.0781, common x1.4: 0.4089, CL_delta_e x0.6: -0.0781,
          CL_delta_e x1.4: 3.7785}
        stage: initial
      - gains: {k1: 0.823848, k2: 1.4103, k3: 1.37328, k_i: 0.480263, omega_d: 1.76777}
        objective: 28000021.42922637
        modes: {nominal: -0.0833, common x0.6: 0.1981, common x1.4: 0.0703, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.1559, CM_alpha x0.6: -0.0828, CM_alpha x1.4: -0.0838,
          c_e x0.6: 0.2755, c_e x1.4: -0.0829}
        stage: initial
      - gains: {k1: 2.03671, k2: 1.25662, k3: 3.03603, k_i: 0.132873, omega_d: 7.07107}
        objective: null
        modes: {nominal: 0.782}
        stage: initial
      - gains: {k1: 2.89915, k2: 0.68626, k3: 1.6263, k_i: 0.609959, omega_d: 2.5}
        objective: null
        modes: {nominal: 1.3591}
        stage: initial
      - gains: {k1: 0.340705, k2: 1.02781, k3: 0.755605, k_i: 0.152187, omega_d: 1.25}
        objective: 31000010.58260103
        modes: {nominal: -0.0833, common x0.6: 0.1536, common x1.4: -0.0833, CL_delta_e x0.6: -0.0832,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0807, CM_alpha x1.4: -0.0524,
          c_e x0.6: 0.4212, c_e x1.4: -0.0805}
        stage: initial
      - gains: {k1: 1.88575, k2: 2.32434, k3: 1.02392, k_i: 0.295781, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.5164}
        stage: initial
      - gains: {k1: 1.00366, k2: 0.799452, k3: 0.589662, k_i: 1.91028, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3638, common x1.4: 0.7702}
        stage: initial
      - gains: {k1: 0.56354, k2: 2.96314, k3: 3.59491, k_i: 1.283, omega_d: 5.0}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.1061, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 2.379}
        stage: initial
      - gains: {k1: 0.491161, k2: 1.59881, k3: 2.42605, k_i: 1.62826, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4672, common x1.4: -0.0833, CL_delta_e x0.6: -0.0137,
          CL_delta_e x1.4: -0.0833, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0259,
          c_e x0.6: 0.5483}
        stage: initial
      - gains: {k1: 0.650849, k2: 0.417659, k3: 4.08641, k_i: 0.0750182, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0828, common x1.4: 0.1454, CL_delta_e x0.6: -0.083,
          CL_delta_e x1.4: 1.2768}
        stage: initial
      - gains: {k1: 0.386831, k2: 0.604456, k3: 1.07003, k_i: 0.050062, omega_d: 7.07107}
        objective: null
        modes: {nominal: -0.083, common x0.6: -0.0042, common x1.4: 0.3044, CL_delta_e x0.6: -0.0828,
          CL_delta_e x1.4: 2.4015}
        stage: initial
      - gains: {k1: 1.38907, k2: 1.94399, k3: 0.668875, k_i: 1.07399, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0697}
        stage: initial
      - gains: {k1: 1.50704, k2: 0.525629, k3: 9.67684, k_i: 0.0910332, omega_d: 3.53553}
        objective: null
        modes: {nominal: 1.0702}
        stage: initial
      - gains: {k1: 0.782331, k2: 0.88201, k3: 4.98922, k_i: 0.667396, omega_d: 1.76777}
        objective: null
        modes: {nominal: 0.0007}
        stage: initial
      - gains: {k1: 1.09788, k2: 0.311008, k3: 8.27605, k_i: 0.187374, omega_d: 10.0}
        objective: null
        modes: {nominal: 0.51}
        stage: initial
      - gains: {k1: 2.4494, k2: 0.379327, k3: 6.81406, k_i: 2.35265, omega_d: 7.07107}
        objective: null
        modes: {nominal: 1.4674}
        stage: initial
      - gains: {k1: 0.453257, k2: 2.06313, k3: 2.08593, k_i: 0.385946, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0833, common x0.6: -0.0833, common x1.4: 0.2017, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.4543}
        stage: initial
      - gains: {k1: 0.728175, k2: 0.347695, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0684}
        stage: refine
      - gains: {k1: 0.409483, k2: 0.347695, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: 22000004.9250705
        modes: {nominal: -0.054, common x0.6: 0.4967, common x1.4: 0.1671, CL_delta_e x0.6: 0.1077,
          CL_delta_e x1.4: 0.3074, CM_alpha x0.6: -0.0832, CM_alpha x1.4: 0.0334,
          c_e x0.6: 0.4277, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.347695, k3: 8.88806, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.2118}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.347695, k3: 4.2029, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.4949, common x1.4: 0.0471, CL_delta_e x0.6: 0.0766,
          CL_delta_e x1.4: 0.5026}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.347695, k3: 6.11193, k_i: 2.30713, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.068, common x0.6: 0.4068, common x1.4: 0.3211, CL_delta_e x0.6: -0.0036,
          CL_delta_e x1.4: 1.1821}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.347695, k3: 6.11193, k_i: 2.30713, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0811, common x0.6: 0.5285}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.347695, k3: 6.11193, k_i: 3.0, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0562, common x0.6: 0.5843}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.347695, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 21000008.17691184
        modes: {nominal: -0.076, common x0.6: 0.2763, common x1.4: 0.3178, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3949, CM_alpha x0.6: -0.0761, CM_alpha x1.4: -0.0761,
          c_e x0.6: 0.1571, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: 19000004.953642
        modes: {nominal: -0.0742, common x0.6: 0.4853, common x1.4: 0.3228, CL_delta_e x0.6: 0.038,
          CL_delta_e x1.4: 0.4565, CM_alpha x0.6: -0.0742, CM_alpha x1.4: -0.0668,
          c_e x0.6: 0.3614, c_e x1.4: -0.0823}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.3, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: 19000005.340981733
        modes: {nominal: -0.0769, common x0.6: 0.4761, common x1.4: 0.3175, CL_delta_e x0.6: 0.0461,
          CL_delta_e x1.4: 0.4298, CM_alpha x0.6: -0.0769, CM_alpha x1.4: -0.0508,
          c_e x0.6: 0.3608, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: 19000004.64841204
        modes: {nominal: -0.0716, common x0.6: 0.4917, common x1.4: 0.3277, CL_delta_e x0.6: 0.0287,
          CL_delta_e x1.4: 0.4817, CM_alpha x0.6: -0.0717, CM_alpha x1.4: -0.0717,
          c_e x0.6: 0.3574, c_e x1.4: -0.0788}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 6.11193, k_i: 3.0, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0648, common x0.6: 0.5913}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 19000008.558878656
        modes: {nominal: -0.0741, common x0.6: 0.2807, common x1.4: 0.3215, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4132, CM_alpha x0.6: -0.0741, CM_alpha x1.4: -0.0742,
          c_e x0.6: 0.1505, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 0.728175, k2: 0.463658, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0704}
        stage: refine
      - gains: {k1: 0.409483, k2: 0.463658, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0628, common x0.6: 0.5024}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 8.88806, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.214}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 4.2029, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5017}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 6.11193, k_i: 2.30713, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0658, common x0.6: 0.412, common x1.4: 0.3254, CL_delta_e x0.6: -0.0127,
          CL_delta_e x1.4: 1.2018}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.463658, k3: 6.11193, k_i: 2.30713, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0794, common x0.6: 0.5332}
        stage: refine
      - gains: {k1: 0.728175, k2: 0.618298, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0731}
        stage: refine
      - gains: {k1: 0.409483, k2: 0.618298, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.075, common x0.6: 0.508}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 3.0, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0717, common x0.6: 0.5989}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 18000007.93842435
        modes: {nominal: -0.0715, common x0.6: 0.2842, common x1.4: 0.3266, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4376, CM_alpha x0.6: -0.0715, CM_alpha x1.4: -0.0716,
          c_e x0.6: 0.1378, c_e x1.4: -0.0808}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 6.11193, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0682, common x0.6: 0.4971, common x1.4: 0.3344, CL_delta_e x0.6: 0.0141,
          CL_delta_e x1.4: 0.5153}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 8.88806, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.2169}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 4.2029, k_i: 2.30713, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.5087}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 2.30713, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0628, common x0.6: 0.4167, common x1.4: 0.3313, CL_delta_e x0.6: -0.0261,
          CL_delta_e x1.4: 1.2281}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 2.30713, omega_d: 1.76777}
        objective: null
        modes: {nominal: -0.0772, common x0.6: 0.538}
        stage: refine
      - gains: {k1: 0.728175, k2: 0.618298, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.0734}
        stage: refine
      - gains: {k1: 0.409483, k2: 0.618298, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 19000008.27491348
        modes: {nominal: -0.0833, common x0.6: 0.3038, common x1.4: 0.174, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3122, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.2125, c_e x1.4: -0.0832}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 8.88806, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.2171}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 4.2029, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.322, common x1.4: 0.0538, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5013}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 0.828962, omega_d: 2.5}
        objective: 21000011.778163232
        modes: {nominal: -0.0714, common x0.6: 0.0706, common x1.4: 0.3258, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.413, CM_alpha x0.6: -0.0715, CM_alpha x1.4: -0.0715,
          c_e x0.6: -0.059, c_e x1.4: -0.082}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 18000007.16431807
        modes: {nominal: -0.068, common x0.6: 0.2855, common x1.4: 0.3333, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.47, CM_alpha x0.6: -0.0681, CM_alpha x1.4: -0.0681, c_e x0.6: 0.1148,
          c_e x1.4: -0.076}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 1.38294, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0635, common x0.6: 0.1793, common x1.4: 0.3284, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 1.1934}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.618298, k3: 6.11193, k_i: 1.38294, omega_d: 1.76777}
        objective: 23000009.144213736
        modes: {nominal: -0.0765, common x0.6: 0.3738, common x1.4: 0.3213, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: -0.0617, CM_alpha x0.6: -0.0765, CM_alpha x1.4: -0.0765,
          c_e x0.6: 0.3538, c_e x1.4: -0.0831}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 6.11193, k_i: 0.828962, omega_d: 2.5}
        objective: 21000010.37615401
        modes: {nominal: -0.0679, common x0.6: 0.0722, common x1.4: 0.3326, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4448, CM_alpha x0.6: -0.068, CM_alpha x1.4: -0.068, c_e x0.6: -0.0738,
          c_e x1.4: -0.0772}
        stage: refine
      - gains: {k1: 0.546054, k2: 1.09951, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0634, common x0.6: 0.2828, common x1.4: 0.3424, CL_delta_e x0.6: -0.0829,
          CL_delta_e x1.4: 0.5129}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 8.88806, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: 0.2211}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 4.2029, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0833, common x0.6: 0.3234, common x1.4: 0.0598, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5332}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 6.11193, k_i: 1.38294, omega_d: 3.53553}
        objective: null
        modes: {nominal: -0.0595, common x0.6: 0.1691, common x1.4: 0.3363, CL_delta_e x0.6: -0.0815,
          CL_delta_e x1.4: 1.2278}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.952134, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 18000006.89346574
        modes: {nominal: -0.0659, common x0.6: 0.2848, common x1.4: 0.3375, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.49, CM_alpha x0.6: -0.0659, CM_alpha x1.4: -0.066, c_e x0.6: 0.0977,
          c_e x1.4: -0.0731}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.714, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 18000007.533613008
        modes: {nominal: -0.0699, common x0.6: 0.2853, common x1.4: 0.3297, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4526, CM_alpha x0.6: -0.0699, CM_alpha x1.4: -0.07, c_e x0.6: 0.1279,
          c_e x1.4: -0.0786}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
        objective: 18000005.803009365
        modes: {nominal: -0.0681, common x0.6: 0.3917, common x1.4: 0.3338, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4892, CM_alpha x0.6: -0.0682, CM_alpha x1.4: -0.0682,
          c_e x0.6: 0.2247, c_e x1.4: -0.0752}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.824514, k3: 6.11193, k_i: 1.0707, omega_d: 2.5}
        objective: 20000008.457768254
        modes: {nominal: -0.068, common x0.6: 0.1778, common x1.4: 0.3329, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4557, CM_alpha x0.6: -0.068, CM_alpha x1.4: -0.0681,
          c_e x0.6: 0.0099, c_e x1.4: -0.0767}
        stage: refine
      - gains: {k1: 0.630574, k2: 0.824514, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0007}
        stage: refine
      - gains: {k1: 0.472864, k2: 0.824514, k3: 6.11193, k_i: 1.38294, omega_d: 2.5}
        objective: 19000007.344835427
        modes: {nominal: -0.0833, common x0.6: 0.294, common x1.4: 0.2513, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4024, CM_alpha x0.6: -0.0832, CM_alpha x1.4: -0.0834,
          c_e x0.6: 0.1563, c_e x1.4: -0.0833}
        stage: refine
      - gains: {k1: 0.586794, k2: 0.824514, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
        objective: null
        modes: {nominal: -0.0357}
        stage: refine
      - gains: {k1: 0.546054, k2: 0.854719, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
        objective: 18000005.737438016
        modes: {nominal: -0.0676, common x0.6: 0.3919, common x1.4: 0.3348, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4941, CM_alpha x0.6: -0.0677, CM_alpha x1.4: -0.0677,
          c_e x0.6: 0.2216, c_e x1.4: -0.0745}
        stage: refine
    velocity:
      gains: {k_I: 3.0, k_P: 1.72102}
      objective: 18000000.53458052
      departed: 18
      mean_cost: 0.5345805212855339
      flown: 31
      refused_by_margin: 16
      wall_s: 165.9
      partner: {k1: 0.546054, k2: 0.854719, k3: 6.11193, k_i: 1.78623, omega_d: 2.5}
      history:
      - gains: {k_I: 0.0596977, k_P: 1.27298}
        objective: null
        modes: {nominal: -0.049}
        stage: initial
      - gains: {k_I: 0.940558, k_P: 0.118937}
        objective: null
        modes: {nominal: -0.0436}
        stage: initial
      - gains: {k_I: 0.573548, k_P: 0.12487}
        objective: null
        modes: {nominal: -0.0471}
        stage: initial
      - gains: {k_I: 1.91635, k_P: 0.437372}
        objective: 21000001.135455284
        modes: {nominal: -0.067, common x0.6: 0.4049, common x1.4: 0.3363, CL_delta_e x0.6: 0.0122,
          CL_delta_e x1.4: 0.379, CM_alpha x0.6: -0.0671, CM_alpha x1.4: -0.0562,
          c_e x0.6: 0.3125, c_e x1.4: -0.074}
        stage: initial
      - gains: {k_I: 0.0965524, k_P: 1.79649}
        objective: null
        modes: {nominal: -0.0554, common x0.6: 0.3853, common x1.4: 0.3342, CL_delta_e x0.6: -0.0554,
          CL_delta_e x1.4: 0.5403}
        stage: initial
      - gains: {k_I: 0.703234, k_P: 0.346337}
        objective: 21000002.542551365
        modes: {nominal: -0.0669, common x0.6: 0.3713, common x1.4: 0.3364, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3971, CM_alpha x0.6: -0.067, CM_alpha x1.4: -0.067, c_e x0.6: 0.1876,
          c_e x1.4: -0.074}
        stage: initial
      - gains: {k_I: 2.48152, k_P: 0.57538}
        objective: 20000001.09268162
        modes: {nominal: -0.0671, common x0.6: 0.4241, common x1.4: 0.3361, CL_delta_e x0.6: 0.038,
          CL_delta_e x1.4: 0.379, CM_alpha x0.6: -0.0672, CM_alpha x1.4: -0.0474,
          c_e x0.6: 0.3604, c_e x1.4: -0.0741}
        stage: initial
      - gains: {k_I: 0.301264, k_P: 1.51412}
        objective: null
        modes: {nominal: -0.0677, common x0.6: 0.3855, common x1.4: 0.3347, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5086}
        stage: initial
      - gains: {k_I: 1.5272, k_P: 2.79831}
        objective: null
        modes: {nominal: -0.0685, common x0.6: 0.4005, common x1.4: 0.3327, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.6389}
        stage: initial
      - gains: {k_I: 0.427919, k_P: 0.203631}
        objective: 19000004.080004964
        modes: {nominal: -0.0669, common x0.6: 0.3627, common x1.4: 0.3366, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3929, CM_alpha x0.6: -0.067, CM_alpha x1.4: -0.0669,
          c_e x0.6: 0.1595, c_e x1.4: -0.0739}
        stage: initial
      - gains: {k_I: 0.156422, k_P: 0.157813}
        objective: 18000004.721670818
        modes: {nominal: -0.0668, common x0.6: 0.3581, common x1.4: 0.3367, CL_delta_e x0.6: -0.0729,
          CL_delta_e x1.4: 0.3955, CM_alpha x0.6: -0.0669, CM_alpha x1.4: -0.0669,
          c_e x0.6: 0.1448, c_e x1.4: -0.0739}
        stage: initial
      - gains: {k_I: 0.129495, k_P: 0.534971}
        objective: 18000002.46387033
        modes: {nominal: -0.0671, common x0.6: 0.3676, common x1.4: 0.3361, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4222, CM_alpha x0.6: -0.0672, CM_alpha x1.4: -0.0671,
          c_e x0.6: 0.1708, c_e x1.4: -0.0741}
        stage: initial
      - gains: {k_I: 0.267589, k_P: 0.828123}
        objective: 18000001.83308503
        modes: {nominal: -0.0672, common x0.6: 0.3757, common x1.4: 0.3357, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4436, CM_alpha x0.6: -0.0673, CM_alpha x1.4: -0.0673,
          c_e x0.6: 0.1906, c_e x1.4: -0.0742}
        stage: initial
      - gains: {k_I: 1.31074, k_P: 1.01645}
        objective: 20000001.043730877
        modes: {nominal: -0.0673, common x0.6: 0.3969, common x1.4: 0.3354, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4432, CM_alpha x0.6: -0.0674, CM_alpha x1.4: -0.0674,
          c_e x0.6: 0.2528, c_e x1.4: -0.0743}
        stage: initial
      - gains: {k_I: 0.070531, k_P: 0.287991}
        objective: 18000003.416906577
        modes: {nominal: -0.0669, common x0.6: 0.3608, common x1.4: 0.3365, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4056, CM_alpha x0.6: -0.067, CM_alpha x1.4: -0.067, c_e x0.6: 0.1521,
          c_e x1.4: -0.0739}
        stage: initial
      - gains: {k_I: 0.219528, k_P: 2.32461}
        objective: null
        modes: {nominal: -0.0682, common x0.6: 0.3891, common x1.4: 0.3334, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5952}
        stage: initial
      - gains: {k_I: 1.50579, k_P: 2.24628}
        objective: null
        modes: {nominal: -0.0681, common x0.6: 0.4023, common x1.4: 0.3336, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5761}
        stage: initial
      - gains: {k_I: 0.563446, k_P: 0.378234}
        objective: 20000002.81881708
        modes: {nominal: -0.067, common x0.6: 0.3699, common x1.4: 0.3364, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4021, CM_alpha x0.6: -0.0671, CM_alpha x1.4: -0.067,
          c_e x0.6: 0.1818, c_e x1.4: -0.074}
        stage: initial
      - gains: {k_I: 0.0704427, k_P: 0.278229}
        objective: 18000003.47928853
        modes: {nominal: -0.0669, common x0.6: 0.3605, common x1.4: 0.3365, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.405, CM_alpha x0.6: -0.067, CM_alpha x1.4: -0.0669, c_e x0.6: 0.1514,
          c_e x1.4: -0.0739}
        stage: initial
      - gains: {k_I: 0.0927161, k_P: 0.204011}
        objective: 18000004.19635727
        modes: {nominal: -0.0669, common x0.6: 0.3587, common x1.4: 0.3366, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3997, CM_alpha x0.6: -0.067, CM_alpha x1.4: -0.0669,
          c_e x0.6: 0.1464, c_e x1.4: -0.0739}
        stage: initial
      - gains: {k_I: 1.13511, k_P: 0.449607}
        objective: 21000001.655835114
        modes: {nominal: -0.067, common x0.6: 0.3831, common x1.4: 0.3363, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.3961, CM_alpha x0.6: -0.0671, CM_alpha x1.4: -0.0671,
          c_e x0.6: 0.2289, c_e x1.4: -0.074}
        stage: initial
      - gains: {k_I: 0.0624488, k_P: 0.319032}
        objective: 18000003.200236976
        modes: {nominal: -0.0669, common x0.6: 0.3615, common x1.4: 0.3364, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4079, CM_alpha x0.6: -0.067, CM_alpha x1.4: -0.067, c_e x0.6: 0.154,
          c_e x1.4: -0.074}
        stage: initial
      - gains: {k_I: 1.93334, k_P: 0.184111}
        objective: null
        modes: {nominal: -0.0202}
        stage: initial
      - gains: {k_I: 0.167534, k_P: 0.837559}
        objective: 18000001.821553297
        modes: {nominal: -0.0672, common x0.6: 0.3744, common x1.4: 0.3357, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4462, CM_alpha x0.6: -0.0673, CM_alpha x1.4: -0.0673,
          c_e x0.6: 0.1863, c_e x1.4: -0.0742}
        stage: initial
      - gains: {k_I: 2.89245, k_P: 1.35495}
        objective: 18000000.6413881
        modes: {nominal: -0.0675, common x0.6: 0.4261, common x1.4: 0.3349, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4541, CM_alpha x0.6: -0.0676, CM_alpha x1.4: -0.0676,
          c_e x0.6: 0.3131, c_e x1.4: -0.0744}
        stage: initial
      - gains: {k_I: 2.89245, k_P: 2.07284}
        objective: null
        modes: {nominal: -0.068, common x0.6: 0.4175, common x1.4: 0.3338, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5429}
        stage: refine
      - gains: {k_I: 2.89245, k_P: 0.885696}
        objective: 20000000.715705376
        modes: {nominal: -0.0673, common x0.6: 0.4322, common x1.4: 0.3356, CL_delta_e x0.6: -0.0086,
          CL_delta_e x1.4: 0.4012, CM_alpha x0.6: -0.0673, CM_alpha x1.4: -0.0673,
          c_e x0.6: 0.358, c_e x1.4: -0.0742}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.35495}
        objective: 19000000.573928893
        modes: {nominal: -0.0675, common x0.6: 0.4277, common x1.4: 0.3349, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4524, CM_alpha x0.6: -0.0676, CM_alpha x1.4: -0.0676,
          c_e x0.6: 0.3166, c_e x1.4: -0.0744}
        stage: refine
      - gains: {k_I: 1.73379, k_P: 1.35495}
        objective: 18000000.84610744
        modes: {nominal: -0.0676, common x0.6: 0.4067, common x1.4: 0.3349, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4717, CM_alpha x0.6: -0.0676, CM_alpha x1.4: -0.0676,
          c_e x0.6: 0.2656, c_e x1.4: -0.0744}
        stage: refine
      - gains: {k_I: 2.89245, k_P: 1.67589}
        objective: 18000000.55489784
        modes: {nominal: -0.0677, common x0.6: 0.4221, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4931, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2858, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 2.89245, k_P: 1.09548}
        objective: 19000000.663604584
        modes: {nominal: -0.0674, common x0.6: 0.4294, common x1.4: 0.3353, CL_delta_e x0.6: -0.0522,
          CL_delta_e x1.4: 0.424, CM_alpha x0.6: -0.0675, CM_alpha x1.4: -0.0675,
          c_e x0.6: 0.3372, c_e x1.4: -0.0743}
        stage: refine
      - gains: {k_I: 2.2394, k_P: 1.35495}
        objective: 18000000.73030336
        modes: {nominal: -0.0676, common x0.6: 0.4155, common x1.4: 0.3349, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4641, CM_alpha x0.6: -0.0676, CM_alpha x1.4: -0.0676,
          c_e x0.6: 0.2882, c_e x1.4: -0.0744}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.67589}
        objective: 18000000.542659514
        modes: {nominal: -0.0677, common x0.6: 0.4234, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4918, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2884, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 2.2394, k_P: 1.67589}
        objective: null
        modes: {nominal: -0.0678, common x0.6: 0.4137, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5014}
        stage: refine
      - gains: {k_I: 2.32267, k_P: 1.67589}
        objective: null
        modes: {nominal: -0.0678, common x0.6: 0.4148, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5004}
        stage: refine
      - gains: {k_I: 3.0, k_P: 2.07284}
        objective: null
        modes: {nominal: -0.068, common x0.6: 0.4184, common x1.4: 0.3338, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5418}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.86382}
        objective: null
        modes: {nominal: -0.0679, common x0.6: 0.421, common x1.4: 0.3342, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5154}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.5069}
        objective: 18000000.57787509
        modes: {nominal: -0.0676, common x0.6: 0.4256, common x1.4: 0.3347, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4708, CM_alpha x0.6: -0.0677, CM_alpha x1.4: -0.0677,
          c_e x0.6: 0.3029, c_e x1.4: -0.0745}
        stage: refine
      - gains: {k_I: 2.6397, k_P: 1.67589}
        objective: 18000000.586549845
        modes: {nominal: -0.0678, common x0.6: 0.419, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4964, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2794, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.76736}
        objective: null
        modes: {nominal: -0.0678, common x0.6: 0.4222, common x1.4: 0.3343, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5032}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.58915}
        objective: 18000000.5596118
        modes: {nominal: -0.0677, common x0.6: 0.4245, common x1.4: 0.3346, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.481, CM_alpha x0.6: -0.0677, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2957, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 2.81409, k_P: 1.67589}
        objective: 18000000.564258702
        modes: {nominal: -0.0678, common x0.6: 0.4212, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4941, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2839, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.72102}
        objective: 18000000.53458052
        modes: {nominal: -0.0678, common x0.6: 0.4228, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4974, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0679,
          c_e x0.6: 0.2846, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.63194}
        objective: 18000000.550991993
        modes: {nominal: -0.0677, common x0.6: 0.4239, common x1.4: 0.3345, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.4863, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2921, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 2.90556, k_P: 1.67589}
        objective: 18000000.553369917
        modes: {nominal: -0.0677, common x0.6: 0.4223, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.493, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0678,
          c_e x0.6: 0.2862, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 2.9524, k_P: 1.72102}
        objective: 18000000.539860785
        modes: {nominal: -0.0678, common x0.6: 0.4222, common x1.4: 0.3344, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.498, CM_alpha x0.6: -0.0678, CM_alpha x1.4: -0.0679,
          c_e x0.6: 0.2836, c_e x1.4: -0.0746}
        stage: refine
      - gains: {k_I: 3.0, k_P: 1.74403}
        objective: null
        modes: {nominal: -0.0678, common x0.6: 0.4225, common x1.4: 0.3343, CL_delta_e x0.6: -0.0833,
          CL_delta_e x1.4: 0.5003}
        stage: refine
    pair: {objective: 18000006.234305147, departed: 18, velocity_mean: 0.5345805212855339,
      altitude_mean: 5.69972462579608}
