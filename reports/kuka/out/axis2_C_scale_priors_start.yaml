# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1482.5351643674176  # kg m^2
    b_load: 8.867299277100399e-77  # N m s/rad
    g_load: 9681.68423037607  # N m
    k_s: 9492143.656651909  # N m/rad
    k_d: 48578.19925915572  # N m s/rad
    J_motor: 0.05283633625835228  # kg m^2
    b_motor: 0.030773205678022872  # N m s/rad
    tau_c_motor: 2.044746451281897  # N m
  uncertainty:  # 1-sigma
    J_load: 276.0621769097303
    b_load: 1005.3411869498001
    g_load: 1347.40683799495
    k_s: 2438942.873105887
    k_d: 19608.531461954328
    J_motor: 0.005028333899113804
    b_motor: 0.014513859565522284
    tau_c_motor: 0.12429726407846692
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [76210.32552013922, 21602.665351308264, 265720.98979215854, 627174639.0917969, 4584156.05892098, 0.17904461636412444, -0.41181866614300106, 4.73132890969125]
    - [21602.665351308264, 1010710.9021776328, 152208.76071100478, 59638482.941002674, 68477.17256515691, 0.39445239915733277, -14.230311261215801, -12.209285670080376]
    - [265720.98979215854, 152208.76071100478, 1815505.1870755493, 2114803296.0166326, 15851069.955505097, 5.094466015794213, -3.009500182965667, 79.04117119248589]
    - [627174639.0917969, 59638482.941002674, 2114803296.0166326, 5948442338273.997, 45496001295.85395, 1456.243852423445, -2064.4671610642395, 34204.86727359539]
    - [4584156.05892098, 68477.17256515691, 15851069.955505097, 45496001295.85395, 384494506.0944528, 13.739877617858351, -7.466743025711956, 124.13835386498567]
    - [0.17904461636412444, 0.39445239915733277, 5.094466015794213, 1456.243852423445, 13.739877617858351, 2.5284141800977024e-05, -9.36009747399613e-06, 0.00031632378838548756]
    - [-0.41181866614300106, -14.230311261215801, -3.009500182965667, -2064.4671610642395, -7.466743025711956, -9.36009747399613e-06, 0.00021065211948770272, -7.522151172759712e-05]
    - [4.73132890969125, -12.209285670080376, 79.04117119248589, 34204.86727359539, 124.13835386498567, 0.00031632378838548756, -7.522151172759712e-05, 0.015449809857392144]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 750, initial_cost: 4169541798.360546, final_cost: 8182.419807497031, measurement_residuals: 5002, residual_rms_sigma: 158.3783, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 112, bandwidth_s: 0.448, score_rho: 0.9606, sigma_over_white: {J_load: 3.715, b_load: 2.568, g_load: 9.233, k_s: 4.757, k_d: 4.128, J_motor: 4.588, b_motor: 2.635, tau_c_motor: 3.595, q_load_offset: 4.586, tau_load_bias: 4.94}}
    noise_sigma: {q_load: 0.00024345080813003593, q_motor: 0.059064929171952774, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0778, 0.7144, 0.9315, 0.8469, 0.129, -0.1028, 0.1379, 0, 0.9049, 0.1452]
      - [0.0778, 1, 0.1124, 0.0243, 0.0035, 0.078, -0.9753, -0.0977, 0, -0.0515, -0.2592]
      - [0.7144, 0.1124, 1, 0.6435, 0.5999, 0.7519, -0.1539, 0.4719, 0, 0.6633, 0.0161]
      - [0.9315, 0.0243, 0.6435, 1, 0.9513, 0.1187, -0.0583, 0.1128, 0, 0.9725, 0.193]
      - [0.8469, 0.0035, 0.5999, 0.9513, 1, 0.1394, -0.0262, 0.0509, 0, 0.9287, 0.1539]
      - [0.129, 0.078, 0.7519, 0.1187, 0.1394, 1, -0.1283, 0.5061, 0, 0.1348, -0.1742]
      - [-0.1028, -0.9753, -0.1539, -0.0583, -0.0262, -0.1283, 1, -0.0417, 0, 0.0153, 0.1199]
      - [0.1379, -0.0977, 0.4719, 0.1128, 0.0509, 0.5061, -0.0417, 1, 0, 0.1734, 0.2509]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9049, -0.0515, 0.6633, 0.9725, 0.9287, 0.1348, 0.0153, 0.1734, 0, 1, 0.2903]
      - [0.1452, -0.2592, 0.0161, 0.193, 0.1539, -0.1742, 0.1199, 0.2509, 0, 0.2903, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -1.7878521056943314e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 6.947773524239848e-05, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2262.1887523083037, sigma: 31.49993520274769, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 2438942.873105887, posterior_sigma_log: 0.25694331663393266, posterior_over_prior_sigma: 0.15964785882627416}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 19608.531461954328, posterior_sigma_log: 0.40364879227709605, posterior_over_prior_sigma: 0.2074344452507515}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 6.947773524239848e-05, posterior_over_prior_sigma: 0.0069477735242398485}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 64.6237, rmse: 0.0059185311898274405, white: false, lags_outside: 20}, q_motor: {fit_percent: 63.91, rmse: 1.5848913836063514, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 87154
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 83}
        - {stage: 'full segments', termination: converged, iterations: 204}
        - {stage: 're-solve 1', termination: converged, iterations: 463}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
