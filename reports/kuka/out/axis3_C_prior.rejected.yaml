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
    J_load: 79.63692843641914
    g_load: 267.3928082513856
    k_s: 543542.2087291874
    k_d: 34458.86832961575
    J_motor: 0.0024102073072335387
    b_motor: 0.004153814050049542
    tau_c_motor: 0.2116075135511078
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
    noise_sigma: {q_load: 0.00034908454719190886, q_motor: 0.08764392638937692, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, 0, 0.4786, -0.4079, 0.9874, -0.1411, -0.0168, 0.0117, 0, -0.4127]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.4786, 0, 1, -0.6654, 0.5677, 0.5984, -0.002, -0.0117, 0, -0.6801]
      - [-0.4079, 0, -0.6654, 1, -0.4568, -0.3985, 0.0135, -0.0007, 0, 0.9986]
      - [0.9874, 0, 0.5677, -0.4568, 1, 0.0027, -0.0118, 0.0045, 0, -0.4631]
      - [-0.1411, 0, 0.5984, -0.3985, 0.0027, 1, 0.0017, -0.0125, 0, -0.4078]
      - [-0.0168, 0, -0.002, 0.0135, -0.0118, 0.0017, 1, -0.8632, 0, 0.0134]
      - [0.0117, 0, -0.0117, -0.0007, 0.0045, -0.0125, -0.8632, 1, 0, -0.0006]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [-0.4127, 0, -0.6801, 0.9986, -0.4631, -0.4078, 0.0134, -0.0006, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.00039631980611818437, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0009240617649730113, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 543542.2087291874, posterior_over_prior_sigma: 0.23632269944747278}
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
