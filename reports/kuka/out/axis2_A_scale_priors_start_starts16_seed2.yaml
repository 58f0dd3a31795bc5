# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1445.4657054952352  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1853.497467661585  # N m
    k_s: 459125.06661910116  # N m/rad
    k_d: 302432.5356925118  # N m s/rad
    J_motor: 0.017903420118463957  # kg m^2
    b_motor: 0.020955849561272465  # N m s/rad
    tau_c_motor: 2.7821825424793993  # N m
  uncertainty:  # 1-sigma
    J_load: 35.9390159962637
    g_load: 89.61787374720659
    k_s: 169161.3845545078
    k_d: 35685.20435763171
    J_motor: 0.00042293676481230193
    b_motor: 0.001553485515444493
    tau_c_motor: 0.12341285645953347
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1075, initial_cost: 86007452493.67978, final_cost: 6386.251129624842, measurement_residuals: 5002, residual_rms_sigma: 159.8532, loss: none, rk4_substeps: 1, step_stiffness: 191.23194174842953}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 75, bandwidth_s: 0.3, score_rho: 0.9488, sigma_over_white: {J_load: 1.906, g_load: 3.956, k_s: 2.92, k_d: 3.044, J_motor: 1.639, b_motor: 4.358, tau_c_motor: 5.82, q_load_offset: 2.91, tau_load_bias: 5.414}}
    noise_sigma: {q_load: 0.00044710637799753834, q_motor: 0.06605804976583451, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.049, -0.0467, 0.0877, -0.4261, -0.1314, 0.1751, 0, -0.0417, 0.1755]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.049, 0, 1, 0.0436, 0.1201, 0.2688, 0.5645, -0.6214, 0, 0.0448, -0.63]
      - [-0.0467, 0, 0.0436, 1, -0.19, 0.0262, 0.077, -0.0941, 0, 0.9994, 0.0468]
      - [0.0877, 0, 0.1201, -0.19, 1, 0.1969, 0.0542, 0.0025, 0, -0.1803, -0.0069]
      - [-0.4261, 0, 0.2688, 0.0262, 0.1969, 1, 0.0033, 0.0001, 0, 0.0322, -0.0161]
      - [-0.1314, 0, 0.5645, 0.077, 0.0542, 0.0033, 1, -0.8288, 0, 0.0745, -0.8126]
      - [0.1751, 0, -0.6214, -0.0941, 0.0025, 0.0001, -0.8288, 1, 0, -0.0881, 0.9848]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.0417, 0, 0.0448, 0.9994, -0.1803, 0.0322, 0.0745, -0.0881, 0, 1, 0.053]
      - [0.1755, 0, -0.63, 0.0468, -0.0069, -0.0161, -0.8126, 0.9848, 0, 0.053, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0040142792257227165, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00144501408436159, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2070.834552140991, sigma: 18.817483941919757, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 169161.3845545078, posterior_sigma_log: 0.3684429295054092, posterior_over_prior_sigma: 0.2289264634931951}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 35685.20435763171, posterior_sigma_log: 0.1179939330135877, posterior_over_prior_sigma: 0.06063688658537012}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00144501408436159, posterior_over_prior_sigma: 0.144501408436159}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 2
      best: 4
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 23.50300812648216, degrees_of_freedom: 4.704988940161554, threshold: 10.610933993886173}
      records:
        - {start: 1, outcome: plant, objective: 327429661.4079295, statistic: 199.05060732418738, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 108407204.91675767, statistic: 400.56383955352214, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 82512823.16880648, statistic: 0, in_set: true, same_as_best: true}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 458772385.24180526, statistic: 654.4434452126495, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 281374143.86876386, statistic: 48.001837592578305, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 307003958.42537194, statistic: 60.42111572149163, in_set: false, same_as_best: false}
        - {start: 10, outcome: plant, objective: 380486349.91109926, statistic: 1139.1150422316532, in_set: false, same_as_best: false}
        - {start: 11, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 288986105.07512, statistic: 20.334451152056026, in_set: false, same_as_best: false}
        - {start: 13, outcome: plant, objective: 272484764.0933029, statistic: 1019.2521394073585, in_set: false, same_as_best: false}
        - {start: 14, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 306051655.33620155, statistic: 603.0904227866903, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 74.0821, rmse: 0.00653480759996101, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.6973, rmse: 1.7353482070634272, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 395010
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 36}
        - {stage: 're-solve 1', termination: converged, iterations: 39}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
