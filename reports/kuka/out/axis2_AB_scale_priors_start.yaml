# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2179.989977444737  # kg m^2
    b_load: 4.670227249206873e-52  # N m s/rad
    g_load: 2491.036495136344  # N m
    k_s: 378468.8697423728  # N m/rad
    k_d: 399.44456312129194  # N m s/rad
    J_motor: 0.039926496415652594  # kg m^2
    b_motor: 0.027351051801912454  # N m s/rad
    tau_c_motor: 2.1418770834182737  # N m
  uncertainty:  # 1-sigma
    J_load: 5459.253880237808
    g_load: 1368.7666438462768
    k_s: 50924.3684995709
    k_d: 223.43362882851386
    J_motor: 0.03624410977983837
    b_motor: 0.014011987008267472
    tau_c_motor: 0.5352368595946231
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030882505650236345, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.2366444053350395e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030882505650236345, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 10.283145477294374, b_load: 0, g_load: 0, k_s: 228575.69738568974, k_d: 17.136772273291037, J_motor: 0.03115323311433917, b_motor: 0.032528439438043386, tau_c_motor: 1.7002688269201338, tau_sensor_offset: 0, q_load_offset: -0.008132862218925146, tau_load_bias: -1842.5791609903658}, sigma: {J_load: 1.4004723787324938, b_load: 0, g_load: 0, k_s: 14685.706627097446, k_d: 229.07203857138737, J_motor: 0.00016246800181392103, b_motor: 0.00041724559986803985, tau_c_motor: 0.024026600600067737, tau_sensor_offset: 0, q_load_offset: 1.972813870242135e-05, tau_load_bias: 4.588588957189036}}
    output_error: {status: converged, segments: 100, segment_duration_s: 0.2, decimation: 1, residuals: 10399, iterations: 171, initial_cost: 799448350.6148472, final_cost: 10973.207025831181, measurement_residuals: 10004, residual_rms_sigma: 87.7902, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac_and_logs, kernel: bartlett, bandwidth_samples: 420, bandwidth_s: 1.68, score_rho: 0.9868, sigma_over_white: {J_load: 16.104, g_load: 11.576, k_s: 13.469, k_d: 1.822, J_motor: 15.902, b_motor: 4.893, tau_c_motor: 6.922, q_load_offset: 12.444, tau_load_bias: 7.787}, logs: 2, logs_t_quantile: 12.7062, cluster_correction: cr2, interval: 'the wider of 1.96 sigma_hac and logs_t_quantiles sigma_logs; sigma and the covariance: the HAC ones scaled to that half-width / 1.96 (normal tails, not Student-t ones; the between-log scatter has rank <= logs - 1)', sigma_logs_over_hac: {J_load: 1.091, g_load: 0.337, k_s: 0.101, k_d: 0.205, J_motor: 1.512, b_motor: 0.914, tau_c_motor: 0.436, q_load_offset: 0.552, tau_load_bias: 2.615}, logs_degrees_of_freedom: {J_load: 1, g_load: 1, k_s: 1, k_d: 1, J_motor: 1, b_motor: 1, tau_c_motor: 1, q_load_offset: 1, tau_load_bias: 1}, logs_t_quantiles: {J_load: 12.7062, g_load: 12.7062, k_s: 12.7062, k_d: 12.7062, J_motor: 12.7062, b_motor: 12.7062, tau_c_motor: 12.7062, q_load_offset: 12.7062, tau_load_bias: 12.7062}, logs_information_share: [0.622, 0.378]}
    noise_sigma: {q_load: 0.0012018620855558525, q_motor: 0.018484931805551327, tau_load: 1}
    data_noise_sigma: {q_load: 1.1660661780561654e-05, q_motor: 0.00026706114071670204}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.8919, 0.541, 0.089, -0.5607, -0.0942, -0.22, 0, 0.5784, -0.498]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.8919, 0, 1, 0.8111, 0.2333, -0.3306, -0.1118, -0.131, 0, 0.8592, -0.2881]
      - [0.541, 0, 0.8111, 1, 0.415, 0.2701, -0.2441, 0.0564, 0, 0.9496, -0.1077]
      - [0.089, 0, 0.2333, 0.415, 1, 0.3216, -0.4383, -0.3211, 0, 0.3533, 0.0568]
      - [-0.5607, 0, -0.3306, 0.2701, 0.3216, 1, -0.2157, 0.2708, 0, 0.0725, 0.1809]
      - [-0.0942, 0, -0.1118, -0.2441, -0.4383, -0.2157, 1, -0.3549, 0, -0.2238, 0.3004]
      - [-0.22, 0, -0.131, 0.0564, -0.3211, 0.2708, -0.3549, 1, 0, 0.0479, -0.1731]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.5784, 0, 0.8592, 0.9496, 0.3533, 0.0725, -0.2238, 0.0479, 0, 1, -0.0375]
      - [-0.498, 0, -0.2881, -0.1077, 0.0568, 0.1809, 0.3004, -0.1731, 0, -0.0375, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004899620703497206, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0022852678954448703, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1912.881820272008, sigma: 1016.8266791069417, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 50924.3684995709, posterior_sigma_log: 0.13455365175538897, posterior_over_prior_sigma: 0.08360288440819141}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 223.43362882851386, posterior_sigma_log: 0.5593607961079393, posterior_over_prior_sigma: 0.28745458590649414}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0022852678954448703, posterior_over_prior_sigma: 0.22852678954448702}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 50.2158, rmse: 0.012550346429907506, white: false, lags_outside: 20}, q_motor: {fit_percent: 51.4149, rmse: 3.2054510220894876, white: false, lags_outside: 20}}}
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 65.1418, rmse: 0.005482554199249759, white: false, lags_outside: 20}, q_motor: {fit_percent: 67.4436, rmse: 1.3542413696752722, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 90456
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 104, initial_cost: 799448350.6148472, final_cost: 26342555.300475948, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 59, initial_cost: 46263933698.58144, final_cost: 79465128.38639121, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 8, initial_cost: 10973.207025831181, final_cost: 10973.207025831181, weights: residuals}
      equation_error_condition_number: 7.496825769883337
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
