# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2199.582355837974  # kg m^2
    b_load: 220.24225446449552  # N m s/rad
    g_load: 2355.694293185204  # N m
    k_s: 443867.2862943478  # N m/rad
    k_d: 1995.0447237849346  # N m s/rad
    J_motor: 0.03378374849077974  # kg m^2
    b_motor: 0.039442556352694426  # N m s/rad
    tau_c_motor: 1.2835611842649441  # N m
  uncertainty:  # 1-sigma
    J_load: 4618.672395736672
    b_load: 563.6980820927029
    g_load: 4277.371058706596
    k_s: 1504856.8657694513
    k_d: 26989.21376917618
    J_motor: 0.04507725674252243
    b_motor: 0.020970887631850878
    tau_c_motor: 1.0915400389684395
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [21332134.699139934, -470420.9808299326, 13660252.251454404, 5514754943.662402, 55209595.0646957, -170.15525259829624, -10.848076770670524, 211.47832282528609]
    - [-470420.9808299326, 317755.52775499155, -1134676.3600918099, 80187233.81881058, -8017005.900532119, 1.3798959044317938, -9.015200053385804, 92.89513162720903]
    - [13660252.251454404, -1134676.3600918099, 18295903.17386078, 4120226752.7575912, 76382857.88118808, -39.574252062220914, 23.500496427289537, -68.45737105132898]
    - [5514754943.662402, 80187233.81881058, 4120226752.7575912, 2264594186453.456, 16699359825.713518, -34787.61663666201, -13143.06701124708, 659679.7032327158]
    - [55209595.0646957, -8017005.900532119, 76382857.88118808, 16699359825.713518, 728417659.8782891, -268.16687937017014, 255.21353348207825, -6324.849102671832]
    - [-170.15525259829624, 1.3798959044317938, -39.574252062220914, -34787.61663666201, -268.16687937017014, 0.002031959075431284, 0.00018325535185779017, 0.0021897624925998824]
    - [-10.848076770670524, -9.015200053385804, 23.500496427289537, -13143.06701124708, 255.21353348207825, 0.00018325535185779017, 0.00043977812806771604, -0.015450750757187473]
    - [211.47832282528609, 92.89513162720903, -68.45737105132898, 659679.7032327158, -6324.849102671832, 0.0021897624925998824, -0.015450750757187473, 1.1914596566712228]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.6765625156556133, b_load: 0.2235162609319683, g_load: -7.2780523885575, k_s: 18070.72905568065, k_d: -2.0461023188172067, J_motor: 0.040921996786258644, b_motor: 0.0340916375703502, tau_c_motor: 1.7145277801043086, tau_sensor_offset: 0, q_load_offset: -0.10728917852229834, tau_load_bias: -1938.2288741342231}, sigma: {J_load: 0.6548382357408009, b_load: 2.9882177512342083, g_load: 5.121398928353395, k_s: 8387.34477136905, k_d: 103.78259764736787, J_motor: 0.00021314234504044724, b_motor: 0.0004503939202071418, tau_c_motor: 0.022005281028375387, tau_sensor_offset: 0, q_load_offset: 0.00024323902761011436, tau_load_bias: 4.413349561182997}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 5037, initial_cost: 25100199314.78728, final_cost: 35974492.78252478, measurement_residuals: 5002, residual_rms_sigma: 74.3448, loss: none, rk4_substeps: 1, step_stiffness: 40.28236487258707}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9841, sigma_over_white: {J_load: 82.077, b_load: 11.664, g_load: 48.313, k_s: 243.551, k_d: 151.384, J_motor: 144.838, b_motor: 34.096, tau_c_motor: 41.455, q_load_offset: 84.618, tau_load_bias: 25.866}}
    noise_sigma: {q_load: 0.0007086591313167046, q_motor: 0.017175081503824206, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.1807, 0.6915, 0.7934, 0.4429, -0.8173, -0.112, 0.0419, 0, 0.7639, -0.3302]
      - [-0.1807, 1, -0.4706, 0.0945, -0.527, 0.0543, -0.7626, 0.151, 0, 0.0804, -0.1972]
      - [0.6915, -0.4706, 1, 0.6401, 0.6617, -0.2052, 0.262, -0.0147, 0, 0.6709, 0.1254]
      - [0.7934, 0.0945, 0.6401, 1, 0.4112, -0.5128, -0.4165, 0.4016, 0, 0.9914, -0.0756]
      - [0.4429, -0.527, 0.6617, 0.4112, 1, -0.2204, 0.4509, -0.2147, 0, 0.4663, 0.1924]
      - [-0.8173, 0.0543, -0.2052, -0.5128, -0.2204, 1, 0.1939, 0.0445, 0, -0.4537, 0.4407]
      - [-0.112, -0.7626, 0.262, -0.4165, 0.4509, 0.1939, 1, -0.675, 0, -0.3471, 0.2965]
      - [0.0419, 0.151, -0.0147, 0.4016, -0.2147, 0.0445, -0.675, 1, 0, 0.3398, -0.1127]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.7639, 0.0804, 0.6709, 0.9914, 0.4663, -0.4537, -0.3471, 0.3398, 0, 1, 0.0016]
      - [-0.3302, -0.1972, 0.1254, -0.0756, 0.1924, 0.4407, 0.2965, -0.1127, 0, 0.0016, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004370374397247698, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.005257548023539218, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1870.6146689744844, sigma: 197.10154126642087, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1504856.8657694513, posterior_sigma_log: 3.39033065115665, posterior_over_prior_sigma: 2.1065308732718635}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 26989.21376917618, posterior_sigma_log: 13.528124681823229, posterior_over_prior_sigma: 6.952080849360269}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.005257548023539218, posterior_over_prior_sigma: 0.5257548023539218}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 3
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 207.51537111826758, degrees_of_freedom: 3.817338686724194, threshold: 9.190032185304354}
      records:
        - {start: 1, outcome: plant, objective: 162164339.60742217, statistic: 233.53521049238122, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 605677134.2110069, statistic: 1045.1955535020732, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 35974492.78252755, statistic: 0, in_set: true, same_as_best: true}
        - {start: 4, outcome: plant, objective: 155726245.34768516, statistic: 221.7192407283761, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 162728521.41801935, statistic: 234.6435440902161, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 216163938.89320174, statistic: 332.54645975131183, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 57607884.946518704, statistic: 40.701660803316, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 64649755.91123386, statistic: 53.10818513065479, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 167983599.0675999, statistic: 244.16685112151566, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 171363476.71566626, statistic: 250.49597409740446, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 88919792.61533888, statistic: 85.85063537906073, in_set: false, same_as_best: false}
      widened: {}
    jackknife:
      blocks: 5
      t_quantile: 2.776445105197695
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [1136.6497622677955, 705.2648964914373, 865.9011155879722, 1754.2419284856132, 3001.9101363812897]
        b_load: [3.881931245021416e-13, 157.67227329628216, 7.084371860954199e-67, 0, 2.3022678042856785e-125]
        g_load: [466.4869312285218, 1174.4485051238914, 240.52807913289817, 1074.360113435827, 1792.667170502054]
        k_s: [585963.5278824205, 445483.44107631315, 443006.2244384405, 442252.4399276937, 6354584.6882767305]
        k_d: [424044.42721826193, 97141.05766326397, 112899.75197629225, 519676.02291448694, 240308.60123866668]
        J_motor: [0.028814030337397087, 0.04345399143533344, 0.03844125079982391, 0.025968417564181587, 0.012849595391770729]
        b_motor: [0.037040361159643945, 0.033394437959385286, 0.029258046325595945, 0.031292531535771724, 0.04107592515543845]
        tau_c_motor: [1.5273461614246384, 2.179673169726794, 1.48489620767256, 1.7977030679937396, 1.1948037795466229]
        q_load_offset: [-0.0033833072044923656, -0.0044424832632811075, -0.004415124449272961, -0.004274947408180949, -0.00034191431258202967]
        tau_load_bias: [-1886.4084500396395, -1911.2688900235776, -1849.4022989247787, -1877.294999197103, -1722.9539726814053]
      intervals_95:
        J_load: [35.88876377492767, 134809.95250925102]
        b_load: [0, 1325.0904953661932]
        g_load: [-6027.952981879724, 10739.341568250133]
        k_s: [577.2253909077926, 341319302.5560801]
        k_d: [6.089483138428388e-09, 653619257894740.6]
        J_motor: [0.0024713758349736346, 0.46182439997048763]
        b_motor: [0.013911962780072729, 0.11182571979446759]
        tau_c_motor: [0.24240509375584018, 6.796595270440486]
        q_load_offset: [-0.014675168523384565, 0.005934419728889169]
        tau_load_bias: [-2256.9336898566694, -1484.2956480922996]
      in_p: ['b_load']
      widened:
        J_load: {interval: [35.88876377492767, 134809.95250925102], sigma_factor: 9.239018664723316}
        b_load: {interval: [0, 21721.09763318183], sigma_factor: 1.0926102066867451}
        g_load: {interval: [-6027.952981879724, 10739.341568250133], sigma_factor: 8.083943956441022}
        k_s: {interval: [577.2253909077926, 341319302.5560801], sigma_factor: 17.90562468422946}
        k_d: {interval: [6.089483138428388e-09, 653619257894740.6], sigma_factor: 56.94699901216102}
        J_motor: {interval: [0.0024713758349736346, 0.46182439997048763], sigma_factor: 11.33793655115004}
        b_motor: {interval: [0.013911962780072729, 0.11182571979446759], sigma_factor: 4.7372319786883645}
        tau_c_motor: {interval: [0.24240509375584018, 6.796595270440486], sigma_factor: 4.992290310893604}
        q_load_offset: {interval: [-0.014675168523384565, 0.005934419728889169], sigma_factor: 5.516165696271102}
        tau_load_bias: {interval: [-2256.9336898566694, -1484.2956480922996], sigma_factor: 3.852578465536963}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 68.8646, rmse: 0.0048969616692172814, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.362, rmse: 1.2328464252673552, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 2077275
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 5000}
        - {stage: 'full segments', termination: converged, iterations: 37}
      equation_error_condition_number: 19.759208331162863
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [35.9, 1.35e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 1.33e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on the sign of g_load: its jackknife interval [-6.03e+03, 1.07e+04] holds 0; the log''s blocks do not determine whether the link''s gravity pulls it towards q = 0 or away'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [577, 3.41e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [6.09e-09, 6.54e+14] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [0.00247, 0.462] spans more than a factor 100; the log''s blocks do not determine it'
