# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2517.3586369790437  # kg m^2
    b_load: 2.19511245804722e-155  # N m s/rad
    g_load: 2739.932777503957  # N m
    k_s: 2679034.496707546  # N m/rad
    k_d: 166520.17273152302  # N m s/rad
    J_motor: 0.007535479799923372  # kg m^2
    b_motor: 0.020731831072279484  # N m s/rad
    tau_c_motor: 2.646167867170307  # N m
  uncertainty:  # 1-sigma
    J_load: 516.1547731773771
    g_load: 1286.4781037374519
    k_s: 4708583.416560603
    k_d: 367608.0681843937
    J_motor: 0.02178074509206391
    b_motor: 0.018218310262053405
    tau_c_motor: 0.8902097143234717
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 466, initial_cost: 44492696324.77577, final_cost: 4897.974708025472, measurement_residuals: 5002, residual_rms_sigma: 153.0127, loss: none, rk4_substeps: 1, step_stiffness: 131.29131868719693}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 144, bandwidth_s: 0.576, score_rho: 0.9663, sigma_over_white: {J_load: 20.098, g_load: 37.962, k_s: 48.886, k_d: 40.145, J_motor: 82.309, b_motor: 35.169, tau_c_motor: 26.326, q_load_offset: 26.899, tau_load_bias: 52.132}}
    noise_sigma: {q_load: 0.0005326549363550168, q_motor: 0.0475035495209009, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.2427, -0.6596, -0.78, -0.6469, -0.2017, 0.1857, 0, -0.6412, 0.1123]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.2427, 0, 1, -0.2256, -0.0473, 0.0822, -0.1152, 0.1523, 0, -0.3381, 0.1122]
      - [-0.6596, 0, -0.2256, 1, 0.4487, 0.1346, 0.4089, -0.4486, 0, 0.9742, -0.0715]
      - [-0.78, 0, -0.0473, 0.4487, 1, 0.623, 0.2017, -0.2409, 0, 0.4382, -0.3373]
      - [-0.6469, 0, 0.0822, 0.1346, 0.623, 1, -0.3581, 0.4887, 0, 0.182, 0.3493]
      - [-0.2017, 0, -0.1152, 0.4089, 0.2017, -0.3581, 1, -0.8267, 0, 0.3136, -0.4054]
      - [0.1857, 0, 0.1523, -0.4486, -0.2409, 0.4887, -0.8267, 1, 0, -0.3466, 0.5622]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.6412, 0, -0.3381, 0.9742, 0.4382, 0.182, 0.3136, -0.3466, 0, 1, -0.0266]
      - [0.1123, 0, 0.1122, -0.0715, -0.3373, 0.3493, -0.4054, 0.5622, 0, -0.0266, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.000752749215511905, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0007011270390322135, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2245.258492848236, sigma: 295.2705566354421, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 4708583.416560603, posterior_sigma_log: 1.7575672961088455, posterior_over_prior_sigma: 1.0920379609119035}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 367608.0681843937, posterior_sigma_log: 2.207588799328718, posterior_over_prior_sigma: 1.1344762246090565}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0007011270390322135, posterior_over_prior_sigma: 0.07011270390322134}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 15
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 168.7815521949103, degrees_of_freedom: 3.538536578865362, threshold: 8.72942546026308}
      records:
        - {start: 1, outcome: plant, objective: 129752354.74429917, statistic: 173.19276278154484, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 108115683.1940325, statistic: 141.66880103625377, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 346790360.8543335, statistic: 143.3552932816826, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 608187277.7985818, statistic: 256.2155677124516, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 329362173.7249616, statistic: 167.190315444106, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 409551624.9118506, statistic: 134.24111508699738, in_set: false, same_as_best: false}
        - {start: 10, outcome: plant, objective: 232420105.73535892, statistic: 123.95599774592033, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 286051464.31442326, statistic: 77.17830063839935, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 285445249.2131641, statistic: 96.96468645423683, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 75222731.23401254, statistic: 0, in_set: true, same_as_best: true}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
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
        J_load: [2268.161967922251, 2569.744750901506, 2499.688227176371, 2433.0912163144285, 2829.8184278232566]
        g_load: [2613.9809655554313, 2864.1470773162923, 1842.1561632014054, 2308.188681308032, 2825.2418998058865]
        k_s: [2745542.378181197, 2686999.7363006463, 2741042.9972956823, 4535580.953097245, 9663932.705699014]
        k_d: [138678.93559479917, 141100.0304388605, 54001.06505349941, 233758.03629443175, 47156.0260813018]
        J_motor: [0.007841661390393799, 0.007921339192645864, 0.0017897484591242374, 0.00866369691987607, 0.001290321719883557]
        b_motor: [0.022583513527049286, 0.0246804118382454, 0.017141391177262388, 0.014453950261374996, 0.012247316423876903]
        tau_c_motor: [2.5689736420412888, 2.6693176810164654, 2.795923094331793, 2.6950843528398076, 3.4225020546474605]
        q_load_offset: [-0.0007247309901897287, -0.0007033610187004369, -0.0007823171203757832, -0.0004701025360061991, -0.00028133104066436625]
        tau_load_bias: [-2257.5427210872335, -2240.4735347098, -2107.3879096220357, -2079.508296650658, -2332.7532578671367]
      intervals_95:
        J_load: [1684.2750775750474, 3762.505656912576]
        g_load: [218.43569417855224, 5261.429860829361]
        k_s: [85488.32746954873, 83955623.49849002]
        k_d: [2199.527166494204, 12606785.83512705]
        J_motor: [2.610542775941063e-05, 2.175158987562792]
        b_motor: [0.0037035804766035094, 0.11605224250552898]
        tau_c_motor: [1.3685335076944891, 5.116575035887115]
        q_load_offset: [-0.0021269582120150435, 0.0006214597809912333]
        tau_load_bias: [-2823.988783853703, -1666.5282018427692]
      in_p: []
      widened:
        J_load: {interval: [1684.2750775750474, 3762.505656912576], sigma_factor: 3.1664067251167354}
        g_load: {interval: [218.43569417855224, 5261.429860829361], sigma_factor: 7.2468538453399844}
        k_s: {interval: [85488.32746954873, 83955623.49849002], sigma_factor: 6.008473644712983}
        k_d: {interval: [2199.527166494204, 12606785.83512705], sigma_factor: 4.854892275875137}
        J_motor: {interval: [2.610542775941063e-05, 2.175158987562792], sigma_factor: 11.330501668974085}
        b_motor: {interval: [0.0037035804766035094, 0.11605224250552898], sigma_factor: 3.7459812548456624}
        tau_c_motor: {interval: [1.3685335076944891, 5.116575035887115], sigma_factor: 2.441751611875124}
        q_load_offset: {interval: [-0.0021269582120150435, 0.0006214597809912333], sigma_factor: 3.3746098630908246}
        tau_load_bias: {interval: [-2823.988783853703, -1666.5282018427692], sigma_factor: 9.93822956127755}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 72.8753, rmse: 0.006839090430529815, white: false, lags_outside: 20}, q_motor: {fit_percent: 72.5676, rmse: 1.8098776744359055, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 85446
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 166}
        - {stage: 'full segments', termination: converged, iterations: 113}
        - {stage: 're-solve 1', termination: converged, iterations: 187}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [8.55e+04, 8.4e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [2.2e+03, 1.26e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [2.61e-05, 2.18] spans more than a factor 100; the log''s blocks do not determine it'
