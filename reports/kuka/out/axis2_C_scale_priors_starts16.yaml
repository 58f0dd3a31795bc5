# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 7533.049899980168  # kg m^2
    b_load: 8.712863703859237e-30  # N m s/rad
    g_load: 16351.571542456475  # N m
    k_s: 7260395.510666341  # N m/rad
    k_d: 137183.5686792177  # N m s/rad
    J_motor: 0.0028395079520990127  # kg m^2
    b_motor: 0.06191493072023394  # N m s/rad
    tau_c_motor: 1.490600733982005e-308  # N m
  uncertainty:  # 1-sigma
    J_load: 1806.2437525456928
    g_load: 5129.86377784658
    k_s: 1269026.2488122224
    k_d: 70214.71181575804
    J_motor: 0.001481377734321315
    b_motor: 0.009628732195070173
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1291, initial_cost: 73031881489.0249, final_cost: 4672.013677543062, measurement_residuals: 5002, residual_rms_sigma: 151.7363, loss: none, rk4_substeps: 1, step_stiffness: 1.2779494768224484}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 109, bandwidth_s: 0.436, score_rho: 0.86, sigma_over_white: {J_load: 13.469, g_load: 14.009, k_s: 2.683, k_d: 4.107, J_motor: 4.108, b_motor: 10.331, q_load_offset: 2.57, tau_load_bias: 10.118}}
    noise_sigma: {q_load: 0.0003160054796930565, q_motor: 0.040287965366576826, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.979, 0.5623, 0.103, 0.0857, -0.0311, 0, 0, 0.4306, 0.284]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.979, 0, 1, 0.5878, 0.1384, 0.1219, 0.0305, 0, 0, 0.4546, 0.2847]
      - [0.5623, 0, 0.5878, 1, 0.2283, 0.2131, 0.0476, 0, 0, 0.9688, -0.0903]
      - [0.103, 0, 0.1384, 0.2283, 1, 0.9998, -0.0806, 0, 0, 0.1958, 0.0139]
      - [0.0857, 0, 0.1219, 0.2131, 0.9998, 1, -0.0715, 0, 0, 0.1825, 0.0073]
      - [-0.0311, 0, 0.0305, 0.0476, -0.0806, -0.0715, 1, 0, 0, 0.0614, -0.4425]
      - [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.4306, 0, 0.4546, 0.9688, 0.1958, 0.1825, 0.0614, 0, 0, 1, -0.1256]
      - [0.284, 0, 0.2847, -0.0903, 0.0139, 0.0073, -0.4425, 0, 0, -0.1256, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0001133158634269771, tau_load: 0}
    sensor_offsets_sigma: {q_load: 5.9910032287370843e-05, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2254.8186469600596, sigma: 121.22682310283577, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1269026.2488122224, posterior_sigma_log: 0.17478748188688614, posterior_over_prior_sigma: 0.10860156862002775}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 70214.71181575804, posterior_sigma_log: 0.5118303342869303, posterior_over_prior_sigma: 0.2630287603646088}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 5.9910032287370843e-05, posterior_over_prior_sigma: 0.005991003228737084}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 156.6857676806367, degrees_of_freedom: 3.4312981201976447, threshold: 8.550074848623087}
      records:
        - {start: 1, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 9, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 316183750.6893764, statistic: 111.63485997447214, in_set: false, same_as_best: false}
        - {start: 12, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 61916741.09461013, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 58.4933, rmse: 0.006944154985936792, white: false, lags_outside: 20}, q_motor: {fit_percent: 57.7166, rmse: 1.856871779974601, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 360910
      non_finite_evaluations: 4
      covariance: schur_complement
      at_zero: [b_load, tau_c_motor]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 816}
        - {stage: 'full segments', termination: converged, iterations: 380}
        - {stage: 're-solve 1', termination: converged, iterations: 95}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove tau_c_motor to zero, its lower limit: the data put it at 0 (no interval)'
