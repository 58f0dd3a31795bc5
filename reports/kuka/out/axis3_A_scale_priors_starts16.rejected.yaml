# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 3.3508227098361774  # kg m^2
    b_load: 3.007818225285746e-80  # N m s/rad
    g_load: 4.269669701326998e-56  # N m
    k_s: 838163.6866331437  # N m/rad
    k_d: 2964.3985962603124  # N m s/rad
    J_motor: 0.09064880867615642  # kg m^2
    b_motor: 0.012758107043094007  # N m s/rad
    tau_c_motor: 3.150116960423727  # N m
  uncertainty:  # 1-sigma
    J_load: 3.831590430172113
    b_load: 47.256901331051864
    g_load: 113.17155618621702
    k_s: 957830.3039957549
    k_d: 3413.239792731614
    J_motor: 0.00797583425110683
    b_motor: 0.0066321447605670455
    tau_c_motor: 0.3305957426537743
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [14.681085224586516, 2.117949312940841, 8.029488360454454, 3588617.2450436098, 12852.233025449175, 0.0016486485061500025, 5.470137077658702e-05, 0.028852347511606594]
    - [2.117949312940841, 2233.2147234127715, 2188.04254529017, 920018.7658638112, 5626.312083410575, 0.07337142742220742, -0.06942820596399826, 2.071421929477311]
    - [8.029488360454454, 2188.04254529017, 12807.801129610074, 5239280.068716746, 37068.82639824982, 0.489887326970747, -0.2576590868339767, 10.39886876567541]
    - [3588617.2450436098, 920018.7658638112, 5239280.068716746, 917438891252.6003, 3165690065.145565, -140.1810124934883, -226.27459022570378, -1725.6143465112611]
    - [12852.233025449175, 5626.312083410575, 37068.82639824982, 3165690065.145565, 11650205.882686552, 2.0983721777688276, -2.1959651182473343, 82.82030809717443]
    - [0.0016486485061500025, 0.07337142742220742, 0.489887326970747, -140.1810124934883, 2.0983721777688276, 6.361393200112886e-05, -7.349537872728735e-06, 0.0006710773972982069]
    - [5.470137077658702e-05, -0.06942820596399826, -0.2576590868339767, -226.27459022570378, -2.1959651182473343, -7.349537872728735e-06, 4.398534412511692e-05, -0.0010195354422210445]
    - [0.028852347511606594, 2.071421929477311, 10.39886876567541, -1725.6143465112611, 82.82030809717443, 0.0006710773972982069, -0.0010195354422210445, 0.10929354506080055]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181199432e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 94.23781611917597, b_load: 3.3626190685357624, g_load: 0, k_s: 1222737.1798974904, k_d: -541.4961482736256, J_motor: 0.02159575222623482, b_motor: 0.015249759243381737, tau_c_motor: 2.29574926278648, tau_sensor_offset: 0, q_load_offset: 6.318100922492312e-05, tau_load_bias: -2844.5774246457463}, sigma: {J_load: 9.280970961763503, b_load: 18.10581343650301, g_load: 0, k_s: 33842.16843770431, k_d: 1460.4094210703597, J_motor: 0.00045944144569738996, b_motor: 0.0006399040421841952, tau_c_motor: 0.03741645263846339, tau_sensor_offset: 0, q_load_offset: 6.608875298989026e-05, tau_load_bias: 7.593102637745694}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 2474, initial_cost: 8507027387.869394, final_cost: 6503.358480953482, measurement_residuals: 5002, residual_rms_sigma: 256.7093, loss: none, rk4_substeps: 1, step_stiffness: 17.002255107722572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 124, bandwidth_s: 0.496, score_rho: 0.7247, sigma_over_white: {J_load: 0.993, b_load: 1.459, g_load: 4.693, k_s: 1.006, k_d: 1.009, J_motor: 5.241, b_motor: 6.185, tau_c_motor: 6.9, q_load_offset: 1.007, tau_load_bias: 8.059}}
    noise_sigma: {q_load: 0.00031589048529983524, q_motor: 0.07515761458160718, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655014003662e-06, q_motor: 0.00023643922605824408}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0117, 0.0185, 0.9778, 0.9827, 0.0539, 0.0022, 0.0228, 0, 0.9768, -0.0115]
      - [0.0117, 1, 0.4091, 0.0203, 0.0349, 0.1947, -0.2215, 0.1326, 0, 0.0241, 0.1886]
      - [0.0185, 0.4091, 1, 0.0483, 0.096, 0.5427, -0.3433, 0.2779, 0, 0.0567, 0.535]
      - [0.9778, 0.0203, 0.0483, 1, 0.9683, -0.0183, -0.0356, -0.0054, 0, 0.9997, 0.0302]
      - [0.9827, 0.0349, 0.096, 0.9683, 1, 0.0771, -0.097, 0.0734, 0, 0.9678, 0.0387]
      - [0.0539, 0.1947, 0.5427, -0.0183, 0.0771, 1, -0.1389, 0.2545, 0, -0.0109, 0.3181]
      - [0.0022, -0.2215, -0.3433, -0.0356, -0.097, -0.1389, 1, -0.465, 0, -0.0438, -0.3463]
      - [0.0228, 0.1326, 0.2779, -0.0054, 0.0734, 0.2545, -0.465, 1, 0, 0.0143, 0.7259]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9768, 0.0241, 0.0567, 0.9997, 0.9678, -0.0109, -0.0438, 0.0143, 0, 1, 0.0542]
      - [-0.0115, 0.1886, 0.535, 0.0302, 0.0387, 0.3181, -0.3463, 0.7259, 0, 0.0542, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0011424990042974176, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.004057287322047094, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2972.940841092256, sigma: 91.26458370885778, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 957830.3039957549, posterior_sigma_log: 1.1427723716393694, posterior_over_prior_sigma: 0.71004439674908}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 3413.239792731614, posterior_sigma_log: 1.151410541429054, posterior_over_prior_sigma: 0.5917079686274481}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.004057287322047094, posterior_over_prior_sigma: 0.40572873220470945}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.71 k_s + 0.71 q_load_offset: eigenvalue 2.4e-09 of the largest without the priors); the prior on k_s, q_load_offset decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.71 k_s + 0.71 q_load_offset: eigenvalue 2.4e-09 of the largest without the priors); the prior on k_s, q_load_offset decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 0
      records:
        - {start: 1, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 9, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 22.9856, rmse: 0.00947546915233862, white: false, lags_outside: 20}, q_motor: {fit_percent: 20.344, rmse: 2.3924173886086506, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 500402
      non_finite_evaluations: 11
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000}
        - {stage: 're-solve 1', termination: converged, iterations: 474}
      equation_error_condition_number: 56.33901949956586
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s, q_load_offset are not identifiable from this log: the data alone do not see them (the scaled combination 0.71 k_s + 0.71 q_load_offset: eigenvalue 2.4e-09 of the largest without the priors); the prior on k_s, q_load_offset decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
