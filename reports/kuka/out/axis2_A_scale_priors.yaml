# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 21.047708883479515  # kg m^2
    b_load: 20.181063266057695  # N m s/rad
    g_load: 215.44036437266578  # N m
    k_s: 338090.4535080694  # N m/rad
    k_d: 77.1677061538764  # N m s/rad
    J_motor: 0.028841906965369514  # kg m^2
    b_motor: 0.031687989364813395  # N m s/rad
    tau_c_motor: 1.7008712622246938  # N m
  uncertainty:  # 1-sigma
    J_load: 8.027412620057794
    b_load: 67.050240922741
    g_load: 112.08913846817745
    k_s: 127349.40885689046
    k_d: 77.52692814352308
    J_motor: 0.000665208705195261
    b_motor: 0.0018590294571060257
    tau_c_motor: 0.12634205659733158
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [64.43935337266313, 59.260053143240306, -203.30760560798157, 1022190.5386114385, -138.07818287786068, -0.0007800892481118421, -0.0026203220672495822, 0.15433828835371402]
    - [59.260053143240306, 4495.734807797611, -407.8424560999546, 940807.559843284, -3561.500839146303, 0.0016341900467547116, -0.07131309124472789, 0.8443034100902641]
    - [-203.30760560798157, -407.8424560999546, 12563.974962538257, -3264046.7632465423, -353.437907559383, 0.048492747937814114, 0.03203904116620252, -2.3460552297798056]
    - [1022190.5386114385, 940807.559843284, -3264046.7632465423, 16217871936.199448, -2161865.853509929, -12.371044377335291, -41.91476319904223, 2476.5995192353316]
    - [-138.07818287786068, -3561.500839146303, -353.437907559383, -2161865.853509929, 6010.4245873709915, 0.0023725862170897987, 0.04228601749867357, 0.470675690718533]
    - [-0.0007800892481118421, 0.0016341900467547116, 0.048492747937814114, -12.371044377335291, 0.0023725862170897987, 4.425026214675557e-07, 6.997750759935779e-08, -9.048498228436527e-06]
    - [-0.0026203220672495822, -0.07131309124472789, 0.03203904116620252, -41.91476319904223, 0.04228601749867357, 6.997750759935779e-08, 3.4559905223879247e-06, -0.00018328938301818734]
    - [0.15433828835371402, 0.8443034100902641, -2.3460552297798056, 2476.5995192353316, 0.470675690718533, -9.048498228436527e-06, -0.00018328938301818734, 0.01596231526524334]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1838, initial_cost: 505595117.5189242, final_cost: 1631.1940261331888, measurement_residuals: 5002, residual_rms_sigma: 217.421, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 58, bandwidth_s: 0.232, score_rho: 0.8331, sigma_over_white: {J_load: 2.995, b_load: 0.678, g_load: 2.165, k_s: 2.995, k_d: 0.8, J_motor: 2.486, b_motor: 1.151, tau_c_motor: 2.144, q_load_offset: 2.994, tau_load_bias: 2.618}}
    noise_sigma: {q_load: 0.00445223165501332, q_motor: 0.1640606974518098, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.1101, -0.226, 0.9999, -0.2219, -0.1461, -0.1756, 0.1522, 0, 0.9995, 0.3425]
      - [0.1101, 1, -0.0543, 0.1102, -0.6851, 0.0366, -0.5721, 0.0997, 0, 0.1108, 0.0921]
      - [-0.226, -0.0543, 1, -0.2287, -0.0407, 0.6504, 0.1538, -0.1657, 0, -0.2394, -0.8566]
      - [0.9999, 0.1102, -0.2287, 1, -0.219, -0.146, -0.177, 0.1539, 0, 0.9996, 0.3458]
      - [-0.2219, -0.6851, -0.0407, -0.219, 1, 0.046, 0.2934, 0.0481, 0, -0.2163, 0.0513]
      - [-0.1461, 0.0366, 0.6504, -0.146, 0.046, 1, 0.0566, -0.1077, 0, -0.1465, -0.3432]
      - [-0.1756, -0.5721, 0.1538, -0.177, 0.2934, 0.0566, 1, -0.7804, 0, -0.1761, -0.1612]
      - [0.1522, 0.0997, -0.1657, 0.1539, 0.0481, -0.1077, -0.7804, 1, 0, 0.1534, 0.1686]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9995, 0.1108, -0.2394, 0.9996, -0.2163, -0.1465, -0.1761, 0.1534, 0, 1, 0.3659]
      - [0.3425, 0.0921, -0.8566, 0.3458, 0.0513, -0.3432, -0.1612, 0.1686, 0, 0.3659, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0051491391208292065, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.001926285769411538, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1750.5760779217205, sigma: 32.93417892436089, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 127349.40885689046, posterior_sigma_log: 0.3766725961514052, posterior_over_prior_sigma: 0.23403984288013244}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 77.52692814352308, posterior_sigma_log: 1.0046550818671527, posterior_over_prior_sigma: 0.5162905812248759}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.001926285769411538, posterior_over_prior_sigma: 0.1926285769411538}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 66.5085, rmse: 0.008444399423212333, white: false, lags_outside: 20}, q_motor: {fit_percent: 65.8262, rmse: 2.254652767634135, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 436665
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000, initial_cost: 505595117.5189242, final_cost: 80346885.72314896, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 574, initial_cost: 22871668968.40397, final_cost: 1262600349.3843422, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 264, initial_cost: 6200.354706261376, final_cost: 1631.1940261331888, weights: residuals}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
