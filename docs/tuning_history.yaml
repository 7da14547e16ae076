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
    history:
    - gains: {K_h: 1.17045, eta_h: 18.9289, mu_h: 0.324275}
      objective: 7000027.62456282
      modes: {'0.6': -0.0022, '1.0': -0.0827, '1.4': -0.0831}
      stage: initial
    - gains: {K_h: 3.145, eta_h: 26.5867, mu_h: 0.719466}
      objective: 7000001.459602408
      modes: {'0.6': -0.0832, '1.0': -0.0833, '1.4': 0.0706}
      stage: initial
    - gains: {K_h: 0.585265, eta_h: 64.3647, mu_h: 2.24179}
      objective: null
      modes: {'0.6': 0.166, '1.0': -0.0833, '1.4': 2.5727}
      stage: initial
    - gains: {K_h: 1.65702, eta_h: 51.308, mu_h: 1.57258}
      objective: null
      modes: {'0.6': 0.1114, '1.0': -0.0833, '1.4': 0.6391}
      stage: initial
    - gains: {K_h: 1.48801, eta_h: 104.196, mu_h: 2.67152}
      objective: null
      modes: {'0.6': 0.5942, '1.0': 1.7635, '1.4': 11.0849}
      stage: initial
    - gains: {K_h: 5.74487, eta_h: 7.20697, mu_h: 0.955439}
      objective: null
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 5.7175}
      stage: initial
    - gains: {K_h: 3.50661, eta_h: 3.07402, mu_h: 1.35871}
      objective: null
      modes: {'0.6': 0.123, '1.0': -0.0833, '1.4': 3.3134}
      stage: initial
    - gains: {K_h: 8.39645, eta_h: 8.69819, mu_h: 0.476276}
      objective: null
      modes: {'0.6': -0.0832, '1.0': -0.0832, '1.4': 7.2221}
      stage: initial
    - gains: {K_h: 0.692887, eta_h: 11.5578, mu_h: 0.396632}
      objective: 7000025.445356166
      modes: {'0.6': 0.0402, '1.0': -0.0829, '1.4': -0.0832}
      stage: initial
    - gains: {K_h: 9.0063, eta_h: 40.219, mu_h: 0.839238}
      objective: null
      modes: {'0.6': -0.0833, '1.0': 3.8986, '1.4': 13.6862}
      stage: initial
    - gains: {K_h: 5.052, eta_h: 14.039, mu_h: 0.546344}
      objective: 7000001.9240603605
      modes: {'0.6': -0.0832, '1.0': -0.0833, '1.4': 0.2526}
      stage: initial
    - gains: {K_h: 6.39538, eta_h: 16.9258, mu_h: 1.71322}
      objective: null
      modes: {'0.6': 0.5754, '1.0': 6.7078, '1.4': 17.0395}
      stage: initial
    - gains: {K_h: 2.11466, eta_h: 34.3753, mu_h: 0.361596}
      objective: 7000012.801678235
      modes: {'0.6': -0.0824, '1.0': -0.083, '1.4': -0.0832}
      stage: initial
    - gains: {K_h: 2.85531, eta_h: 70.0772, mu_h: 2.90551}
      objective: null
      modes: {'0.6': 0.971, '1.0': 8.224, '1.4': 18.8831}
      stage: initial
    - gains: {K_h: 3.9466, eta_h: 89.6326, mu_h: 0.648201}
      objective: 7000001.54591472
      modes: {'0.6': -0.0832, '1.0': -0.0833, '1.4': 0.1712}
      stage: initial
    - gains: {K_h: 0.832292, eta_h: 125.294, mu_h: 0.490153}
      objective: 7000013.2804767415
      modes: {'0.6': 0.0261, '1.0': -0.0831, '1.4': -0.0832}
      stage: initial
    - gains: {K_h: 6.92351, eta_h: 2.94588, mu_h: 0.866168}
      objective: null
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 8.1551}
      stage: initial
    - gains: {K_h: 0.822213, eta_h: 168.004, mu_h: 1.85719}
      objective: null
      modes: {'0.6': 0.0904, '1.0': -0.0833, '1.4': 0.6321}
      stage: initial
    - gains: {K_h: 2.45221, eta_h: 176.553, mu_h: 0.618328}
      objective: 7000002.847537446
      modes: {'0.6': -0.0832, '1.0': -0.0833, '1.4': -0.0833}
      stage: initial
    - gains: {K_h: 0.982144, eta_h: 4.69676, mu_h: 0.432538}
      objective: 7000015.941897348
      modes: {'0.6': 0.0155, '1.0': -0.0831, '1.4': -0.0832}
      stage: initial
    - gains: {K_h: 0.556994, eta_h: 3.67135, mu_h: 2.45453}
      objective: null
      modes: {'0.6': 0.243, '1.0': -0.0833, '1.4': 4.8782}
      stage: initial
    - gains: {K_h: 4.65542, eta_h: 5.85864, mu_h: 1.52473}
      objective: null
      modes: {'0.6': 0.3145, '1.0': 0.2518, '1.4': 9.2321}
      stage: initial
    - gains: {K_h: 1.3199, eta_h: 219.446, mu_h: 1.09088}
      objective: 7000001.061977993
      modes: {'0.6': -0.0302, '1.0': -0.0833, '1.4': -0.0355}
      stage: initial
    - gains: {K_h: 1.79127, eta_h: 22.9218, mu_h: 1.16319}
      objective: 7000000.768753303
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: initial
    - gains: {K_h: 1.79127, eta_h: 22.9218, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1153, '1.0': -0.0833, '1.4': 0.6577}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 22.9218, mu_h: 0.872271}
      objective: 7000001.489305721
      modes: {'0.6': -0.08, '1.0': -0.0833, '1.4': -0.0833}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 40.7613, mu_h: 1.16319}
      objective: 7000000.768753293
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 12.8899, mu_h: 1.16319}
      objective: 7000000.76875331
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 22.9218, mu_h: 1.16319}
      objective: 7000000.674993614
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 1.23177, eta_h: 22.9218, mu_h: 1.16319}
      objective: 7000000.956801242
      modes: {'0.6': -0.021, '1.0': -0.0833, '1.4': 0.0264}
      stage: refine
    - gains: {K_h: 3.78807, eta_h: 22.9218, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0067, '1.0': -0.0833, '1.4': 1.9067}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 22.9218, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1852, '1.0': -0.0833, '1.4': 2.3907}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 22.9218, mu_h: 0.872271}
      objective: 7000001.045278164
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1253}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 40.7613, mu_h: 1.16319}
      objective: 7000000.674993611
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 12.8899, mu_h: 1.16319}
      objective: 7000000.674993615
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 3.78807, eta_h: 40.7613, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0067, '1.0': -0.0833, '1.4': 1.9067}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 72.4851, mu_h: 1.16319}
      objective: 7000000.674993606
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 40.7613, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1852, '1.0': -0.0833, '1.4': 2.3907}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 40.7613, mu_h: 0.872271}
      objective: 7000001.045278155
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1253}
      stage: refine
    - gains: {K_h: 3.78807, eta_h: 72.4851, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0067, '1.0': -0.0833, '1.4': 1.9067}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 72.4851, mu_h: 1.16319}
      objective: 7000000.768753273
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 128.899, mu_h: 1.16319}
      objective: 7000000.674993599
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 72.4851, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1852, '1.0': -0.0833, '1.4': 2.3907}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 72.4851, mu_h: 0.872271}
      objective: 7000001.045278141
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1253}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 229.218, mu_h: 1.16319}
      objective: 7000000.674993585
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 3.78807, eta_h: 128.899, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0067, '1.0': -0.0833, '1.4': 1.9067}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 128.899, mu_h: 1.16319}
      objective: 7000000.76875324
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 128.899, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1852, '1.0': -0.0833, '1.4': 2.3907}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 128.899, mu_h: 0.872271}
      objective: 7000001.045278116
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1253}
      stage: refine
    - gains: {K_h: 3.78807, eta_h: 229.218, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0067, '1.0': -0.0833, '1.4': 1.9067}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 229.218, mu_h: 1.16319}
      objective: 7000000.768753179
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.674993582
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 229.218, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1852, '1.0': -0.0833, '1.4': 2.3907}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 229.218, mu_h: 0.872271}
      objective: 7000001.0452780705
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1253}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 140.585, mu_h: 1.16319}
      objective: 7000000.674993597
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 3.78807, eta_h: 250.0, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0067, '1.0': -0.0833, '1.4': 1.9067}
      stage: refine
    - gains: {K_h: 1.79127, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.768753167
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.2387}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.55114}
      objective: null
      modes: {'0.6': 0.1852, '1.0': -0.0833, '1.4': 2.3907}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 0.872271}
      objective: 7000001.045278061
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1253}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.34323}
      objective: null
      modes: {'0.6': 0.0703, '1.0': -0.0833, '1.4': 0.6682}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.00728}
      objective: 7000000.774330119
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.2988}
      stage: refine
    - gains: {K_h: 3.14126, eta_h: 250.0, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0172, '1.0': -0.0833, '1.4': 0.6071}
      stage: refine
    - gains: {K_h: 2.1601, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.71208591
      modes: {'0.6': -0.0226, '1.0': -0.0833, '1.4': 0.3566}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 187.474, mu_h: 1.16319}
      objective: 7000000.67499359
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.86053, eta_h: 250.0, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.0201, '1.0': -0.0833, '1.4': 0.5435}
      stage: refine
    - gains: {K_h: 2.37209, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.691384859
      modes: {'0.6': -0.0225, '1.0': -0.0833, '1.4': 0.418}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.24997}
      objective: null
      modes: {'0.6': 0.0214, '1.0': -0.0833, '1.4': 0.5736}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.08243}
      objective: 7000000.709481729
      modes: {'0.6': -0.0594, '1.0': -0.0833, '1.4': 0.3887}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 216.491, mu_h: 1.16319}
      objective: 7000000.674993587
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.72972, eta_h: 250.0, mu_h: 1.16319}
      objective: null
      modes: {'0.6': -0.021, '1.0': -0.0833, '1.4': 0.5119}
      stage: refine
    - gains: {K_h: 2.48577, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.6826850595
      modes: {'0.6': -0.0222, '1.0': -0.0833, '1.4': 0.449}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 232.643, mu_h: 1.16319}
      objective: 7000000.674993584
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.2058}
      objective: null
      modes: {'0.6': -0.0008, '1.0': -0.0833, '1.4': 0.5268}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.12209}
      objective: 7000000.689277252
      modes: {'0.6': -0.0412, '1.0': -0.0833, '1.4': 0.4343}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 241.165, mu_h: 1.16319}
      objective: 7000000.674993583
      modes: {'0.6': -0.0217, '1.0': -0.0833, '1.4': 0.4804}
      stage: refine
    - gains: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.671505596
      modes: {'0.6': -0.0214, '1.0': -0.0833, '1.4': 0.4961}
      stage: refine
    - gains: {K_h: 2.54463, eta_h: 250.0, mu_h: 1.16319}
      objective: 7000000.678717412
      modes: {'0.6': -0.022, '1.0': -0.0833, '1.4': 0.4647}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.18431}
      objective: null
      modes: {'0.6': -0.0115, '1.0': -0.0833, '1.4': 0.5035}
      stage: refine
    - gains: {K_h: 2.60489, eta_h: 250.0, mu_h: 1.14245}
      objective: 7000000.681485988
      modes: {'0.6': -0.0316, '1.0': -0.0833, '1.4': 0.4573}
      stage: refine
    - gains: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.18431}
      objective: null
      modes: {'0.6': -0.0108, '1.0': -0.0833, '1.4': 0.5191}
      stage: refine
    - gains: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.14245}
      objective: 7000000.677432714
      modes: {'0.6': -0.0316, '1.0': -0.0833, '1.4': 0.4732}
      stage: refine
    - gains: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.1737}
      objective: null
      modes: {'0.6': -0.0162, '1.0': -0.0833, '1.4': 0.5076}
      stage: refine
  velocity:
    gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 1.0}
    objective: 7000000.731988314
    departed: 7
    mean_cost: 0.7319883136078715
    flown: 48
    refused_by_margin: 22
    wall_s: 320.7
    partner: {K_h: 2.66657, eta_h: 250.0, mu_h: 1.16319}
    history:
    - gains: {K_V1: 0.262651, K_V2: 0.302435, eta_V: 0.0116838}
      objective: 7000002.170328218
      modes: {'0.6': -0.0349, '1.0': -0.0833, '1.4': 0.4363}
      stage: initial
    - gains: {K_V1: 0.806764, K_V2: 0.409078, eta_V: 0.0575146}
      objective: null
      modes: {'0.6': -0.0129, '1.0': -0.0833, '1.4': 0.5835}
      stage: initial
    - gains: {K_V1: 0.119574, K_V2: 0.897833, eta_V: 0.558405}
      objective: 7000003.000630485
      modes: {'0.6': -0.0388, '1.0': -0.0833, '1.4': 0.389}
      stage: initial
    - gains: {K_V1: 0.38975, K_V2: 0.73393, eta_V: 0.274777}
      objective: 7000002.317189081
      modes: {'0.6': -0.0268, '1.0': -0.0833, '1.4': 0.4662}
      stage: initial
    - gains: {K_V1: 0.344939, K_V2: 1.37783, eta_V: 0.793004}
      objective: 7000001.788523325
      modes: {'0.6': -0.0239, '1.0': -0.0833, '1.4': 0.4462}
      stage: initial
    - gains: {K_V1: 1.5989, K_V2: 0.128168, eta_V: 0.101429}
      objective: null
      modes: {'0.6': 0.0061, '1.0': -0.0717, '1.4': 0.7899}
      stage: initial
    - gains: {K_V1: 0.912874, K_V2: 0.0600868, eta_V: 0.205122}
      objective: null
      modes: {'0.6': -0.0128, '1.0': -0.0541, '1.4': 0.614}
      stage: initial
    - gains: {K_V1: 2.46005, K_V2: 0.151494, eta_V: 0.0252043}
      objective: null
      modes: {'0.6': 0.0194, '1.0': -0.0569, '1.4': 0.9873}
      stage: initial
    - gains: {K_V1: 0.144834, K_V2: 0.195051, eta_V: 0.0174797}
      objective: 7000002.172437956
      modes: {'0.6': -0.0403, '1.0': -0.0833, '1.4': 0.4059}
      stage: initial
    - gains: {K_V1: 2.66389, K_V2: 0.59106, eta_V: 0.0782577}
      objective: null
      modes: {'0.6': 0.0265, '1.0': -0.0833, '1.4': 1.0324}
      stage: initial
    - gains: {K_V1: 1.38181, K_V2: 0.231868, eta_V: 0.0331658}
      objective: null
      modes: {'0.6': 0.0024, '1.0': -0.0833, '1.4': 0.7356}
      stage: initial
    - gains: {K_V1: 1.80598, K_V2: 0.273806, eta_V: 0.326124}
      objective: null
      modes: {'0.6': 0.0121, '1.0': -0.0833, '1.4': 0.8404}
      stage: initial
    - gains: {K_V1: 0.514084, K_V2: 0.514056, eta_V: 0.014528}
      objective: null
      modes: {'0.6': -0.0232, '1.0': -0.0833, '1.4': 0.5028}
      stage: initial
    - gains: {K_V1: 0.722933, K_V2: 0.968342, eta_V: 0.937998}
      objective: null
      modes: {'0.6': -0.0101, '1.0': -0.0833, '1.4': 0.5567}
      stage: initial
    - gains: {K_V1: 1.04399, K_V2: 1.20521, eta_V: 0.046685}
      objective: null
      modes: {'0.6': 0.0056, '1.0': -0.0833, '1.4': 0.6442}
      stage: initial
    - gains: {K_V1: 0.178344, K_V2: 1.62327, eta_V: 0.0266944}
      objective: 7000001.724228936
      modes: {'0.6': -0.0318, '1.0': -0.0833, '1.4': 0.3954}
      stage: initial
    - gains: {K_V1: 1.97622, K_V2: 0.0578548, eta_V: 0.0833607}
      objective: null
      modes: {'0.6': 0.0122, '1.0': -0.0265, '1.4': 0.8798}
      stage: initial
    - gains: {K_V1: 0.175894, K_V2: 2.10692, eta_V: 0.383241}
      objective: 7000001.170667988
      modes: {'0.6': -0.0283, '1.0': -0.0833, '1.4': 0.3879}
      stage: initial
    - gains: {K_V1: 0.608216, K_V2: 2.20198, eta_V: 0.0424811}
      objective: null
      modes: {'0.6': 0.0026, '1.0': -0.0833, '1.4': 0.5143}
      stage: initial
    - gains: {K_V1: 0.215224, K_V2: 0.0875892, eta_V: 0.0207876}
      objective: 7000001.95281505
      modes: {'0.6': -0.0378, '1.0': -0.0833, '1.4': 0.4262}
      stage: initial
    - gains: {K_V1: 0.113038, K_V2: 0.070363, eta_V: 0.669412}
      objective: 7000002.004474166
      modes: {'0.6': -0.042, '1.0': -0.0833, '1.4': 0.3991}
      stage: initial
    - gains: {K_V1: 1.25933, K_V2: 0.106611, eta_V: 0.258311}
      objective: null
      modes: {'0.6': -0.0022, '1.0': -0.0748, '1.4': 0.7044}
      stage: initial
    - gains: {K_V1: 0.301044, K_V2: 2.6717, eta_V: 0.132226}
      objective: 7000000.912294234
      modes: {'0.6': -0.011, '1.0': -0.0833, '1.4': 0.4176}
      stage: initial
    - gains: {K_V1: 0.425793, K_V2: 0.358538, eta_V: 0.150335}
      objective: 7000001.920086421
      modes: {'0.6': -0.0279, '1.0': -0.0833, '1.4': 0.4802}
      stage: initial
    - gains: {K_V1: 0.301044, K_V2: 2.6717, eta_V: 0.235134}
      objective: 7000000.909705134
      modes: {'0.6': -0.011, '1.0': -0.0833, '1.4': 0.4176}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 2.6717, eta_V: 0.0743559}
      objective: 7000000.9137980165
      modes: {'0.6': -0.011, '1.0': -0.0833, '1.4': 0.4176}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 3.0, eta_V: 0.132226}
      objective: 7000000.869725778
      modes: {'0.6': -0.0043, '1.0': -0.0833, '1.4': 0.4134}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 1.60147, eta_V: 0.132226}
      objective: 7000001.633648608
      modes: {'0.6': -0.0244, '1.0': -0.0833, '1.4': 0.4309}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 2.6717, eta_V: 0.132226}
      objective: 7000000.85090458
      modes: {'0.6': 0.0023, '1.0': -0.0833, '1.4': 0.4658}
      stage: refine
    - gains: {K_V1: 0.196784, K_V2: 2.6717, eta_V: 0.132226}
      objective: 7000000.9677790385
      modes: {'0.6': -0.0205, '1.0': -0.0833, '1.4': 0.3861}
      stage: refine
    - gains: {K_V1: 0.704547, K_V2: 2.6717, eta_V: 0.132226}
      objective: null
      modes: {'0.6': 0.0193, '1.0': -0.0833, '1.4': 0.5392}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 2.6717, eta_V: 0.235134}
      objective: 7000000.849287252
      modes: {'0.6': 0.0023, '1.0': -0.0833, '1.4': 0.4658}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 2.6717, eta_V: 0.0743559}
      objective: 7000000.851835339
      modes: {'0.6': 0.0023, '1.0': -0.0833, '1.4': 0.4658}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.132226}
      objective: 7000000.77982297
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 1.60147, eta_V: 0.132226}
      objective: 7000001.4889374245
      modes: {'0.6': -0.0152, '1.0': -0.0833, '1.4': 0.4769}
      stage: refine
    - gains: {K_V1: 0.704547, K_V2: 3.0, eta_V: 0.132226}
      objective: null
      modes: {'0.6': 0.0291, '1.0': -0.0833, '1.4': 0.5369}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 1.79826, eta_V: 0.132226}
      objective: 7000001.298996782
      modes: {'0.6': -0.0128, '1.0': -0.0833, '1.4': 0.4748}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.235134}
      objective: 7000000.778114794
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.0743559}
      objective: 7000000.780806609
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.704547, K_V2: 3.0, eta_V: 0.235134}
      objective: null
      modes: {'0.6': 0.0291, '1.0': -0.0833, '1.4': 0.5369}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 3.0, eta_V: 0.235134}
      objective: 7000000.8660599645
      modes: {'0.6': -0.0043, '1.0': -0.0833, '1.4': 0.4134}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 1.79826, eta_V: 0.235134}
      objective: 7000001.293599435
      modes: {'0.6': -0.0128, '1.0': -0.0833, '1.4': 0.4748}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.418134}
      objective: 7000000.77519856
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 1.79826, eta_V: 0.418134}
      objective: 7000001.284583913
      modes: {'0.6': -0.0128, '1.0': -0.0833, '1.4': 0.4748}
      stage: refine
    - gains: {K_V1: 0.704547, K_V2: 3.0, eta_V: 0.418134}
      objective: null
      modes: {'0.6': 0.0291, '1.0': -0.0833, '1.4': 0.5369}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 3.0, eta_V: 0.418134}
      objective: 7000000.859948851
      modes: {'0.6': -0.0043, '1.0': -0.0833, '1.4': 0.4134}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.743559}
      objective: 7000000.770356139
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.704547, K_V2: 3.0, eta_V: 0.743559}
      objective: null
      modes: {'0.6': 0.0291, '1.0': -0.0833, '1.4': 0.5369}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 3.0, eta_V: 0.743559}
      objective: 7000000.85016337
      modes: {'0.6': -0.0043, '1.0': -0.0833, '1.4': 0.4134}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 1.79826, eta_V: 0.743559}
      objective: 7000001.270090967
      modes: {'0.6': -0.0128, '1.0': -0.0833, '1.4': 0.4748}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.766811866
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 1.79826, eta_V: 1.0}
      objective: 7000001.259799428
      modes: {'0.6': -0.0128, '1.0': -0.0833, '1.4': 0.4748}
      stage: refine
    - gains: {K_V1: 0.704547, K_V2: 3.0, eta_V: 1.0}
      objective: null
      modes: {'0.6': 0.0291, '1.0': -0.0833, '1.4': 0.5369}
      stage: refine
    - gains: {K_V1: 0.301044, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.843250579
      modes: {'0.6': -0.0043, '1.0': -0.0833, '1.4': 0.4134}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.562341}
      objective: 7000000.773001569
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 3.0, eta_V: 0.749894}
      objective: 7000000.770265848
      modes: {'0.6': 0.0108, '1.0': -0.0833, '1.4': 0.4624}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.731988314
      modes: {'0.6': 0.0196, '1.0': -0.0833, '1.4': 0.4958}
      stage: refine
    - gains: {K_V1: 0.372348, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.80394701
      modes: {'0.6': 0.0028, '1.0': -0.0833, '1.4': 0.4353}
      stage: refine
    - gains: {K_V1: 0.460542, K_V2: 2.32267, eta_V: 1.0}
      objective: 7000000.955249962
      modes: {'0.6': -0.0047, '1.0': -0.0833, '1.4': 0.4694}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 0.749894}
      objective: 7000000.734413994
      modes: {'0.6': 0.0196, '1.0': -0.0833, '1.4': 0.4958}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 2.32267, eta_V: 1.0}
      objective: null
      modes: {'0.6': 0.0026, '1.0': -0.0833, '1.4': 0.5018}
      stage: refine
    - gains: {K_V1: 0.633505, K_V2: 3.0, eta_V: 1.0}
      objective: null
      modes: {'0.6': 0.0243, '1.0': -0.0833, '1.4': 0.5153}
      stage: refine
    - gains: {K_V1: 0.512188, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.749132448
      modes: {'0.6': 0.0151, '1.0': -0.0833, '1.4': 0.4782}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 2.6397, eta_V: 1.0}
      objective: 7000000.817669632
      modes: {'0.6': 0.0096, '1.0': -0.0833, '1.4': 0.499}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 0.865964}
      objective: 7000000.73327346
      modes: {'0.6': 0.0196, '1.0': -0.0833, '1.4': 0.4958}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 2.81409, eta_V: 1.0}
      objective: 7000000.772627731
      modes: {'0.6': 0.0141, '1.0': -0.0833, '1.4': 0.4974}
      stage: refine
    - gains: {K_V1: 0.600717, K_V2: 3.0, eta_V: 1.0}
      objective: null
      modes: {'0.6': 0.0219, '1.0': -0.0833, '1.4': 0.5053}
      stage: refine
    - gains: {K_V1: 0.540144, K_V2: 3.0, eta_V: 1.0}
      objective: 7000000.74049882
      modes: {'0.6': 0.0173, '1.0': -0.0833, '1.4': 0.4868}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 0.930572}
      objective: 7000000.732649824
      modes: {'0.6': 0.0196, '1.0': -0.0833, '1.4': 0.4958}
      stage: refine
    - gains: {K_V1: 0.569626, K_V2: 3.0, eta_V: 0.964662}
      objective: 7000000.732323912
      modes: {'0.6': 0.0196, '1.0': -0.0833, '1.4': 0.4958}
      stage: refine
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
    history:
    - gains: {k1: 2.15524, k2: 1.21273, k3: 0.665134, k_i: 1.29622}
      objective: null
      modes: {'0.6': 0.0587, '1.0': 0.5498, '1.4': 0.9677}
      stage: initial
    - gains: {k1: 0.834208, k2: 0.522176, k3: 1.06136, k_i: 0.1077}
      objective: 7000008.403557429
      modes: {'0.6': 0.0377, '1.0': -0.0831, '1.4': 0.2752}
      stage: initial
    - gains: {k1: 0.496363, k2: 0.445312, k3: 0.911875, k_i: 0.197472}
      objective: 7000009.469576575
      modes: {'0.6': 0.1031, '1.0': -0.0833, '1.4': 0.1339}
      stage: initial
    - gains: {k1: 0.57258, k2: 1.03707, k3: 0.805241, k_i: 1.01828}
      objective: 7000003.255846291
      modes: {'0.6': 0.2735, '1.0': -0.0833, '1.4': 0.2555}
      stage: initial
    - gains: {k1: 0.396632, k2: 0.417237, k3: 1.45324, k_i: 0.15413}
      objective: 7000009.51534775
      modes: {'0.6': 0.0155, '1.0': -0.0832, '1.4': 0.0276}
      stage: initial
    - gains: {k1: 1.92229, k2: 0.325656, k3: 0.61158, k_i: 0.652159}
      objective: null
      modes: {'0.6': 0.1206, '1.0': 0.3469, '1.4': 0.7751}
      stage: initial
    - gains: {k1: 1.08211, k2: 0.733641, k3: 5.9423, k_i: 0.0808041}
      objective: null
      modes: {'0.6': -0.0787, '1.0': 0.3052, '1.4': 0.6055}
      stage: initial
    - gains: {k1: 0.403232, k2: 2.91079, k3: 0.553268, k_i: 2.41864}
      objective: null
      modes: {'0.6': 0.4376, '1.0': -0.0399, '1.4': 0.3228}
      stage: initial
    - gains: {k1: 1.52222, k2: 1.51927, k3: 1.23177, k_i: 0.273394}
      objective: null
      modes: {'0.6': -0.0832, '1.0': 0.1862, '1.4': 0.6074}
      stage: initial
    - gains: {k1: 2.84734, k2: 2.66911, k3: 3.66723, k_i: 1.08478}
      objective: null
      modes: {'0.6': 0.4506, '1.0': 1.4265, '1.4': 2.1594}
      stage: initial
    - gains: {k1: 1.00024, k2: 1.55663, k3: 2.16654, k_i: 0.513586}
      objective: 7000001.069955793
      modes: {'0.6': -0.0833, '1.0': -0.0601, '1.4': 0.2648}
      stage: initial
    - gains: {k1: 2.56696, k2: 0.399474, k3: 1.55191, k_i: 0.791181}
      objective: null
      modes: {'0.6': 0.1542, '1.0': 0.8838, '1.4': 1.3848}
      stage: initial
    - gains: {k1: 2.4313, k2: 0.818048, k3: 3.97044, k_i: 2.10277}
      objective: null
      modes: {'0.6': 0.2546, '1.0': 1.0512, '1.4': 1.5863}
      stage: initial
    - gains: {k1: 0.332663, k2: 1.7633, k3: 1.05463, k_i: 0.181286}
      objective: 7000004.65018511
      modes: {'0.6': -0.0832, '1.0': -0.0833, '1.4': 0.1682}
      stage: initial
    - gains: {k1: 1.65358, k2: 1.07138, k3: 3.03179, k_i: 2.66035}
      objective: null
      modes: {'0.6': 0.295, '1.0': 0.4359, '1.4': 0.8053}
      stage: initial
    - gains: {k1: 0.644306, k2: 0.586795, k3: 4.91107, k_i: 0.298726}
      objective: 7000001.780621211
      modes: {'0.6': -0.0833, '1.0': -0.0657, '1.4': 0.178}
      stage: initial
    - gains: {k1: 0.763699, k2: 0.59385, k3: 2.51624, k_i: 0.544939}
      objective: 7000001.989345121
      modes: {'0.6': 0.0069, '1.0': -0.0833, '1.4': 0.0583}
      stage: initial
    - gains: {k1: 1.1672, k2: 0.361596, k3: 6.37954, k_i: 0.0522806}
      objective: null
      modes: {'0.6': -0.0458, '1.0': 0.386, '1.4': 0.6908}
      stage: initial
    - gains: {k1: 0.69271, k2: 2.01016, k3: 4.34425, k_i: 0.0593273}
      objective: null
      modes: {'0.6': -0.0831, '1.0': -0.0437, '1.4': 0.2255}
      stage: initial
    - gains: {k1: 0.462765, k2: 1.31457, k3: 1.9089, k_i: 1.79455}
      objective: 6000008.620112779
      modes: {'0.6': 0.3733, '1.0': -0.0833, '1.4': 0.0871}
      stage: initial
    - gains: {k1: 1.31696, k2: 0.681532, k3: 7.32625, k_i: 0.449639}
      objective: null
      modes: {'0.6': -0.0169, '1.0': 0.5851, '1.4': 0.9255}
      stage: initial
    - gains: {k1: 0.872271, k2: 2.36181, k3: 2.70655, k_i: 0.0894379}
      objective: 7000001.932183449
      modes: {'0.6': -0.0832, '1.0': -0.0677, '1.4': 0.206}
      stage: initial
    - gains: {k1: 1.75727, k2: 0.913367, k3: 8.53356, k_i: 0.370757}
      objective: null
      modes: {'0.6': 0.2511, '1.0': 1.0092, '1.4': 1.4311}
      stage: initial
    - gains: {k1: 0.325953, k2: 2.11444, k3: 9.79896, k_i: 0.128619}
      objective: null
      modes: {'0.6': -0.0833, '1.0': 0.2074, '1.4': 0.4771}
      stage: initial
    - gains: {k1: 0.462765, k2: 1.31457, k3: 1.9089, k_i: 2.99381}
      objective: null
      modes: {'0.6': 0.5451, '1.0': 0.0123, '1.4': 0.0962}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 1.9089, k_i: 1.07569}
      objective: 7000001.838659505
      modes: {'0.6': 0.2118, '1.0': -0.0833, '1.4': 0.082}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.31457, k3: 1.9089, k_i: 1.79455}
      objective: 6000008.355509899
      modes: {'0.6': 0.3453, '1.0': -0.0833, '1.4': 0.1526}
      stage: refine
    - gains: {k1: 0.347025, k2: 1.31457, k3: 1.9089, k_i: 1.79455}
      objective: 7000001.224658645
      modes: {'0.6': 0.3947, '1.0': -0.0671, '1.4': 0.0378}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 2.77595, k_i: 1.79455}
      objective: 6000006.517737886
      modes: {'0.6': 0.3379, '1.0': -0.0833, '1.4': -0.0476}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 1.31266, k_i: 1.79455}
      objective: 7000001.355062866
      modes: {'0.6': 0.3938, '1.0': -0.0833, '1.4': 0.1735}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.75301, k3: 1.9089, k_i: 1.79455}
      objective: 6000007.140264991
      modes: {'0.6': 0.3495, '1.0': -0.0833, '1.4': 0.1108}
      stage: refine
    - gains: {k1: 0.462765, k2: 0.985788, k3: 1.9089, k_i: 1.79455}
      objective: 7000001.261722615
      modes: {'0.6': 0.3873, '1.0': -0.0833, '1.4': 0.0631}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.31457, k3: 2.77595, k_i: 1.79455}
      objective: 6000006.142667923
      modes: {'0.6': 0.3068, '1.0': -0.0833, '1.4': 0.0155}
      stage: refine
    - gains: {k1: 0.347025, k2: 1.31457, k3: 2.77595, k_i: 1.79455}
      objective: 6000006.858610541
      modes: {'0.6': 0.3619, '1.0': -0.0832, '1.4': -0.0833}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.75301, k3: 2.77595, k_i: 1.79455}
      objective: 6000005.560478341
      modes: {'0.6': 0.3096, '1.0': -0.0833, '1.4': -0.0275}
      stage: refine
    - gains: {k1: 0.462765, k2: 0.985788, k3: 2.77595, k_i: 1.79455}
      objective: 6000007.514298851
      modes: {'0.6': 0.3547, '1.0': -0.0833, '1.4': -0.068}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 4.03683, k_i: 1.79455}
      objective: 6000004.960067888
      modes: {'0.6': 0.2853, '1.0': -0.0833, '1.4': 0.0146}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 2.77595, k_i: 2.99381}
      objective: null
      modes: {'0.6': 0.5321, '1.0': -0.0084, '1.4': -0.0422}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 2.77595, k_i: 1.07569}
      objective: 7000001.439793283
      modes: {'0.6': 0.1502, '1.0': -0.0833, '1.4': -0.0507}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.31457, k3: 4.03683, k_i: 1.79455}
      objective: 5000006.089102758
      modes: {'0.6': 0.2481, '1.0': -0.0833, '1.4': 0.1221}
      stage: refine
    - gains: {k1: 0.347025, k2: 1.31457, k3: 4.03683, k_i: 1.79455}
      objective: 6000005.186491392
      modes: {'0.6': 0.3141, '1.0': -0.0833, '1.4': -0.0642}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 5.87042, k_i: 1.79455}
      objective: 6000003.791356245
      modes: {'0.6': 0.2188, '1.0': -0.0634, '1.4': 0.1953}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 4.03683, k_i: 2.99381}
      objective: null
      modes: {'0.6': 0.5052, '1.0': -0.0263, '1.4': 0.0265}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.31457, k3: 4.03683, k_i: 1.07569}
      objective: 7000001.167719455
      modes: {'0.6': 0.0658, '1.0': -0.0833, '1.4': 0.0075}
      stage: refine
    - gains: {k1: 0.462765, k2: 1.75301, k3: 4.03683, k_i: 1.79455}
      objective: 6000004.303427195
      modes: {'0.6': 0.2501, '1.0': -0.0833, '1.4': 0.035}
      stage: refine
    - gains: {k1: 0.462765, k2: 0.985788, k3: 4.03683, k_i: 1.79455}
      objective: 6000005.637555055
      modes: {'0.6': 0.3068, '1.0': -0.0833, '1.4': -0.0003}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.31457, k3: 5.87042, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.1708, '1.0': 0.032, '1.4': 0.3044}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.31457, k3: 4.03683, k_i: 2.99381}
      objective: 6000002.853541719
      modes: {'0.6': 0.4781, '1.0': -0.0833, '1.4': 0.134}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.31457, k3: 4.03683, k_i: 1.07569}
      objective: 7000001.013074877
      modes: {'0.6': 0.017, '1.0': -0.0833, '1.4': 0.1149}
      stage: refine
    - gains: {k1: 0.822926, k2: 1.31457, k3: 4.03683, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.2019, '1.0': -0.0032, '1.4': 0.2698}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.75301, k3: 4.03683, k_i: 1.79455}
      objective: 5000004.981000611
      modes: {'0.6': 0.2095, '1.0': -0.0833, '1.4': 0.1437}
      stage: refine
    - gains: {k1: 0.617108, k2: 0.985788, k3: 4.03683, k_i: 1.79455}
      objective: 6000005.325758082
      modes: {'0.6': 0.271, '1.0': -0.0833, '1.4': 0.1062}
      stage: refine
    - gains: {k1: 0.822926, k2: 1.75301, k3: 4.03683, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.1611, '1.0': 0.0108, '1.4': 0.2932}
      stage: refine
    - gains: {k1: 0.617108, k2: 2.33767, k3: 4.03683, k_i: 1.79455}
      objective: 5000004.2347428
      modes: {'0.6': 0.1489, '1.0': -0.0833, '1.4': 0.1732}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.75301, k3: 4.03683, k_i: 2.99381}
      objective: 6000002.510887433
      modes: {'0.6': 0.4636, '1.0': -0.0833, '1.4': 0.1556}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.75301, k3: 4.03683, k_i: 1.07569}
      objective: 7000001.007006187
      modes: {'0.6': -0.062, '1.0': -0.0833, '1.4': 0.1366}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.75301, k3: 5.87042, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.1212, '1.0': 0.0458, '1.4': 0.3271}
      stage: refine
    - gains: {k1: 0.617108, k2: 1.75301, k3: 2.77595, k_i: 1.79455}
      objective: 5000006.62467829
      modes: {'0.6': 0.2764, '1.0': -0.0833, '1.4': 0.0344}
      stage: refine
    - gains: {k1: 0.617108, k2: 2.33767, k3: 4.03683, k_i: 2.99381}
      objective: 6000002.208531106
      modes: {'0.6': 0.4355, '1.0': -0.0833, '1.4': 0.185}
      stage: refine
    - gains: {k1: 0.617108, k2: 2.33767, k3: 4.03683, k_i: 1.07569}
      objective: 5000007.49540065
      modes: {'0.6': -0.0833, '1.0': -0.0833, '1.4': 0.1661}
      stage: refine
    - gains: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 1.79455}
      objective: 5000003.5785660185
      modes: {'0.6': 0.0744, '1.0': -0.0798, '1.4': 0.2075}
      stage: refine
    - gains: {k1: 0.822926, k2: 2.33767, k3: 4.03683, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.094, '1.0': 0.0298, '1.4': 0.3251}
      stage: refine
    - gains: {k1: 0.462765, k2: 2.33767, k3: 4.03683, k_i: 1.79455}
      objective: 5000004.455714493
      modes: {'0.6': 0.1971, '1.0': -0.0833, '1.4': 0.0627}
      stage: refine
    - gains: {k1: 0.617108, k2: 2.33767, k3: 5.87042, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.0456, '1.0': 0.0645, '1.4': 0.3581}
      stage: refine
    - gains: {k1: 0.617108, k2: 2.33767, k3: 2.77595, k_i: 1.79455}
      objective: 6000004.42717399
      modes: {'0.6': 0.2283, '1.0': -0.0833, '1.4': 0.0475}
      stage: refine
    - gains: {k1: 0.822926, k2: 3.0, k3: 4.03683, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.0049, '1.0': 0.0518, '1.4': 0.3622}
      stage: refine
    - gains: {k1: 0.462765, k2: 3.0, k3: 4.03683, k_i: 1.79455}
      objective: 6000003.260107816
      modes: {'0.6': 0.1361, '1.0': -0.0833, '1.4': 0.0949}
      stage: refine
    - gains: {k1: 0.617108, k2: 2.24968, k3: 4.03683, k_i: 1.79455}
      objective: 6000003.576675514
      modes: {'0.6': 0.1585, '1.0': -0.0833, '1.4': 0.1687}
      stage: refine
    - gains: {k1: 0.617108, k2: 3.0, k3: 5.87042, k_i: 1.79455}
      objective: null
      modes: {'0.6': -0.0393, '1.0': 0.0861, '1.4': 0.3941}
      stage: refine
    - gains: {k1: 0.617108, k2: 3.0, k3: 2.77595, k_i: 1.79455}
      objective: 5000005.327097377
      modes: {'0.6': 0.1687, '1.0': -0.0833, '1.4': 0.0748}
      stage: refine
    - gains: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.99381}
      objective: 6000001.985315445
      modes: {'0.6': 0.3969, '1.0': -0.0741, '1.4': 0.2192}
      stage: refine
    - gains: {k1: 0.712625, k2: 3.0, k3: 4.03683, k_i: 1.79455}
      objective: null
      modes: {'0.6': 0.0394, '1.0': -0.019, '1.4': 0.2786}
      stage: refine
    - gains: {k1: 0.534393, k2: 3.0, k3: 4.03683, k_i: 1.79455}
      objective: 5000003.834935595
      modes: {'0.6': 0.107, '1.0': -0.0833, '1.4': 0.1468}
      stage: refine
    - gains: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.0395}
      objective: 5000003.123803988
      modes: {'0.6': 0.1587, '1.0': -0.0786, '1.4': 0.2099}
      stage: refine
  velocity:
    gains: {k_I: 0.0681001, k_P: 0.31592}
    objective: 4000002.871186727
    departed: 4
    mean_cost: 2.871186727192253
    flown: 47
    refused_by_margin: 1
    wall_s: 991.4
    partner: {k1: 0.617108, k2: 3.0, k3: 4.03683, k_i: 2.0395}
    history:
    - gains: {k_I: 0.642527, k_P: 0.151826}
      objective: 5000005.022969514
      modes: {'0.6': 0.1427, '1.0': -0.0581, '1.4': 0.2112}
      stage: initial
    - gains: {k_I: 0.866804, k_P: 0.249032}
      objective: 5000004.729752235
      modes: {'0.6': 0.1514, '1.0': -0.0779, '1.4': 0.2111}
      stage: initial
    - gains: {k_I: 2.17863, k_P: 2.89317}
      objective: 6000000.537247029
      modes: {'0.6': 0.1509, '1.0': -0.0795, '1.4': 0.2084}
      stage: initial
    - gains: {k_I: 0.0681001, k_P: 0.31592}
      objective: 4000002.871186727
      modes: {'0.6': 0.1335, '1.0': -0.0779, '1.4': 0.211}
      stage: initial
    - gains: {k_I: 0.997867, k_P: 0.739394}
      objective: 5000001.747756011
      modes: {'0.6': 0.1638, '1.0': -0.0782, '1.4': 0.2106}
      stage: initial
    - gains: {k_I: 2.87324, k_P: 1.04416}
      objective: 5000000.693203633
      modes: {'0.6': 0.2268, '1.0': -0.0783, '1.4': 0.2103}
      stage: initial
    - gains: {k_I: 0.0579485, k_P: 0.630466}
      objective: 5000001.654202496
      modes: {'0.6': 0.1386, '1.0': -0.0781, '1.4': 0.2107}
      stage: initial
    - gains: {k_I: 0.123205, k_P: 2.09843}
      objective: 5000000.69741798
      modes: {'0.6': 0.1399, '1.0': -0.0607, '1.4': 0.2092}
      stage: initial
    - gains: {k_I: 0.141128, k_P: 0.202674}
      objective: 5000003.188264972
      modes: {'0.6': 0.1325, '1.0': -0.0778, '1.4': 0.2111}
      stage: initial
    - gains: {k_I: 2.03767, k_P: 1.12064}
      objective: 5000000.855907451
      modes: {'0.6': 0.196, '1.0': -0.0784, '1.4': 0.2102}
      stage: initial
    - gains: {k_I: 0.18975, k_P: 2.46171}
      objective: 5000000.614332691
      modes: {'0.6': 0.1366, '1.0': -0.0792, '1.4': 0.2089}
      stage: initial
    - gains: {k_I: 0.0712638, k_P: 0.384205}
      objective: 6000002.049107506
      modes: {'0.6': 0.1349, '1.0': -0.078, '1.4': 0.211}
      stage: initial
    - gains: {k_I: 1.29465, k_P: 0.687025}
      objective: 5000001.632946605
      modes: {'0.6': 0.1727, '1.0': -0.0781, '1.4': 0.2106}
      stage: initial
    - gains: {k_I: 0.671188, k_P: 0.227935}
      objective: 5000004.318427477
      modes: {'0.6': 0.1455, '1.0': -0.0779, '1.4': 0.2111}
      stage: initial
    - gains: {k_I: 1.22279, k_P: 1.81546}
      objective: 5000000.765760193
      modes: {'0.6': 0.1631, '1.0': -0.0788, '1.4': 0.2095}
      stage: initial
    - gains: {k_I: 0.115553, k_P: 0.119574}
      objective: 4000003.976184829
      modes: {'0.6': 0.13, '1.0': -0.0561, '1.4': 0.2112}
      stage: initial
    - gains: {k_I: 1.69683, k_P: 0.285748}
      objective: 5000002.135866107
      modes: {'0.6': 0.1821, '1.0': -0.0779, '1.4': 0.2111}
      stage: initial
    - gains: {k_I: 0.287251, k_P: 1.69191}
      objective: 5000000.839016159
      modes: {'0.6': 0.1462, '1.0': -0.0788, '1.4': 0.2096}
      stage: initial
    - gains: {k_I: 0.0926221, k_P: 0.905869}
      objective: 5000001.311014965
      modes: {'0.6': 0.1422, '1.0': -0.0783, '1.4': 0.2104}
      stage: initial
    - gains: {k_I: 0.385928, k_P: 0.460542}
      objective: 5000002.1467365315
      modes: {'0.6': 0.1434, '1.0': -0.078, '1.4': 0.2109}
      stage: initial
    - gains: {k_I: 0.266739, k_P: 0.112886}
      objective: null
      modes: {'0.6': 0.133, '1.0': -0.0479, '1.4': 0.2112}
      stage: initial
    - gains: {k_I: 0.439198, k_P: 0.513035}
      objective: 5000002.089395286
      modes: {'0.6': 0.1456, '1.0': -0.078, '1.4': 0.2108}
      stage: initial
    - gains: {k_I: 0.213819, k_P: 0.153039}
      objective: 4000003.3445330006
      modes: {'0.6': 0.1329, '1.0': -0.0696, '1.4': 0.2112}
      stage: initial
    - gains: {k_I: 0.461708, k_P: 1.34146}
      objective: 5000001.029121235
      modes: {'0.6': 0.1514, '1.0': -0.0785, '1.4': 0.21}
      stage: initial
    - gains: {k_I: 0.0681001, k_P: 0.483301}
      objective: 6000001.897628909
      modes: {'0.6': 0.1366, '1.0': -0.078, '1.4': 0.2109}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.206508}
      objective: 5000003.203564608
      modes: {'0.6': 0.1311, '1.0': -0.0778, '1.4': 0.2111}
      stage: refine
    - gains: {k_I: 0.11361, k_P: 0.31592}
      objective: 5000002.882689829
      modes: {'0.6': 0.1344, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.05, k_P: 0.31592}
      objective: 5000002.839622093
      modes: {'0.6': 0.1331, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0879595, k_P: 0.31592}
      objective: 5000002.8848447325
      modes: {'0.6': 0.1339, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0527246, k_P: 0.31592}
      objective: 5000002.844308744
      modes: {'0.6': 0.1332, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.390748}
      objective: 6000002.035880964
      modes: {'0.6': 0.1349, '1.0': -0.078, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.255421}
      objective: 5000003.0210957145
      modes: {'0.6': 0.1322, '1.0': -0.0779, '1.4': 0.2111}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.351348}
      objective: 6000002.103517943
      modes: {'0.6': 0.1342, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.284065}
      objective: 4000002.966993381
      modes: {'0.6': 0.1328, '1.0': -0.0779, '1.4': 0.2111}
      stage: refine
    - gains: {k_I: 0.0773954, k_P: 0.31592}
      objective: 5000002.87995932
      modes: {'0.6': 0.1337, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0599212, k_P: 0.31592}
      objective: 5000002.856956216
      modes: {'0.6': 0.1333, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0725992, k_P: 0.31592}
      objective: 4000002.8726802566
      modes: {'0.6': 0.1336, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0638799, k_P: 0.31592}
      objective: 5000002.863239542
      modes: {'0.6': 0.1334, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.333163}
      objective: 6000002.137232888
      modes: {'0.6': 0.1338, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.299569}
      objective: 4000002.978723999
      modes: {'0.6': 0.1331, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0703137, k_P: 0.31592}
      objective: 4000002.9298400814
      modes: {'0.6': 0.1335, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0659563, k_P: 0.31592}
      objective: 5000002.866478366
      modes: {'0.6': 0.1334, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.324427}
      objective: 6000002.15409731
      modes: {'0.6': 0.1336, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.307636}
      objective: 4000002.914203795
      modes: {'0.6': 0.1333, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.320145}
      objective: 5000002.85032764
      modes: {'0.6': 0.1336, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0681001, k_P: 0.311751}
      objective: 4000002.8881199886
      modes: {'0.6': 0.1334, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0691981, k_P: 0.31592}
      objective: 4000002.8922142447
      modes: {'0.6': 0.1335, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
    - gains: {k_I: 0.0670197, k_P: 0.31592}
      objective: 5000002.867968825
      modes: {'0.6': 0.1335, '1.0': -0.0779, '1.4': 0.211}
      stage: refine
