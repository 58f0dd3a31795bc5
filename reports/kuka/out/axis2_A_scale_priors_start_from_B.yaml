# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 6.658132780622702  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1502.4964397799367  # N m
    k_s: 499015.002937583  # N m/rad
    k_d: 2855.86172399806  # N m s/rad
    J_motor: 0.034283613689322916  # kg m^2
    b_motor: 0.023204692977261063  # N m s/rad
    tau_c_motor: 2.431145612377322  # N m
  uncertainty:  # 1-sigma
    J_load: 10.103790945897854
    g_load: 124.07771339399727
    k_s: 58317.29325397384
    k_d: 2730.689130426413
    J_motor: 0.0009558502936579834
    b_motor: 0.0012738190026430874
    tau_c_motor: 0.09262049315469689
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 123, initial_cost: 586236293.9017369, final_cost: 6468.514919443, measurement_residuals: 5002, residual_rms_sigma: 175.6408, loss: none, rk4_substeps: 1, step_stiffness: 24.313132753284478}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.8879, sigma_over_white: {J_load: 2.765, g_load: 6.718, k_s: 8.132, k_d: 3.406, J_motor: 6.597, b_motor: 4.031, tau_c_motor: 5.084, q_load_offset: 8.666, tau_load_bias: 7.243}}
    noise_sigma: {q_load: 0.0006622650700700418, q_motor: 0.06880433540844332, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3629, -0.5278, -0.3229, -0.1783, 0.4948, -0.3403, 0, -0.2481, -0.241]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3629, 0, 1, -0.6386, -0.02, 0.6323, 0.4596, -0.5327, 0, -0.6631, -0.711]
      - [-0.5278, 0, -0.6386, 1, 0.3928, 0.1019, -0.614, 0.8013, 0, 0.9397, 0.9016]
      - [-0.3229, 0, -0.02, 0.3928, 1, 0.426, -0.4874, 0.5379, 0, 0.3379, 0.3632]
      - [-0.1783, 0, 0.6323, 0.1019, 0.426, 1, -0.0824, 0.0826, 0, -0.0434, -0.1049]
      - [0.4948, 0, 0.4596, -0.614, -0.4874, -0.0824, 1, -0.6381, 0, -0.5414, -0.5934]
      - [-0.3403, 0, -0.5327, 0.8013, 0.5379, 0.0826, -0.6381, 1, 0, 0.7553, 0.8991]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.2481, 0, -0.6631, 0.9397, 0.3379, -0.0434, -0.5414, 0.7553, 0, 1, 0.9346]
      - [-0.241, 0, -0.711, 0.9016, 0.3632, -0.1049, -0.5934, 0.8991, 0, 0.9346, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.003610652774499571, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0004733317959413061, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2023.6933313218274, sigma: 22.251735856159286, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 58317.29325397384, posterior_sigma_log: 0.11686480949605475, posterior_over_prior_sigma: 0.07261218876055268}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2730.689130426413, posterior_sigma_log: 0.9561699389995635, posterior_over_prior_sigma: 0.4913741466756613}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0004733317959413061, posterior_over_prior_sigma: 0.04733317959413061}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.6958, rmse: 0.006632222067973068, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.1889, rmse: 1.76888781956255, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 24878
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 53, initial_cost: 586236293.9017369, final_cost: 55756414.61097563, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 46, initial_cost: 12918747581.325941, final_cost: 301259423.63621646, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 24, initial_cost: 7158.981957356573, final_cost: 6468.514919443, weights: residuals}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
