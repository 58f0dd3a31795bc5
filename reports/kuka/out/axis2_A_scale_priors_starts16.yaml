# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3112.0085701899375  # kg m^2
    b_load: 1.0652878712628127e-21  # N m s/rad
    g_load: 2860.6953359612544  # N m
    k_s: 4315432.469689877  # N m/rad
    k_d: 98702.41068516027  # N m s/rad
    J_motor: 0.002082746595391388  # kg m^2
    b_motor: 0.051888119430338796  # N m s/rad
    tau_c_motor: 2.9074785225136106e-45  # N m
  uncertainty:  # 1-sigma
    J_load: 207.66999858246982
    b_load: 789.7305755689828
    g_load: 490.2330232922538
    k_s: 1190117.2295598025
    k_d: 68531.32970937599
    J_motor: 0.001608455545353581
    b_motor: 0.010245005947345582
    tau_c_motor: 0.5301549012385555
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [43126.828311243014, 6245.126057166557, 43184.61563020634, -128259039.82003938, -6496515.545725004, -0.14782128096022, 0.20261355111910137, -21.815841074049953]
    - [6245.126057166557, 623674.3819885168, 90132.72118199055, 347245061.9585771, -32809039.779264744, -0.7769917074398128, -6.4771735272727495, -40.655787387020155]
    - [43184.61563020634, 90132.72118199055, 240328.41712626346, 43796715.57648789, -9737927.504789215, -0.22665518961970513, -0.830024256895985, -3.4167533167053117]
    - [-128259039.82003938, 347245061.9585771, 43796715.57648789, 1416379020095.0996, -27027736164.421078, -671.1910018967085, -3215.1005016268336, -96758.59193759711]
    - [-6496515.545725004, -32809039.779264744, -9737927.504789215, -27027736164.421078, 4696543151.735201, 110.194473524995, 260.3624461419678, 14003.827621399427]
    - [-0.14782128096022, -0.7769917074398128, -0.22665518961970513, -671.1910018967085, 110.194473524995, 2.587129241378686e-06, 6.1914474301228715e-06, 0.0003292693257530286]
    - [0.20261355111910137, -6.4771735272727495, -0.830024256895985, -3215.1005016268336, 260.3624461419678, 6.1914474301228715e-06, 0.00010496014686114636, -0.0024158618386503315]
    - [-21.815841074049953, -40.655787387020155, -3.4167533167053117, -96758.59193759711, 14003.827621399427, 0.0003292693257530286, -0.0024158618386503315, 0.2810642193072625]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 633, initial_cost: 6788824003.787547, final_cost: 3819.4719794336074, measurement_residuals: 5002, residual_rms_sigma: 162.0791, loss: none, rk4_substeps: 1, step_stiffness: 0.9340704484033199}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 119, bandwidth_s: 0.476, score_rho: 0.9519, sigma_over_white: {J_load: 6.806, b_load: 2.91, g_load: 8.256, k_s: 4.583, k_d: 5.702, J_motor: 5.699, b_motor: 2.644, tau_c_motor: 9.418, q_load_offset: 4.086, tau_load_bias: 12.146}}
    noise_sigma: {q_load: 0.0007172652845633499, q_motor: 0.047187134658838045, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0381, 0.4242, -0.5189, -0.4565, -0.4425, 0.0952, -0.1982, 0, -0.6177, -0.1731]
      - [0.0381, 1, 0.2328, 0.3695, -0.6062, -0.6117, -0.8006, -0.0971, 0, 0.2926, -0.2618]
      - [0.4242, 0.2328, 1, 0.0751, -0.2899, -0.2874, -0.1653, -0.0131, 0, -0.0961, -0.8385]
      - [-0.5189, 0.3695, 0.0751, 1, -0.3314, -0.3506, -0.2637, -0.1534, 0, 0.9465, -0.2873]
      - [-0.4565, -0.6062, -0.2899, -0.3314, 1, 0.9997, 0.3708, 0.3854, 0, -0.2144, 0.3384]
      - [-0.4425, -0.6117, -0.2874, -0.3506, 0.9997, 1, 0.3757, 0.3861, 0, -0.233, 0.3392]
      - [0.0952, -0.8006, -0.1653, -0.2637, 0.3708, 0.3757, 1, -0.4448, 0, -0.2058, 0.2203]
      - [-0.1982, -0.0971, -0.0131, -0.1534, 0.3854, 0.3861, -0.4448, 1, 0, -0.1245, 0.0589]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.6177, 0.2926, -0.0961, 0.9465, -0.2144, -0.233, -0.2058, -0.1245, 0, 1, -0.2065]
      - [-0.1731, -0.2618, -0.8385, -0.2873, 0.3384, 0.3392, 0.2203, 0.0589, 0, -0.2065, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0005012171041073137, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00011502290434418901, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2235.96908340282, sigma: 154.77027815567317, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1190117.2295598025, posterior_sigma_log: 0.27578168304539097, posterior_over_prior_sigma: 0.1713527939877476}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 68531.32970937599, posterior_sigma_log: 0.6943227549727876, posterior_over_prior_sigma: 0.35681131285011414}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00011502290434418901, posterior_over_prior_sigma: 0.0115022904344189}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 184.04848442035788, degrees_of_freedom: 3.5214763222845886, threshold: 8.700978027577532}
      records:
        - {start: 1, outcome: plant, objective: 376199781.61755186, statistic: 122.40565652545162, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 343054013.9467708, statistic: 141.30443380658352, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 480742101.5492804, statistic: 171.9354942302583, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 387556499.2943832, statistic: 133.43777327536972, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 493182803.9552916, statistic: 171.58800307065184, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 78032234.11843093, statistic: 54.34663350596613, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 328996205.0801902, statistic: 138.29533624155238, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 263112138.08895114, statistic: 85.27598038936135, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 462915174.6059567, statistic: 163.89376928960397, in_set: false, same_as_best: false}
        - {start: 10, outcome: plant, objective: 132528370.64727513, statistic: 36.410459058604886, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 432376156.535564, statistic: 148.4792049666535, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 292521885.1443936, statistic: 95.27933236087009, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 68982692.04603675, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 62.1562, rmse: 0.009541761563466668, white: false, lags_outside: 20}, q_motor: {fit_percent: 61.4037, rmse: 2.546426265364821, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 160019
      non_finite_evaluations: 3
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 344}
        - {stage: 'full segments', termination: converged, iterations: 201}
        - {stage: 're-solve 1', termination: converged, iterations: 88}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
