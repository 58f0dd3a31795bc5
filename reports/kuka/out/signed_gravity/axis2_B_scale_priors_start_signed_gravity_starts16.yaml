# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1605.6705302384453  # kg m^2
    b_load: 237.68632190652144  # N m s/rad
    g_load: 1428.0179670673238  # N m
    k_s: 443664.03256820777  # N m/rad
    k_d: 3245.121535425376  # N m s/rad
    J_motor: 0.03273062535774762  # kg m^2
    b_motor: 0.0391870110526584  # N m s/rad
    tau_c_motor: 1.2881784519673323  # N m
  uncertainty:  # 1-sigma
    J_load: 332.83057386266734
    b_load: 390.79734264070026
    g_load: 262.20241578983587
    k_s: 76030.95110558397
    k_d: 978.5201118175743
    J_motor: 0.003921935015549657
    b_motor: 0.004243254637884719
    tau_c_motor: 0.17845946290616535
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [110776.19089775244, 19335.53119602589, 21713.111824558688, 21406351.361329652, 236834.99712788986, -1.1823431458691835, -0.3316717821849341, 5.152919934110711]
    - [19335.53119602589, 152722.56301503288, -23547.236663896423, 8344548.307772251, -70232.22995532824, -0.22538532830168614, -1.3924530975737581, 8.820268064077357]
    - [21713.111824558688, -23547.236663896423, 68750.10684602596, 8556022.943731131, 147747.00639854532, 0.14574158108335825, 0.30833941723890423, -6.334751393302841]
    - [21406351.361329652, 8344548.307772251, 8556022.943731131, 5780705526.019701, 62539948.635929175, -198.92786647456026, -141.43844310901864, 4675.770746125888]
    - [236834.99712788986, -70232.22995532824, 147747.00639854532, 62539948.635929175, 957501.6092314781, -2.0229469830396636, -0.16240333264502932, 38.89901040393985]
    - [-1.1823431458691835, -0.22538532830168614, 0.14574158108335825, -198.92786647456026, -2.0229469830396636, 1.5381574266194484e-05, 4.1690882330211085e-06, -5.623543284036198e-05]
    - [-0.3316717821849341, -1.3924530975737581, 0.30833941723890423, -141.43844310901864, -0.16240333264502932, 4.1690882330211085e-06, 1.800520992193018e-05, -0.0004647218246981399]
    - [5.152919934110711, 8.820268064077357, -6.334751393302841, 4675.770746125888, 38.89901040393985, -5.623543284036198e-05, -0.0004647218246981399, 0.031847779900757]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.6765625156556133, b_load: 0.2235162609319683, g_load: -7.2780523885575, k_s: 18070.72905568065, k_d: -2.0461023188172067, J_motor: 0.040921996786258644, b_motor: 0.0340916375703502, tau_c_motor: 1.7145277801043086, tau_sensor_offset: 0, q_load_offset: -0.10728917852229834, tau_load_bias: -1938.2288741342231}, sigma: {J_load: 0.6548382357408009, b_load: 2.9882177512342083, g_load: 5.121398928353395, k_s: 8387.34477136905, k_d: 103.78259764736787, J_motor: 0.00021314234504044724, b_motor: 0.0004503939202071418, tau_c_motor: 0.022005281028375387, tau_sensor_offset: 0, q_load_offset: 0.00024323902761011436, tau_load_bias: 4.413349561182997}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1227, initial_cost: 25100199314.78728, final_cost: 8179.770072776074, measurement_residuals: 5002, residual_rms_sigma: 70.5481, loss: none, rk4_substeps: 1, step_stiffness: 40.28236487258707}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9773, sigma_over_white: {J_load: 10.562, b_load: 9.333, g_load: 5.471, k_s: 13.434, k_d: 6.553, J_motor: 12.361, b_motor: 7.189, tau_c_motor: 9.047, q_load_offset: 15.199, tau_load_bias: 7.989}}
    noise_sigma: {q_load: 0.0007428081827736044, q_motor: 0.014386041311744773, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.1487, 0.2488, 0.8459, 0.7272, -0.9058, -0.2348, 0.0868, 0, 0.8125, -0.2394]
      - [0.1487, 1, -0.2298, 0.2808, -0.1837, -0.1471, -0.8397, 0.1265, 0, 0.2295, -0.347]
      - [0.2488, -0.2298, 1, 0.4292, 0.5759, 0.1417, 0.2771, -0.1354, 0, 0.534, 0.4616]
      - [0.8459, 0.2808, 0.4292, 1, 0.8406, -0.6671, -0.4384, 0.3446, 0, 0.9892, -0.0301]
      - [0.7272, -0.1837, 0.5759, 0.8406, 1, -0.5271, -0.0391, 0.2228, 0, 0.8648, 0.2309]
      - [-0.9058, -0.1471, 0.1417, -0.6671, -0.5271, 1, 0.2505, -0.0803, 0, -0.5952, 0.3006]
      - [-0.2348, -0.8397, 0.2771, -0.4384, -0.0391, 0.2505, 1, -0.6137, 0, -0.3503, 0.4452]
      - [0.0868, 0.1265, -0.1354, 0.3446, 0.2228, -0.0803, -0.6137, 1, 0, 0.2747, -0.3454]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.8125, 0.2295, 0.534, 0.9892, 0.8648, -0.5952, -0.3503, 0.2747, 0, 1, 0.0551]
      - [-0.2394, -0.347, 0.4616, -0.0301, 0.2309, 0.3006, 0.4452, -0.3454, 0, 0.0551, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004376583257413574, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0008759058006083753, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1879.0162584035577, sigma: 38.715603042536216, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 76030.95110558397, posterior_sigma_log: 0.17137055412283206, posterior_over_prior_sigma: 0.10647851203135428}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 978.5201118175743, posterior_sigma_log: 0.3015357363770686, posterior_over_prior_sigma: 0.1549587150894177}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0008759058006083753, posterior_over_prior_sigma: 0.08759058006083753}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 3
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 202.9333877989081, degrees_of_freedom: 3.7986490980120977, threshold: 9.159397376645698}
      records:
        - {start: 1, outcome: plant, objective: 162164339.60742217, statistic: 351.6998436547734, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 605677134.2110069, statistic: 1523.5364143949532, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 35673144.69558803, statistic: 0, in_set: true, same_as_best: true}
        - {start: 4, outcome: plant, objective: 155726245.34768516, statistic: 334.449792877997, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 162728521.41801935, statistic: 353.77313537373203, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 216163938.89320174, statistic: 495.7365506068479, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 57607884.946518704, statistic: 65.56421277142333, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 58789298.22981767, statistic: 61.255783695978415, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 168463237.4008315, statistic: 368.2427892195442, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 171363476.71566626, statistic: 376.82384483712565, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 88919792.61533888, statistic: 69.36157974832403, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 72.2175, rmse: 0.004369615117082706, white: false, lags_outside: 20}, q_motor: {fit_percent: 72.9292, rmse: 1.126060430871671, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 430075
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 89}
        - {stage: 're-solve 1', termination: converged, iterations: 138}
      equation_error_condition_number: 19.759208331162863
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
