# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 11.75015835273373  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 8818.732696501209  # N m
    k_s: 2651602.928918062  # N m/rad
    k_d: 7348.095564423852  # N m s/rad
    J_motor: 0.06921934535085274  # kg m^2
    b_motor: 0.03044524540866441  # N m s/rad
    tau_c_motor: 2.0193124608651933  # N m
  uncertainty:  # 1-sigma
    J_load: 12.763299469567936
    g_load: 1957.3328553289532
    k_s: 1646024.8403864154
    k_d: 8185.463051813445
    J_motor: 0.010033333437240262
    b_motor: 0.0035893643614401402
    tau_c_motor: 0.17260980991357006
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 494, initial_cost: 118366639961.33405, final_cost: 6399.242648929789, measurement_residuals: 5002, residual_rms_sigma: 169.9529, loss: none, rk4_substeps: 1, step_stiffness: 69.21575986071234}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 329, bandwidth_s: 1.316, score_rho: 0.7393, sigma_over_white: {J_load: 1.732, g_load: 12.811, k_s: 18.801, k_d: 2.404, J_motor: 13.569, b_motor: 4.149, tau_c_motor: 4.087, q_load_offset: 19.224, tau_load_bias: 3.251}}
    noise_sigma: {q_load: 0.0004009645513405165, q_motor: 0.05734656940700107, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, -0.3413, 0.3463, -0.1824, -0.5049, 0.3008, -0.2219, 0, 0.385, 0.6585]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [-0.3413, 0, 1, 0.276, 0.5571, 0.9732, -0.2973, 0.7149, 0, 0.3049, -0.2666]
      - [0.3463, 0, 0.276, 1, 0.647, 0.1852, 0.1055, 0.024, 0, 0.9879, 0.3075]
      - [-0.1824, 0, 0.5571, 0.647, 1, 0.577, -0.2361, 0.299, 0, 0.6107, -0.1092]
      - [-0.5049, 0, 0.9732, 0.1852, 0.577, 1, -0.4279, 0.6998, 0, 0.1898, -0.3591]
      - [0.3008, 0, -0.2973, 0.1055, -0.2361, -0.4279, 1, -0.5077, 0, 0.157, -0.1649]
      - [-0.2219, 0, 0.7149, 0.024, 0.299, 0.6998, -0.5077, 1, 0, 0.0486, 0.1425]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.385, 0, 0.3049, 0.9879, 0.6107, 0.1898, 0.157, 0.0486, 0, 1, 0.3391]
      - [0.6585, 0, -0.2666, 0.3075, -0.1092, -0.3591, -0.1649, 0.1425, 0, 0.3391, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0006913326609149816, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0006024161710368151, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2329.719145926964, sigma: 13.515408888759588, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1646024.8403864154, posterior_sigma_log: 0.6207659610098732, posterior_over_prior_sigma: 0.38570357776090414}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 8185.463051813445, posterior_sigma_log: 1.1139570763673443, posterior_over_prior_sigma: 0.5724606950162321}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0006024161710368151, posterior_over_prior_sigma: 0.060241617103681505}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 11
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 333.9214984295082, degrees_of_freedom: 2.6059462433809673, threshold: 7.119549652524956}
      records:
        - {start: 1, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 429008770.7725615, statistic: 81.30943818311684, in_set: false, same_as_best: false}
        - {start: 9, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 287673571.35502195, statistic: 0, in_set: true, same_as_best: true}
        - {start: 12, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: not_identifiable, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 65.1621, rmse: 0.00582846165196246, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.4438, rmse: 1.5614467078504428, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 74311
      non_finite_evaluations: 11
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 117}
        - {stage: 'full segments', termination: converged, iterations: 341}
        - {stage: 're-solve 1', termination: converged, iterations: 36}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
