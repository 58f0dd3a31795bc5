# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.209827824152232  # kg m^2
    b_load: 2.1040062742864283  # N m s/rad
    g_load: 0.8647656256038478  # N m
    k_s: 99879.58242872362  # N m/rad
    k_d: 6.626041207588019  # N m s/rad
    J_motor: 0.024511607500340656  # kg m^2
    b_motor: 0.02923754532742872  # N m s/rad
    tau_c_motor: 2.0799822984604717  # N m
  uncertainty:  # 1-sigma
    J_load: 2.496212448084457
    b_load: 8.310299212429646
    g_load: 26.218523590588443
    k_s: 59239.00307561798
    k_d: 7.499357335731476
    J_motor: 0.001087357437008254
    b_motor: 0.0016973744904541736
    tau_c_motor: 0.09776105337256126
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [6.231076585971798, 8.85478436552581, -16.98359729982612, 147864.24817919504, 3.7153853441194657, -0.0009959957208475773, -0.00010486903693907989, -0.0069673789430555735]
    - [8.85478436552581, 69.06107300010879, -47.05600194097129, 210109.62332505133, -44.39263101982254, -0.002452177932501092, -0.001483847711475633, 0.03213543833145768]
    - [-16.98359729982612, -47.05600194097129, 687.4109792702427, -412008.6327077959, 31.566388763392773, 0.02365691859357466, -0.01288109467301289, 0.6254679611008862]
    - [147864.24817919504, 210109.62332505133, -412008.6327077959, 3509259485.393076, 86996.49512087084, -23.984205019910686, -2.22126807446409, -180.93077537743744]
    - [3.7153853441194657, -44.39263101982254, 31.566388763392773, 86996.49512087084, 56.2403604489895, 0.001140556244290325, -0.0001728425785398383, 0.03853906998520273]
    - [-0.0009959957208475773, -0.002452177932501092, 0.02365691859357466, -23.984205019910686, 0.001140556244290325, 1.1823461958171592e-06, -3.5325013152765686e-07, 2.6899669417200323e-05]
    - [-0.00010486903693907989, -0.001483847711475633, -0.01288109467301289, -2.22126807446409, -0.0001728425785398383, -3.5325013152765686e-07, 2.8810801608445654e-06, -0.00014505590914001457]
    - [-0.0069673789430555735, 0.03213543833145768, 0.6254679611008862, -180.93077537743744, 0.03853906998520273, 2.6899669417200323e-05, -0.00014505590914001457, 0.009557223556512772]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 429, initial_cost: 894809076.9724219, final_cost: 4883.701923152721, measurement_residuals: 5002, residual_rms_sigma: 343.5696, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 44, bandwidth_s: 0.176, score_rho: 0.8632, sigma_over_white: {J_load: 1.931, b_load: 0.845, g_load: 1.193, k_s: 1.936, k_d: 0.8, J_motor: 5.631, b_motor: 2.295, tau_c_motor: 2.741, q_load_offset: 1.94, tau_load_bias: 2.484}}
    noise_sigma: {q_load: 0.001002780604533054, q_motor: 0.13882255800719148, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.4269, -0.2595, 0.9999, 0.1985, -0.3669, -0.0248, -0.0286, 0, 0.9999, 0.7549]
      - [0.4269, 1, -0.216, 0.4268, -0.7123, -0.2714, -0.1052, 0.0396, 0, 0.4273, 0.3929]
      - [-0.2595, -0.216, 1, -0.2653, 0.1605, 0.8298, -0.2894, 0.244, 0, -0.2659, -0.345]
      - [0.9999, 0.4268, -0.2653, 1, 0.1958, -0.3723, -0.0221, -0.0312, 0, 1, 0.7559]
      - [0.1985, -0.7123, 0.1605, 0.1958, 1, 0.1399, -0.0136, 0.0526, 0, 0.1954, 0.0786]
      - [-0.3669, -0.2714, 0.8298, -0.3723, 0.1399, 1, -0.1914, 0.2531, 0, -0.3731, -0.4357]
      - [-0.0248, -0.1052, -0.2894, -0.0221, -0.0136, -0.1914, 1, -0.8742, 0, -0.0229, -0.1159]
      - [-0.0286, 0.0396, 0.244, -0.0312, 0.0526, 0.2531, -0.8742, 1, 0, -0.0304, 0.084]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9999, 0.4273, -0.2659, 1, 0.1954, -0.3731, -0.0229, -0.0304, 0, 1, 0.7586]
      - [0.7549, 0.3929, -0.345, 0.7559, 0.0786, -0.4357, -0.1159, 0.084, 0, 0.7586, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.02336218104370848, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.014043167352932526, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2353.5795533613887, sigma: 9.179559170111164, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 59239.00307561798, posterior_sigma_log: 0.5931042324680552, posterior_over_prior_sigma: 0.3685163794675679}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 7.499357335731476, posterior_sigma_log: 1.13180058813147, posterior_over_prior_sigma: 0.5816304461338715}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.014043167352932526, posterior_over_prior_sigma: 1.4043167352932526}
    not_identifiable:
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.97 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 41.6371, rmse: 0.009764239239360362, white: false, lags_outside: 20}, q_motor: {fit_percent: 40.635, rmse: 2.6070076598851397, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 142163
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 365}
        - {stage: 'full segments', termination: converged, iterations: 41}
        - {stage: 're-solve 1', termination: converged, iterations: 23}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'q_load_offset is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 1.97 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
