# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 20.442471983635365  # kg m^2
    b_load: 3.430375511227189e-248  # N m s/rad
    g_load: 1399.8996824625124  # N m
    k_s: 339758.39972410986  # N m/rad
    k_d: 128.31602491968175  # N m s/rad
    J_motor: 0.04505960448614904  # kg m^2
    b_motor: 0.031452949509233316  # N m s/rad
    tau_c_motor: 1.8401513593479617  # N m
  uncertainty:  # 1-sigma
    J_load: 39.83580211024218
    g_load: 3029.160462042155
    k_s: 678142.3001289278
    k_d: 165.70261092421515
    J_motor: 0.020444537532985658
    b_motor: 0.0034061349459229987
    tau_c_motor: 0.3362715014204251
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030882505650236345, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.0027581070323877e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030882505650236345, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 12.270343470182889, b_load: 0.8270418264692063, g_load: 36.54818078695796, k_s: 251720.80111459157, k_d: 18.894897931900577, J_motor: 0.0294680920762929, b_motor: 0.028091117283385602, tau_c_motor: 2.0769587972251586, tau_sensor_offset: 0, q_load_offset: -0.007993405250376742, tau_load_bias: -2020.4089969000702}, sigma: {J_load: 1.5377562418442976, b_load: 7.918867591380868, g_load: 9.067502510710726, k_s: 8927.317370623721, k_d: 253.02031775987075, J_motor: 0.00015770968497517404, b_motor: 0.0004036471076221937, tau_c_motor: 0.021393720710166476, tau_sensor_offset: 0, q_load_offset: 1.5950084732851006e-05, tau_load_bias: 4.30165708393477}}
    output_error: {status: converged, segments: 150, segment_duration_s: 0.2, decimation: 1, residuals: 15597, iterations: 353, initial_cost: 11925055847.129282, final_cost: 17244.780727833957, measurement_residuals: 15006, residual_rms_sigma: 214.4976, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac_and_logs, kernel: bartlett, bandwidth_samples: 481, bandwidth_s: 1.924, score_rho: 0.9427, sigma_over_white: {J_load: 19.212, g_load: 6.964, k_s: 19.902, k_d: 6.618, J_motor: 10.22, b_motor: 3.117, tau_c_motor: 3.265, q_load_offset: 19.949, tau_load_bias: 6.35}, logs: 3, logs_t_quantile: 4.3027, cluster_correction: cr2, interval: 'the wider of 1.96 sigma_hac and logs_t_quantiles sigma_logs; sigma and the covariance: the HAC ones scaled to that half-width / 1.96 (normal tails, not Student-t ones; the between-log scatter has rank <= logs - 1)', sigma_logs_over_hac: {J_load: 1.659, g_load: 6.717, k_s: 1.628, k_d: 0.702, J_motor: 5.227, b_motor: 1.387, tau_c_motor: 2.479, q_load_offset: 1.59, tau_load_bias: 7.021}, logs_degrees_of_freedom: {J_load: 1.673, g_load: 1.585, k_s: 1.627, k_d: 1.644, J_motor: 1.952, b_motor: 1.912, tau_c_motor: 1.964, q_load_offset: 1.505, tau_load_bias: 2}, logs_t_quantiles: {J_load: 5.2174, g_load: 5.5868, k_s: 5.4, k_d: 5.3309, J_motor: 4.4064, b_motor: 4.4985, tau_c_motor: 4.3796, q_load_offset: 5.9873, tau_load_bias: 4.3027}, logs_information_share: [0.391, 0.273, 0.336]}
    noise_sigma: {q_load: 0.0009162305283702479, q_motor: 0.07825416999603393, tau_load: 1}
    data_noise_sigma: {q_load: 1.0367761668628236e-05, q_motor: 0.00026009651595972484}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3178, 0.9998, 0.9059, -0.064, 0.0259, 0.0332, 0, 0.9983, 0.3291]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3178, 0, 1, 0.3269, 0.5084, 0.5587, -0.2249, 0.2416, 0, 0.3424, -0.4417]
      - [0.9998, 0, 0.3269, 1, 0.9134, -0.0544, 0.0212, 0.0394, 0, 0.9983, 0.3182]
      - [0.9059, 0, 0.5084, 0.9134, 1, 0.145, -0.1114, 0.1738, 0, 0.9115, 0.0607]
      - [-0.064, 0, 0.5587, -0.0544, 0.145, 1, -0.3155, 0.4861, 0, -0.0746, -0.3327]
      - [0.0259, 0, -0.2249, 0.0212, -0.1114, -0.3155, 1, -0.5442, 0, 0.0185, -0.0062]
      - [0.0332, 0, 0.2416, 0.0394, 0.1738, 0.4861, -0.5442, 1, 0, 0.0346, 0.1414]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9983, 0, 0.3424, 0.9983, 0.9115, -0.0746, 0.0185, 0.0346, 0, 1, 0.3197]
      - [0.3291, 0, -0.4417, 0.3182, 0.0607, -0.3327, -0.0062, 0.1414, 0, 0.3197, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0056342132714136866, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.012445879852658114, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1982.0009808350387, sigma: 288.033752917841, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 678142.3001289278, posterior_sigma_log: 1.9959544802412301, posterior_over_prior_sigma: 1.2401562463646487}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 165.70261092421515, posterior_sigma_log: 1.291363343182858, posterior_over_prior_sigma: 0.6636294814587302}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.012445879852658114, posterior_over_prior_sigma: 1.2445879852658115}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.54 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00017 rad, 1.94e+05 times the load encoder''s smallest step (8.7e-10 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.55 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 68.3755, rmse: 0.007972376218873863, white: false, lags_outside: 20}, q_motor: {fit_percent: 66.9442, rmse: 2.1808881490170546, white: false, lags_outside: 20}}}
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 68.8581, rmse: 0.004898047626878401, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.8014, rmse: 1.2145706844651774, white: false, lags_outside: 20}}}
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 44.4908, rmse: 0.009289474701504354, white: false, lags_outside: 20}, q_motor: {fit_percent: 42.5166, rmse: 2.524378104550261, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 204118
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 135}
        - {stage: 'full segments', termination: converged, iterations: 115}
        - {stage: 're-solve 1', termination: converged, iterations: 103}
      equation_error_condition_number: 5.6075713435614585
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 1.54 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00017 rad, 1.94e+05 times the load encoder''s smallest step (8.7e-10 rad)'
      - 'q_load_offset is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 1.55 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
