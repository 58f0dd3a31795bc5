# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 24.135458239794115  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 781.327286431753  # N m
    k_s: 338122.6242328798  # N m/rad
    k_d: 213.09307501298832  # N m s/rad
    J_motor: 0.03400452601166811  # kg m^2
    b_motor: 0.031910817560105  # N m s/rad
    tau_c_motor: 1.7032403795355573  # N m
  uncertainty:  # 1-sigma
    J_load: 13.43568626765596
    g_load: 232.97612657766183
    k_s: 183224.1978587896
    k_d: 159.83656606439104
    J_motor: 0.0007893397780670049
    b_motor: 0.002507620396199298
    tau_c_motor: 0.23168556555357703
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 377, initial_cost: 4193163814.2616067, final_cost: 6738.532961277999, measurement_residuals: 5002, residual_rms_sigma: 191.7321, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 243, bandwidth_s: 0.972, score_rho: 0.9478, sigma_over_white: {J_load: 11.011, g_load: 7.449, k_s: 11.019, k_d: 4.898, J_motor: 4.958, b_motor: 5.555, tau_c_motor: 7.221, q_load_offset: 10.962, tau_load_bias: 10.367}}
    noise_sigma: {q_load: 0.0004985324049409116, q_motor: 0.07576781117237656, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.7742, 0.9995, 0.9241, 0.2862, -0.1545, 0.1591, 0, 0.9967, -0.6217]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.7742, 0, 1, 0.7758, 0.643, 0.5245, -0.097, 0.0919, 0, 0.7423, -0.9348]
      - [0.9995, 0, 0.7758, 1, 0.9146, 0.2819, -0.149, 0.158, 0, 0.9979, -0.6195]
      - [0.9241, 0, 0.643, 0.9146, 1, 0.3718, -0.261, 0.2107, 0, 0.9052, -0.5175]
      - [0.2862, 0, 0.5245, 0.2819, 0.3718, 1, -0.1779, 0.1341, 0, 0.2469, -0.3793]
      - [-0.1545, 0, -0.097, -0.149, -0.261, -0.1779, 1, -0.8513, 0, -0.134, 0.0922]
      - [0.1591, 0, 0.0919, 0.158, 0.2107, 0.1341, -0.8513, 1, 0, 0.1476, -0.0547]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9967, 0, 0.7423, 0.9979, 0.9052, 0.2469, -0.134, 0.1476, 0, 1, -0.5756]
      - [-0.6217, 0, -0.9348, -0.6195, -0.5175, -0.3793, 0.0922, -0.0547, 0, -0.5756, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004869163315590945, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0025741014879711046, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1754.555092209287, sigma: 73.93928816172156, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 183224.1978587896, posterior_sigma_log: 0.5418868325492325, posterior_over_prior_sigma: 0.33669321964069276}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 159.83656606439104, posterior_sigma_log: 0.7500786501609626, posterior_over_prior_sigma: 0.38546417496465885}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0025741014879711046, posterior_over_prior_sigma: 0.25741014879711044}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 69.6709, rmse: 0.007647043295472513, white: false, lags_outside: 20}, q_motor: {fit_percent: 68.8253, rmse: 2.0567832263475205, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 104488
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 262}
        - {stage: 'full segments', termination: converged, iterations: 90}
        - {stage: 're-solve 1', termination: converged, iterations: 25}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
