# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 77.66841543548179  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 7214.4533658145065  # N m
    k_s: 732166.7473178621  # N m/rad
    k_d: 150.6704456301942  # N m s/rad
    J_motor: 0.06200000611339521  # kg m^2
    b_motor: 0.029393591632562926  # N m s/rad
    tau_c_motor: 2.086894346433069  # N m
  uncertainty:  # 1-sigma
    J_load: 574.3944364269352
    g_load: 14741.025326868286
    k_s: 4142513.765454366
    k_d: 2570.339422037845
    J_motor: 0.12807168832366966
    b_motor: 0.056535210076095625
    tau_c_motor: 1.3630100678670072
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1283, initial_cost: 1682540396.7846408, final_cost: 6603.464914853709, measurement_residuals: 5002, residual_rms_sigma: 189.7205, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9464, sigma_over_white: {J_load: 256.567, g_load: 113.229, k_s: 204.706, k_d: 46.599, J_motor: 209.38, b_motor: 73.089, tau_c_motor: 36.771, q_load_offset: 61.535, tau_load_bias: 43.028}}
    noise_sigma: {q_load: 0.0009815298833612245, q_motor: 0.057032023242704254, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.2912, 0.9999, 0.8136, 0.0544, 0.219, -0.1712, 0, 0.9913, 0.6429]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.2912, 0, 1, 0.2971, 0.1217, 0.9414, -0.2808, 0.6975, 0, 0.3229, -0.174]
      - [0.9999, 0, 0.2971, 1, 0.8126, 0.061, 0.2159, -0.1649, 0, 0.9913, 0.6392]
      - [0.8136, 0, 0.1217, 0.8126, 1, -0.0879, 0.2339, -0.2146, 0, 0.8056, 0.5789]
      - [0.0544, 0, 0.9414, 0.061, -0.0879, 1, -0.4749, 0.7256, 0, 0.0628, -0.3729]
      - [0.219, 0, -0.2808, 0.2159, 0.2339, -0.4749, 1, -0.4677, 0, 0.2596, -0.0023]
      - [-0.1712, 0, 0.6975, -0.1649, -0.2146, 0.7256, -0.4677, 1, 0, -0.137, -0.3089]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9913, 0, 0.3229, 0.9913, 0.8056, 0.0628, 0.2596, -0.137, 0, 1, 0.6593]
      - [0.6429, 0, -0.174, 0.6392, 0.5789, -0.3729, -0.0023, -0.3089, 0, 0.6593, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0030500329654401044, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.005739697423726464, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2328.3919683174913, sigma: 288.94102382791795, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 4142513.765454366, posterior_sigma_log: 5.657882962630559, posterior_over_prior_sigma: 3.515440340332001}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2570.339422037845, posterior_sigma_log: 17.059347049032368, posterior_over_prior_sigma: 8.766770170408032}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.005739697423726464, posterior_over_prior_sigma: 0.5739697423726464}
    not_identifiable: []
    jackknife:
      blocks: 5
      t_quantile: 2.776445105197695
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [77.91270239866887, 6934.722378772235, 46.81372430342362, 94.87045436361988, 3102.2724388093966]
        g_load: [2479.795186785368, 20920.714179354592, 5900.992644501497, 4693.896953425038, 9923.700293952352]
        k_s: [755329.8869322358, 14071148.488347407, 738018.4812037317, 907920.7847676273, 20664561.65023558]
        k_d: [556.1728751686031, 542627.5916213527, 292.7005529405936, 62414.64465756282, 908211.360175889]
        J_motor: [0.033321117129253834, 0.01643938669456305, 0.06775148767265397, 0.049068617922596806, 0.03175246270274837]
        b_motor: [0.03676473621781039, 0.05804007412453963, 0.008526596425427722, 0.017664395725439788, 0.03013083997461162]
        tau_c_motor: [1.5773520037142472, 2.7968616428020243, 2.140851807212741, 2.8659591292311206, 2.125831374120235]
        q_load_offset: [-0.002728251592589867, 5.9449994517913876e-05, -0.003335083130395084, -0.0022736415476134722, 0.00012260683717472555]
        tau_load_bias: [-2194.5579342869632, -2432.086066719958, -2353.481263744733, -2206.54535389672, -2239.6959412183246]
      intervals_95:
        J_load: [3.936346239855061e-05, 153248276.1597901]
        g_load: [131.5051884146503, 395789.23078987724]
        k_s: [11.182085145927589, 47939909138.79324]
        k_d: [4.537521624388517e-13, 5.003079889335105e+16]
        J_motor: [0.0010815735742564507, 3.5540816173358145]
        b_motor: [0.0006776942553236286, 1.2748864584211108]
        tau_c_motor: [0.5801580236485921, 7.506796141135941]
        q_load_offset: [-0.014299839915943973, 0.008199773985063765]
        tau_load_bias: [-2894.71637502021, -1762.0675616147726]
      in_p: []
      widened:
        J_load: {interval: [3.936346239855061e-05, 153248276.1597901], sigma_factor: 12.284063024997993}
        g_load: {interval: [131.5051884146503, 395789.23078987724], sigma_factor: 12.239063711009305}
        k_s: {interval: [11.182085145927589, 47939909138.79324], sigma_factor: 9.402683321767359}
        k_d: {interval: [4.537521624388517e-13, 5.003079889335105e+16], sigma_factor: 16.927554164110607}
        J_motor: {interval: [0.0010815735742564507, 3.5540816173358145], sigma_factor: 20.538151548731744}
        b_motor: {interval: [0.0006776942553236286, 1.2748864584211108], sigma_factor: 23.33081133691948}
        tau_c_motor: {interval: [0.5801580236485921, 7.506796141135941], sigma_factor: 12.563008455469744}
        q_load_offset: {interval: [-0.014299839915943973, 0.008199773985063765], sigma_factor: 2.7677503909386307}
        tau_load_bias: {interval: [-2894.71637502021, -1762.0675616147726], sigma_factor: 7.692126465010836}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 65.2715, rmse: 0.005810159625597143, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.6165, rmse: 1.553863516727518, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 226321
      non_finite_evaluations: 3
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 389}
        - {stage: 'full segments', termination: converged, iterations: 40}
        - {stage: 're-solve 1', termination: converged, iterations: 854}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [3.94e-05, 1.53e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [132, 3.96e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [11.2, 4.79e+10] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [4.54e-13, 5e+16] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [0.00108, 3.55] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_motor: its jackknife interval [0.000678, 1.27] spans more than a factor 100; the log''s blocks do not determine it'
