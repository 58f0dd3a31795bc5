# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 2802.1671111650944  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 23458.272654368186  # N m
    k_s: 1270313.9819093319  # N m/rad
    k_d: 1557452.5063381298  # N m s/rad
    J_motor: 0.16849240636023685  # kg m^2
    b_motor: 7.115383776704781e-22  # N m s/rad
    tau_c_motor: 2.417165287382909  # N m
  uncertainty:  # 1-sigma
    J_load: 290.53029699335514
    g_load: 1861.125599500278
    k_s: 1486474.4553525166
    k_d: 146446.05180598557
    J_motor: 0.01874694894182769
    b_motor: 0.01635018808984628
    tau_c_motor: 0.8487281856494068
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0.02800701048442441}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: 0.001582392948864213}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.02800701048442441, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 1154.5081805035713, b_load: 0, g_load: 11547.419989970716, k_s: -3778889.331639201, k_d: 299.1490907958567, J_motor: 0.029110888543016685, b_motor: 0, tau_c_motor: 2.6213376300522153, tau_sensor_offset: 0, q_load_offset: .nan}, sigma: {J_load: 56.99384175284938, b_load: 0, g_load: 194.7975589963358, k_s: 310937.08544296044, k_d: 6559.562012257623, J_motor: 0.0010282022338593847, b_motor: 0, tau_c_motor: 0.07963733417987146, tau_sensor_offset: 0, q_load_offset: .nan}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 336, initial_cost: 164401722321.55334, final_cost: 1327655208.152806, loss: none}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 143, bandwidth_s: 0.572, score_rho: 0.9738, sigma_over_white: {J_load: 3.648, g_load: 6.96, k_s: 2.735, k_d: 4.25, J_motor: 7.778, b_motor: 3.936, tau_c_motor: 4.011, q_load_offset: 2.805}}
    noise_sigma: {q_load: 0.00034908454719190886, q_motor: 0.08764392638937692, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, 0, 0.804, -0.3167, 0.9694, 0.484, -0.0752, 0.0143, 0, -0.3502]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.804, 0, 1, -0.6106, 0.9012, 0.7917, -0.0952, 0.0493, 0, -0.6448]
      - [-0.3167, 0, -0.6106, 1, -0.4316, -0.4905, 0.0743, 0.034, 0, 0.9987]
      - [0.9694, 0, 0.9012, -0.4316, 1, 0.6769, -0.0878, 0.0367, 0, -0.4654]
      - [0.484, 0, 0.7917, -0.4905, 0.6769, 1, -0.1468, 0.1298, 0, -0.5113]
      - [-0.0752, 0, -0.0952, 0.0743, -0.0878, -0.1468, 1, -0.6596, 0, 0.0686]
      - [0.0143, 0, 0.0493, 0.034, 0.0367, 0.1298, -0.6596, 1, 0, 0.0342]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [-0.3502, 0, -0.6448, 0.9987, -0.4654, -0.5113, 0.0686, 0.0342, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.00039631980611818437, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0025920004125184657, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 1486474.4553525166, posterior_over_prior_sigma: 0.6462932414576159}
    not_identifiable: []
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: -1.483413904200694e+21, rmse: 1.7820169708030991e+18, white: false, lags_outside: 20}, q_motor: {fit_percent: -3.876194512024238e+20, rmse: 1.1744942895733788e+20, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 81796
      non_finite_evaluations: 8
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: converged, iterations: 136}
      equation_error_condition_number: 111.4611245868444
    warnings:
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
