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
    J_load: 163.0096251006251
    g_load: 177.52229190667458
    k_s: 783657.1640293058
    k_d: 75719.09885850744
    J_motor: 0.0019223107439016013
    b_motor: 0.004863428037309817
    tau_c_motor: 0.36457832565526277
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 144, bandwidth_s: 0.576, score_rho: 0.9663, sigma_over_white: {J_load: 6.347, g_load: 5.238, k_s: 8.136, k_d: 8.269, J_motor: 7.264, b_motor: 9.388, tau_c_motor: 10.782, q_load_offset: 7.971, tau_load_bias: 5.246}}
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
    sensor_offsets_sigma: {q_load: 0.0002077653617683815, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2245.258492848236, sigma: 29.710579214823987, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 783657.1640293058, posterior_sigma_log: 0.2925147716434399, posterior_over_prior_sigma: 0.18174964649679654}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 75719.09885850744, posterior_sigma_log: 0.4547142704481081, posterior_over_prior_sigma: 0.23367690983515327}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0002077653617683815, posterior_over_prior_sigma: 0.02077653617683815}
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
        - {start: 3, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 329362173.7249616, statistic: 167.190315444106, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 413263660.82906157, statistic: 137.1678770000072, in_set: false, same_as_best: false}
        - {start: 10, outcome: plant, objective: 318499003.408373, statistic: 139.65225805555835, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 306773130.8438373, statistic: 90.72478963635479, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 285445249.2131641, statistic: 96.96468645423683, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 75222731.23401254, statistic: 0, in_set: true, same_as_best: true}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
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
