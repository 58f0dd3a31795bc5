# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3082.4807885645264  # kg m^2
    b_load: 3.7050616814253386e-18  # N m s/rad
    g_load: 2885.6431304187577  # N m
    k_s: 4308589.908405824  # N m/rad
    k_d: 112357.80686725516  # N m s/rad
    J_motor: 0.00240828105741729  # kg m^2
    b_motor: 0.05192858472967306  # N m s/rad
    tau_c_motor: 0  # N m
  uncertainty:  # 1-sigma
    J_load: 198.23590035416976
    g_load: 492.8904275473169
    k_s: 1049782.4685363444
    k_d: 32335.10252903283
    J_motor: 0.0007222759426165383
    b_motor: 0.0037175753662928497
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1240, initial_cost: 4061820754.903725, final_cost: 4201.235853612601, measurement_residuals: 5002, residual_rms_sigma: 162.3527, loss: none, rk4_substeps: 1, step_stiffness: 0.7536336262045598}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 135, bandwidth_s: 0.54, score_rho: 0.8896, sigma_over_white: {J_load: 7.539, g_load: 8.873, k_s: 4.631, k_d: 3.66, J_motor: 3.675, b_motor: 9.499, q_load_offset: 4.207, tau_load_bias: 12.895}}
    noise_sigma: {q_load: 0.0006320239395331982, q_motor: 0.046068380347595826, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3744, -0.7694, -0.2753, -0.2732, 0.0687, 0, 0, -0.7825, -0.0763]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3744, 0, 1, 0.0059, -0.2223, -0.2249, 0.2288, 0, 0, -0.1829, -0.8396]
      - [-0.7694, 0, 0.0059, 1, 0.1744, 0.1668, 0.0641, 0, 0, 0.9334, -0.1923]
      - [-0.2753, 0, -0.2223, 0.1744, 1, 0.9999, -0.0311, 0, 0, 0.1935, 0.2652]
      - [-0.2732, 0, -0.2249, 0.1668, 0.9999, 1, -0.0254, 0, 0, 0.187, 0.2688]
      - [0.0687, 0, 0.2288, 0.0641, -0.0311, -0.0254, 1, 0, 0, 0.047, -0.0667]
      - [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.7825, 0, -0.1829, 0.9334, 0.1935, 0.187, 0.047, 0, 0, 1, -0.0961]
      - [-0.0763, 0, -0.8396, -0.1923, 0.2652, 0.2688, -0.0667, 0, 0, -0.0961, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0004930152155001923, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00010438188596400872, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2246.304234768976, sigma: 155.06378010885487, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1049782.4685363444, posterior_sigma_log: 0.24364873214976346, posterior_over_prior_sigma: 0.15138746904580566}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 32335.10252903283, posterior_sigma_log: 0.2877868786388386, posterior_over_prior_sigma: 0.1478931998882638}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00010438188596400872, posterior_over_prior_sigma: 0.01043818859640087}
    not_identifiable: []
    starts:
      count: 48
      factor: 10
      seed: 1
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 216.3397024790661, degrees_of_freedom: 2.673502336011709, threshold: 7.24056040319512}
      records:
        - {start: 1, outcome: plant, objective: 286211887.5639032, statistic: 85.7587541392631, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 419461116.1769651, statistic: 167.13988864530225, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 362060607.93633336, statistic: 121.25876891733196, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 368914239.55741817, statistic: 195.3449441419815, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 475202471.4309118, statistic: 145.8885440391922, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 179963568.59742582, statistic: 88.0359049819222, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 347235246.2285026, statistic: 99.14526074608591, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 304468782.89880323, statistic: 89.38713214123564, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 294773353.3237705, statistic: 86.29638876002167, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 69142371.33654165, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: plant, objective: 1273729123.6649919, statistic: 548.3340254225765, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 178203136.5115328, statistic: 98.70073359004974, in_set: false, same_as_best: false}
        - {start: 17, outcome: plant, objective: 289723304.7443094, statistic: 73.26010018437164, in_set: false, same_as_best: false}
        - {start: 18, outcome: plant, objective: 287642900.3263141, statistic: 73.37740348089025, in_set: false, same_as_best: false}
        - {start: 19, outcome: plant, objective: 331016530.8647128, statistic: 93.87942628873306, in_set: false, same_as_best: false}
        - {start: 20, outcome: plant, objective: 148052018.04206005, statistic: 235.83774454885074, in_set: false, same_as_best: false}
        - {start: 21, outcome: plant, objective: 389318977.1532093, statistic: 120.97906626669997, in_set: false, same_as_best: false}
        - {start: 22, outcome: plant, objective: 275524080.0961096, statistic: 82.3691127033881, in_set: false, same_as_best: false}
        - {start: 23, outcome: plant, objective: 410458867.0023007, statistic: 120.15533506776622, in_set: false, same_as_best: false}
        - {start: 24, outcome: plant, objective: 313507474.0496048, statistic: 124.68445726860782, in_set: false, same_as_best: false}
        - {start: 25, outcome: plant, objective: 319551412.48222435, statistic: 96.46982815694642, in_set: false, same_as_best: false}
        - {start: 26, outcome: plant, objective: 394735572.6627636, statistic: 119.2763652820869, in_set: false, same_as_best: false}
        - {start: 27, outcome: plant, objective: 333315732.9148587, statistic: 90.31621415813217, in_set: false, same_as_best: false}
        - {start: 28, outcome: plant, objective: 335195199.45670164, statistic: 186.5744603032097, in_set: false, same_as_best: false}
        - {start: 29, outcome: plant, objective: 278581041.42835397, statistic: 85.2393483554252, in_set: false, same_as_best: false}
        - {start: 30, outcome: plant, objective: 86308437.23310399, statistic: 69.50996434825562, in_set: false, same_as_best: false}
        - {start: 31, outcome: plant, objective: 308585510.0554345, statistic: 86.442789015059, in_set: false, same_as_best: false}
        - {start: 32, outcome: plant, objective: 338755749.7491568, statistic: 100.40363788756717, in_set: false, same_as_best: false}
        - {start: 33, outcome: plant, objective: 162192615.51025188, statistic: 272.6703315122189, in_set: false, same_as_best: false}
        - {start: 34, outcome: plant, objective: 429484086.44728667, statistic: 163.3881875905843, in_set: false, same_as_best: false}
        - {start: 35, outcome: plant, objective: 282399351.52961594, statistic: 71.24840116832208, in_set: false, same_as_best: false}
        - {start: 36, outcome: plant, objective: 631135821.2469463, statistic: 301.75193601496665, in_set: false, same_as_best: false}
        - {start: 37, outcome: plant, objective: 787093074.4506098, statistic: 278.6952731148209, in_set: false, same_as_best: false}
        - {start: 38, outcome: plant, objective: 328198384.2526142, statistic: 94.15792103815237, in_set: false, same_as_best: false}
        - {start: 39, outcome: plant, objective: 648953868.0410457, statistic: 497.66252824533376, in_set: false, same_as_best: false}
        - {start: 40, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 41, outcome: plant, objective: 461653196.31670356, statistic: 161.49561628399806, in_set: false, same_as_best: false}
        - {start: 42, outcome: plant, objective: 337545046.7002358, statistic: 102.30032962785647, in_set: false, same_as_best: false}
        - {start: 43, outcome: plant, objective: 590310973.6898144, statistic: 451.87332057394724, in_set: false, same_as_best: false}
        - {start: 44, outcome: not_identifiable, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 45, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 46, outcome: plant, objective: 300552361.66281587, statistic: 83.63051801229793, in_set: false, same_as_best: false}
        - {start: 47, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 48, outcome: plant, objective: 297014410.47104573, statistic: 94.67875840817996, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 62.1587, rmse: 0.00954111614021568, white: false, lags_outside: 20}, q_motor: {fit_percent: 61.4024, rmse: 2.54651776571518, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 374697
      non_finite_evaluations: 5
      covariance: schur_complement
      at_zero: [b_load, tau_c_motor]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 835}
        - {stage: 'full segments', termination: converged, iterations: 355}
        - {stage: 're-solve 1', termination: converged, iterations: 50}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove tau_c_motor to zero, its lower limit: the data put it at 0 (no interval)'
