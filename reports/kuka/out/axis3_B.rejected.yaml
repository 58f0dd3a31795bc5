# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the output-error fit''s residual RMS is 349.9615 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 1.06e-06, q_motor 0.000247), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (1 of the solves stopped short: ''full segments'' no_convergence after 1000 iterations; give initial values or priors, or more max_iterations); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 686.7389131193122  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1.798360323784052e-251  # N m
    k_s: 411555.96784589795  # N m/rad
    k_d: 9575.313771527373  # N m s/rad
    J_motor: 0.0557894414116027  # kg m^2
    b_motor: 0.01300445891494881  # N m s/rad
    tau_c_motor: 2.555383509952203  # N m
  uncertainty:  # 1-sigma
    J_load: 363.95162691271906
    k_s: 225045.69317764728
    k_d: 7105.074979944175
    J_motor: 0.004984057433566363
    b_motor: 0.0021618997123552127
    tau_c_motor: 0.16030518559613968
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (39.53125000000435 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: -0.025983781895680874}
    channel_delays_sigma: {q_load: 2.277468356812124e-05, tau_motor: 0.00041900017011558096}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.025983781895680874, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 71.30033325155505, b_load: 0, g_load: 0, k_s: 409075.65227833175, k_d: -208.80825989085258, J_motor: 0.04964538586766565, b_motor: 0.015253859209059004, tau_c_motor: 2.1591436848917764, tau_sensor_offset: 0, q_load_offset: -0.004197310345565663, tau_load_bias: -2695.102813797317}, sigma: {J_load: 8.428660239522221, b_load: 0, g_load: 0, k_s: 22983.260663739533, k_d: 1294.3680519036564, J_motor: 0.0005297629387728619, b_motor: 0.000762505019429682, tau_c_motor: 0.03852515961843211, tau_sensor_offset: 0, q_load_offset: 0.00013505894082892268, tau_load_bias: 7.475411973846184}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 1914, initial_cost: 1183703563.8342874, final_cost: 6986.412586891349, measurement_residuals: 5002, residual_rms_sigma: 349.9615, loss: none, rk4_substeps: 1, step_stiffness: 6.954779078621907}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 182, bandwidth_s: 0.728, score_rho: 0.9634, sigma_over_white: {J_load: 13.149, k_s: 13.173, k_d: 12.665, J_motor: 8.064, b_motor: 3.3, tau_c_motor: 4.625, q_load_offset: 12.933, tau_load_bias: 4.583}}
    noise_sigma: {q_load: 0.0004275077702739936, q_motor: 0.05637818506528717, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.9768, 0.9872, -0.9478, 0.0826, 0.0172, 0, 0.9747, -0.5456]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9768, 0, 0, 1, 0.9646, -0.8761, 0.1959, -0.1215, 0, 0.9998, -0.5488]
      - [0.9872, 0, 0, 0.9646, 1, -0.9453, 0.0618, 0.028, 0, 0.9632, -0.5013]
      - [-0.9478, 0, 0, -0.8761, -0.9453, 1, 0.0088, -0.1231, 0, -0.8732, 0.4166]
      - [0.0826, 0, 0, 0.1959, 0.0618, 0.0088, 1, -0.8066, 0, 0.2049, 0.2024]
      - [0.0172, 0, 0, -0.1215, 0.028, -0.1231, -0.8066, 1, 0, -0.133, -0.2406]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9747, 0, 0, 0.9998, 0.9632, -0.8732, 0.2049, -0.133, 0, 1, -0.5375]
      - [-0.5456, 0, 0, -0.5488, -0.5013, 0.4166, 0.2024, -0.2406, 0, -0.5375, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0041689727260219986, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0035658484642232275, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2712.8827310455376, sigma: 24.105810019873104, estimated: true}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 57.5613, rmse: 0.004925750810597691, white: false, lags_outside: 20}, q_motor: {fit_percent: 58.0319, rmse: 1.235057295492655, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 291380
      non_finite_evaluations: 8
      covariance: schur_complement
      at_zero: [b_load, g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 431, initial_cost: 1183703563.8342874, final_cost: 80557040.29050764, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 23593071071.643543, final_cost: 763574677.7612008, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 483, initial_cost: 7932.8462629901705, final_cost: 6986.412586891349, weights: residuals}
      equation_error_condition_number: 45.97385679650377
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
