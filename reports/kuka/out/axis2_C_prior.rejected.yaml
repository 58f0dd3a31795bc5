# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.376487980424889  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 9.20377411120511  # N m
    k_s: 99887.97881906232  # N m/rad
    k_d: 314.232893329733  # N m s/rad
    J_motor: 0.025944529897377933  # kg m^2
    b_motor: 0.029422615777730265  # N m s/rad
    tau_c_motor: 2.0825137848673614  # N m
  uncertainty:  # 1-sigma
    J_load: 2.177759473052864
    g_load: 26.234036871896063
    k_s: 52456.88892809626
    k_d: 274.6643248038701
    J_motor: 0.001553717223380749
    b_motor: 0.0013639869918028367
    tau_c_motor: 0.06168146968000163
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 125, initial_cost: 3357796866.584385, final_cost: 6889.744475779556, measurement_residuals: 5002, residual_rms_sigma: 325.0866, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 53, bandwidth_s: 0.212, score_rho: 0.8824, sigma_over_white: {J_load: 1.604, g_load: 2.122, k_s: 1.742, k_d: 2.587, J_motor: 9.792, b_motor: 3.101, tau_c_motor: 4.33, q_load_offset: 1.741, tau_load_bias: 3.474}}
    noise_sigma: {q_load: 0.00043748091458101196, q_motor: 0.11146726619367442, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.4186, 0.9113, 0.7038, 0.0018, 0.1626, -0.2568, 0, 0.9111, -0.2263]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.4186, 0, 1, 0.6358, 0.6741, 0.5577, -0.2182, 0.1691, 0, 0.6358, -0.209]
      - [0.9113, 0, 0.6358, 1, 0.7168, 0.279, 0.0224, -0.0524, 0, 1, -0.2067]
      - [0.7038, 0, 0.6741, 0.7168, 1, 0.483, -0.1415, 0.1978, 0, 0.7169, -0.0939]
      - [0.0018, 0, 0.5577, 0.279, 0.483, 1, -0.5204, 0.808, 0, 0.2797, 0.1816]
      - [0.1626, 0, -0.2182, 0.0224, -0.1415, -0.5204, 1, -0.6593, 0, 0.0216, -0.2953]
      - [-0.2568, 0, 0.1691, -0.0524, 0.1978, 0.808, -0.6593, 1, 0, -0.0512, 0.4823]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9111, 0, 0.6358, 1, 0.7169, 0.2797, 0.0216, -0.0512, 0, 1, -0.2045]
      - [-0.2263, 0, -0.209, -0.2067, -0.0939, 0.1816, -0.2953, 0.4823, 0, -0.2045, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.023353173097252974, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.012370085026164834, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2354.1714104335933, sigma: 2.6267819868781954, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 52456.88892809626, posterior_over_prior_sigma: 0.022807343012215767}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 44.1171, rmse: 0.009349323957710369, white: false, lags_outside: 20}, q_motor: {fit_percent: 43.1489, rmse: 2.4966102626326814, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 27533
      non_finite_evaluations: 3
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 66}
        - {stage: 'full segments', termination: converged, iterations: 28}
        - {stage: 're-solve 1', termination: converged, iterations: 31}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
