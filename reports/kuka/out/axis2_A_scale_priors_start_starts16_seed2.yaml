# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 593.4667531433859  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 2365.0080484675555  # N m
    k_s: 412509.2373374718  # N m/rad
    k_d: 55764.25911917813  # N m s/rad
    J_motor: 0.0318719073353344  # kg m^2
    b_motor: 0.02103546540386639  # N m s/rad
    tau_c_motor: 2.7234965560101387  # N m
  uncertainty:  # 1-sigma
    J_load: 75.78226038912197
    g_load: 151.52427245893296
    k_s: 149945.53387647698
    k_d: 17615.318303932054
    J_motor: 0.001261493819300128
    b_motor: 0.0023361058935035864
    tau_c_motor: 0.20459048230533633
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 132, initial_cost: 71054202424.16109, final_cost: 5806.908314398114, measurement_residuals: 5002, residual_rms_sigma: 159.904, loss: none, rk4_substeps: 1, step_stiffness: 25.640943955104326}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 312, bandwidth_s: 1.248, score_rho: 0.8696, sigma_over_white: {J_load: 4.755, g_load: 3.812, k_s: 8.385, k_d: 3.539, J_motor: 5.513, b_motor: 4.949, tau_c_motor: 6.201, q_load_offset: 8.232, tau_load_bias: 6.607}}
    noise_sigma: {q_load: 0.0008759323341055874, q_motor: 0.06411043508553733, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, -0.0825, 0.1762, -0.2654, -0.8381, -0.0682, 0.0458, 0, 0.1873, 0.199]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [-0.0825, 0, 1, 0.318, 0.6191, 0.1413, 0.7414, -0.9074, 0, 0.2912, -0.9193]
      - [0.1762, 0, 0.318, 1, 0.1358, -0.0605, 0.3163, -0.3946, 0, 0.992, -0.2014]
      - [-0.2654, 0, 0.6191, 0.1358, 1, 0.0294, 0.6367, -0.6927, 0, 0.1086, -0.6838]
      - [-0.8381, 0, 0.1413, -0.0605, 0.0294, 1, -0.0797, 0.0146, 0, -0.079, -0.1437]
      - [-0.0682, 0, 0.7414, 0.3163, 0.6367, -0.0797, 1, -0.8409, 0, 0.3269, -0.6732]
      - [0.0458, 0, -0.9074, -0.3946, -0.6927, 0.0146, -0.8409, 1, 0, -0.3823, 0.8534]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1873, 0, 0.2912, 0.992, 0.1086, -0.079, 0.3269, -0.3823, 0, 1, -0.1524]
      - [0.199, 0, -0.9193, -0.2014, -0.6838, -0.1437, -0.6732, 0.8534, 0, -0.1524, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00428927676510953, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0014943756670488442, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2171.0300227379153, sigma: 59.56783913300801, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 149945.53387647698, posterior_sigma_log: 0.363496184580728, posterior_over_prior_sigma: 0.22585287805913523}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 17615.318303932054, posterior_sigma_log: 0.31588904043869726, posterior_over_prior_sigma: 0.16233485425421768}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0014943756670488442, posterior_over_prior_sigma: 0.14943756670488442}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 2
      best: 10
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 88.89583937577854, degrees_of_freedom: 4.115811325237437, threshold: 9.674938869167264}
      records:
        - {start: 1, outcome: plant, objective: 286211887.5639032, statistic: 26.132456543843563, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 231416725.40577433, statistic: 15.22833851540251, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 156044478.14240184, statistic: 239.3175391249515, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 321545648.9504599, statistic: 31.611423237034202, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 329551202.59931004, statistic: 48.929173253879064, in_set: false, same_as_best: false}
        - {start: 10, outcome: plant, objective: 165729016.5604338, statistic: 0, in_set: true, same_as_best: true}
        - {start: 11, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 283280538.6888721, statistic: 31.052420007146573, in_set: false, same_as_best: false}
        - {start: 13, outcome: plant, objective: 163591295.71257633, statistic: 40.69375025280657, in_set: false, same_as_best: false}
        - {start: 14, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 293628498.89466023, statistic: 26.320453657622572, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 74.4475, rmse: 0.006442692228281606, white: false, lags_outside: 20}, q_motor: {fit_percent: 74.1238, rmse: 1.7072054282367242, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 30176
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 73}
        - {stage: 'full segments', termination: converged, iterations: 33}
        - {stage: 're-solve 1', termination: converged, iterations: 26}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
