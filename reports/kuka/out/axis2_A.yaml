# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 20.656426386084938  # kg m^2
    b_load: 1428.5814985749819  # N m s/rad
    g_load: 389.5050431823435  # N m
    k_s: 338024.4700373691  # N m/rad
    k_d: 3120.978384398041  # N m s/rad
    J_motor: 0.029084118032038024  # kg m^2
    b_motor: 0.03209960693500005  # N m s/rad
    tau_c_motor: 1.7017895194087056  # N m
  uncertainty:  # 1-sigma
    J_load: 53.30152136809938
    b_load: 815.347619017259
    g_load: 219.28124468594515
    k_s: 235827.15358882942
    k_d: 7616.928884935585
    J_motor: 0.0008821523732249701
    b_motor: 0.011288225737222681
    tau_c_motor: 0.15978132209659415
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [2841.052180153955, -9739.799775694979, 9259.234598969684, 3320262.3088148828, 232634.30698860332, 0.011554058246784153, 0.07130353699182554, -0.4087985081234943]
    - [-9739.799775694979, 664791.7398371134, -55572.495005072735, 147834274.5671258, 1380056.9460300126, 0.04940453493019417, -8.95305969243919, -11.29407615189279]
    - [9259.234598969684, -55572.495005072735, 48084.264271017346, -1661211.551814334, 616951.3848631278, 0.08861709015285615, 0.8226840646525315, -14.831071877284753]
    - [3320262.3088148828, 147834274.5671258, -1661211.551814334, 55614446369.80934, 1211949725.9453773, 15.0663553634316, -2290.569903677719, -4648.112513875299]
    - [232634.30698860332, 1380056.9460300126, 616951.3848631278, 1211949725.9453773, 58017605.63816606, 2.563629156974427, -29.85392295621815, -292.11865979352365]
    - [0.011554058246784153, 0.04940453493019417, 0.08861709015285615, 15.0663553634316, 2.563629156974427, 7.78192809586447e-07, -1.6317888982116618e-07, -1.3780552247316402e-05]
    - [0.07130353699182554, -8.95305969243919, 0.8226840646525315, -2290.569903677719, -29.85392295621815, -1.6317888982116618e-07, 0.00012742404029449656, -3.775516312455816e-05]
    - [-0.4087985081234943, -11.29407615189279, -14.831071877284753, -4648.112513875299, -292.11865979352365, -1.3780552247316402e-05, -3.775516312455816e-05, 0.025530070890935563]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 1627, initial_cost: 505595114.8694927, final_cost: 6740.585254953378, measurement_residuals: 5002, residual_rms_sigma: 275.4798, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.971, sigma_over_white: {J_load: 4.188, b_load: 4.561, g_load: 6.745, k_s: 5.659, k_d: 4.056, J_motor: 4.071, b_motor: 4.661, tau_c_motor: 5.251, q_load_offset: 5.87, tau_load_bias: 6.448}}
    noise_sigma: {q_load: 0.001039541174402469, q_motor: 0.10719445178203783, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.2241, 0.7922, 0.2641, 0.573, 0.2457, 0.1185, -0.048, 0, 0.2364, -0.4371]
      - [-0.2241, 1, -0.3108, 0.7688, 0.2222, 0.0687, -0.9728, -0.0867, 0, 0.7746, -0.1352]
      - [0.7922, -0.3108, 1, -0.0321, 0.3694, 0.4581, 0.3324, -0.4233, 0, -0.0636, -0.6771]
      - [0.2641, 0.7688, -0.0321, 1, 0.6747, 0.0724, -0.8604, -0.1234, 0, 0.9988, -0.2887]
      - [0.573, 0.2222, 0.3694, 0.6747, 1, 0.3815, -0.3472, -0.24, 0, 0.6698, -0.4051]
      - [0.2457, 0.0687, 0.4581, 0.0724, 0.3815, 1, -0.0164, -0.0978, 0, 0.0688, -0.0972]
      - [0.1185, -0.9728, 0.3324, -0.8604, -0.3472, -0.0164, 1, -0.0209, 0, -0.8669, 0.0757]
      - [-0.048, -0.0867, -0.4233, -0.1234, -0.24, -0.0978, -0.0209, 1, 0, -0.1195, 0.8435]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.2364, 0.7746, -0.0636, 0.9988, 0.6698, 0.0688, -0.8669, -0.1195, 0, 1, -0.2649]
      - [-0.4371, -0.1352, -0.6771, -0.2887, -0.4051, -0.0972, 0.0757, 0.8435, 0, -0.2649, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005061476367930735, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.003609194450495449, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1750.7164032398089, sigma: 45.947284633796954, estimated: true}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 58.3009, rmse: 0.010513822296878052, white: false, lags_outside: 20}, q_motor: {fit_percent: 58.771, rmse: 2.7201258952327994, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 311900
      non_finite_evaluations: 5
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 593, initial_cost: 505595114.8694927, final_cost: 84294093.44043398, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 23809541662.365242, final_cost: 751885907.3470421, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 34, initial_cost: 11071.39383495346, final_cost: 6740.585254953378, weights: residuals}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
