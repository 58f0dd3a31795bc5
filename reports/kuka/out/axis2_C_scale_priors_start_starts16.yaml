# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4668.380449358078  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 11422.993959977879  # N m
    k_s: 613166.4911006746  # N m/rad
    k_d: 677732.9387930617  # N m s/rad
    J_motor: 0.018196113144522668  # kg m^2
    b_motor: 0.0304314068388964  # N m s/rad
    tau_c_motor: 2.015361659780017  # N m
  uncertainty:  # 1-sigma
    J_load: 523.3471641152843
    g_load: 1646.4032666880278
    k_s: 448510.9957986
    k_d: 52246.94413483304
    J_motor: 0.001414043871640929
    b_motor: 0.0035987278297709025
    tau_c_motor: 0.1590158700178804
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1354, initial_cost: 4101733802.0005283, final_cost: 7454.271399907203, measurement_residuals: 5002, residual_rms_sigma: 154.5658, loss: none, rk4_substeps: 1, step_stiffness: 9.786168671444193}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 76, bandwidth_s: 0.304, score_rho: 0.9492, sigma_over_white: {J_load: 7.511, g_load: 8.736, k_s: 2.316, k_d: 3.705, J_motor: 2.885, b_motor: 4.157, tau_c_motor: 3.626, q_load_offset: 2.322, tau_load_bias: 3.684}}
    noise_sigma: {q_load: 0.00023190722443719545, q_motor: 0.05260350896477019, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.9693, -0.3794, 0.7729, 0.5899, -0.3143, 0.4039, 0, -0.3818, -0.2238]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9693, 0, 1, -0.423, 0.7903, 0.617, -0.2872, 0.456, 0, -0.4252, -0.2323]
      - [-0.3794, 0, -0.423, 1, -0.6354, -0.6587, 0.1032, -0.4048, 0, 0.9999, 0.7324]
      - [0.7729, 0, 0.7903, -0.6354, 1, 0.9655, -0.2399, 0.3908, 0, -0.6394, -0.4997]
      - [0.5899, 0, 0.617, -0.6587, 0.9655, 1, -0.1765, 0.323, 0, -0.6627, -0.5577]
      - [-0.3143, 0, -0.2872, 0.1032, -0.2399, -0.1765, 1, -0.6016, 0, 0.1011, -0.3166]
      - [0.4039, 0, 0.456, -0.4048, 0.3908, 0.323, -0.6016, 1, 0, -0.4013, -0.1338]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.3818, 0, -0.4252, 0.9999, -0.6394, -0.6627, 0.1011, -0.4013, 0, 1, 0.7339]
      - [-0.2238, 0, -0.2323, 0.7324, -0.4997, -0.5577, -0.3166, -0.1338, 0, 0.7339, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0036463853738590377, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.002845628043471305, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2280.726540724552, sigma: 56.09996839179191, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 448510.9957986, posterior_sigma_log: 0.7314669054949382, posterior_over_prior_sigma: 0.4544859418582192}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 52246.94413483304, posterior_sigma_log: 0.07709075528758691, posterior_over_prior_sigma: 0.03961681135432301}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.002845628043471305, posterior_over_prior_sigma: 0.2845628043471305}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 8
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 60.92206450372426, degrees_of_freedom: 3.494820590495011, threshold: 8.656466772491868}
      records:
        - {start: 1, outcome: plant, objective: 336863371.1708711, statistic: 81.39520634868053, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 79930544.20391224, statistic: 610.9873152037928, in_set: false, same_as_best: false}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 386814343.7877813, statistic: 635.0017893190255, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 489800991.851941, statistic: 2836.484724823571, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 70781900.48070091, statistic: 0, in_set: true, same_as_best: true}
        - {start: 9, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 393414799.29220295, statistic: 129.08889689239066, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 352182185.313228, statistic: 487.87208310250224, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 325390754.03554857, statistic: 248.10647056309818, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 62.685, rmse: 0.006242882659196324, white: false, lags_outside: 20}, q_motor: {fit_percent: 62.2893, rmse: 1.656063904078807, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 210683
      non_finite_evaluations: 7
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 322}
        - {stage: 'full segments', termination: converged, iterations: 71}
        - {stage: 're-solve 1', termination: converged, iterations: 961}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
