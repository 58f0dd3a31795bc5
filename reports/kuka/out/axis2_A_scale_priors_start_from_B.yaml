# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 11.484936457697456  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1918.5076525607772  # N m
    k_s: 921586.6930696036  # N m/rad
    k_d: 771.3965584071473  # N m s/rad
    J_motor: 0.03890367996462519  # kg m^2
    b_motor: 0.023893249609159114  # N m s/rad
    tau_c_motor: 2.370067852070583  # N m
  uncertainty:  # 1-sigma
    J_load: 4.292602322077403
    g_load: 84.02972468583593
    k_s: 364465.62793128757
    k_d: 609.1334399725803
    J_motor: 0.0006167759387977182
    b_motor: 0.0016663613794264628
    tau_c_motor: 0.11157166626096522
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 261, initial_cost: 4250898566.9488516, final_cost: 6617.265127146894, measurement_residuals: 5002, residual_rms_sigma: 171.5304, loss: none, rk4_substeps: 1, step_stiffness: 24.313132753284478}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 234, bandwidth_s: 0.936, score_rho: 0.8214, sigma_over_white: {J_load: 4.409, g_load: 3.072, k_s: 12.449, k_d: 2.454, J_motor: 3.482, b_motor: 4.733, tau_c_motor: 5.355, q_load_offset: 13.205, tau_load_bias: 5.706}}
    noise_sigma: {q_load: 0.00045290389369053385, q_motor: 0.06698379238815133, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.4727, 0.9878, 0.6974, -0.2914, 0.138, -0.084, 0, 0.9938, 0.0489]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.4727, 0, 1, 0.4255, 0.1841, -0.2215, 0.4871, -0.6712, 0, 0.4465, -0.5364]
      - [0.9878, 0, 0.4255, 1, 0.7544, -0.2463, 0.0822, -0.0448, 0, 0.994, 0.071]
      - [0.6974, 0, 0.1841, 0.7544, 1, 0.0855, -0.0955, 0.1343, 0, 0.7112, 0.1945]
      - [-0.2914, 0, -0.2215, -0.2463, 0.0855, 1, -0.4911, 0.5452, 0, -0.2846, 0.5723]
      - [0.138, 0, 0.4871, 0.0822, -0.0955, -0.4911, 1, -0.6299, 0, 0.1061, -0.5936]
      - [-0.084, 0, -0.6712, -0.0448, 0.1343, 0.5452, -0.6299, 1, 0, -0.0653, 0.9371]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9938, 0, 0.4465, 0.994, 0.7112, -0.2846, 0.1061, -0.0653, 0, 1, 0.0673]
      - [0.0489, 0, -0.5364, 0.071, 0.1945, 0.5723, -0.5936, 0.9371, 0, 0.0673, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0019545721687809045, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.000801210057501087, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2053.3963099213515, sigma: 28.507071728708105, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 364465.62793128757, posterior_sigma_log: 0.39547622667741905, posterior_over_prior_sigma: 0.24572319542249638}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 609.1334399725803, posterior_sigma_log: 0.7896501913754668, posterior_over_prior_sigma: 0.4057999243998088}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.000801210057501087, posterior_over_prior_sigma: 0.0801210057501087}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.9581, rmse: 0.006566085322580265, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.3428, rmse: 1.7587370538014764, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 44340
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 87}
        - {stage: 'full segments', termination: converged, iterations: 134}
        - {stage: 're-solve 1', termination: converged, iterations: 40}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
