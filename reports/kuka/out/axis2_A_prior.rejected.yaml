# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3921.012212923173  # kg m^2
    b_load: 1.633848691532981e-22  # N m s/rad
    g_load: 0  # N m
    k_s: 3135218.583246338  # N m/rad
    k_d: 1264444.54353623  # N m s/rad
    J_motor: 0.053977274957455114  # kg m^2
    b_motor: 0.011683551511656655  # N m s/rad
    tau_c_motor: 2.985913344957647  # N m
  uncertainty:  # 1-sigma
    J_load: 705.9565541913998
    b_load: 3676.5110369156223
    k_s: 1112734.938277634
    k_d: 341973.0024836814
    J_motor: 0.02072781164968454
    b_motor: 0.05101139763130295
    tau_c_motor: 1.120059964794472
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: 0.0029794649738056913}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 59.63946512214391, b_load: 1.5368936396284756, g_load: 0, k_s: 1443487.6880867076, k_d: 116.89967192894815, J_motor: 0.025625261565870732, b_motor: 0.04013229076366928, tau_c_motor: 0.9730533670745304, tau_sensor_offset: 0, q_load_offset: -0.0006350797291038992}, sigma: {J_load: 15.524750596139633, b_load: 74.55930464950268, g_load: 0, k_s: 146523.28712932122, k_d: 2104.498513642569, J_motor: 0.0006347192569971444, b_motor: 0.001796015731675571, tau_c_motor: 0.11648799699427252, tau_sensor_offset: 0, q_load_offset: 1.279885497920448e-05}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 464, initial_cost: 14336454276.109531, final_cost: 4021.9283321306316, loss: none}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 297, bandwidth_s: 1.188, score_rho: 0.9777, sigma_over_white: {J_load: 1.621, b_load: 2.388, k_s: 2.887, k_d: 5.611, J_motor: 3.293, b_motor: 2.379, tau_c_motor: 4.514, q_load_offset: 3.431}}
    noise_sigma: {q_load: 0.0028773195008616483, q_motor: 0.1911858123010689, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, 0.1588, 0, -0.2127, 0.121, 0.1396, -0.235, 0.072, 0, -0.3623]
      - [0.1588, 1, 0, -0.1073, 0.6339, 0.5475, -0.9323, -0.0063, 0, -0.57]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0]
      - [-0.2127, -0.1073, 0, 1, 0.3951, 0.4186, 0.152, 0.1119, 0, 0.6961]
      - [0.121, 0.6339, 0, 0.3951, 1, 0.853, -0.6813, 0.2937, 0, -0.366]
      - [0.1396, 0.5475, 0, 0.4186, 0.853, 1, -0.5803, -0.024, 0, -0.2322]
      - [-0.235, -0.9323, 0, 0.152, -0.6813, -0.5803, 1, -0.0779, 0, 0.6792]
      - [0.072, -0.0063, 0, 0.1119, 0.2937, -0.024, -0.0779, 1, 0, -0.1353]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [-0.3623, -0.57, 0, 0.6961, -0.366, -0.2322, 0.6792, -0.1353, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.001994158350024581, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0008119733273585153, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 1112734.938277634, posterior_over_prior_sigma: 0.48379779925114524}
    not_identifiable: []
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: -599.4386, rmse: 1.270203062215397, white: false, lags_outside: 20}, q_motor: {fit_percent: -598.7222, rmse: 339.33184697464196, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 64807
      non_finite_evaluations: 10
      covariance: schur_complement
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 92}
        - {stage: 'full segments', termination: no_convergence, iterations: 200}
        - {stage: 're-solve 1', termination: converged, iterations: 172}
      equation_error_condition_number: 2.819530442386484
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
