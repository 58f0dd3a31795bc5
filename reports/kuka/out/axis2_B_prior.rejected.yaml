# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 449.5203443738004  # kg m^2
    b_load: 1.8518999473828147e-29  # N m s/rad
    g_load: 21921.46956159164  # N m
    k_s: 50940844.18248921  # N m/rad
    k_d: 1.0862903998645739e-11  # N m s/rad
    J_motor: 0.21589708944347952  # kg m^2
    b_motor: 0.012813551458970803  # N m s/rad
    tau_c_motor: 3.4397373205436277  # N m
  uncertainty:  # 1-sigma
    J_load: 41.809973515351146
    b_load: 7519.898657198371
    g_load: 1863.4065611850176
    k_s: 4602049.018512139
    k_d: 7260.4902990649625
    J_motor: 0.017780652353971388
    b_motor: 0.10668423736821869
    tau_c_motor: 0.4208872668694688
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [1748.0738853543644, 8491.767921519511, 17570.170548185324, 190997204.47901392, 10977.236460866721, -0.04459804456096223, -0.07505849061936713, -1.0515462003205498]
    - [8491.767921519511, 56548875.814533874, -2789616.3710851897, 2083091381.8052025, -50470064.98218063, -16.950604062663714, -795.8912576957391, -478.4537280716057]
    - [17570.170548185324, -2789616.3710851897, 3472284.0122673726, 2077557189.5289793, 2422468.6297559114, 29.682451995337253, 35.877149037848085, -85.05109627426694]
    - [190997204.47901392, 2083091381.8052025, 2077557189.5289793, 21178855168788.54, 743648570.9568434, -3208.2183255430427, -23660.136846408946, -236483.89723748973]
    - [10977.236460866721, -50470064.98218063, 2422468.6297559114, 743648570.9568434, 52714719.382816434, 16.210698208863896, 720.8204704848563, -390.77121120725246]
    - [-0.04459804456096223, -16.950604062663714, 29.682451995337253, -3208.2183255430427, 16.210698208863896, 0.0003161515981327883, 0.00022780977427712336, -0.0011038680539035858]
    - [-0.07505849061936713, -795.8912576957391, 35.877149037848085, -23660.136846408946, 720.8204704848563, 0.00022780977427712336, 0.011381526502838428, 0.004658624875148133]
    - [-1.0515462003205498, -478.4537280716057, -85.05109627426694, -236483.89723748973, -390.77121120725246, -0.0011038680539035858, 0.004658624875148133, 0.17714609141285148]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: 0.0024009006020038813}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.0006764145949120175, applied: false, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 23.20144444425216, b_load: 0, g_load: 3290.1302927572406, k_s: -1748616.6242975732, k_d: 76.69143825764267, J_motor: 0.046951311415138856, b_motor: 0.042910920411949244, tau_c_motor: 1.0715731277562575, tau_sensor_offset: 0, q_load_offset: .nan}, sigma: {J_load: 22.05614054963834, b_load: 0, g_load: 153.35363986268942, k_s: 205654.92081438436, k_d: 2653.6067462075484, J_motor: 0.0011600071269479938, b_motor: 0.001963418576227227, tau_c_motor: 0.0954336326113117, tau_sensor_offset: 0, q_load_offset: .nan}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 347, initial_cost: 8554918037.397955, final_cost: 7014.604163604646, loss: none}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 84, bandwidth_s: 0.336, score_rho: 0.7039, sigma_over_white: {J_load: 2.015, b_load: 3.249, g_load: 6.802, k_s: 2.129, k_d: 2.382, J_motor: 7.339, b_motor: 3.294, tau_c_motor: 4.403, q_load_offset: 2.802}}
    noise_sigma: {q_load: 0.0003147405982533793, q_motor: 0.06677518914003729, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, 0.027, 0.2255, 0.9926, 0.0362, -0.06, -0.0168, -0.0598, 0, -0.6316]
      - [0.027, 1, -0.1991, 0.0602, -0.9244, -0.1268, -0.9921, -0.1512, 0, -0.0358]
      - [0.2255, -0.1991, 1, 0.2423, 0.1791, 0.8959, 0.1805, -0.1084, 0, -0.2117]
      - [0.9926, 0.0602, 0.2423, 1, 0.0223, -0.0392, -0.0482, -0.1221, 0, -0.6351]
      - [0.0362, -0.9244, 0.1791, 0.0223, 1, 0.1256, 0.9306, -0.1279, 0, 0.0886]
      - [-0.06, -0.1268, 0.8959, -0.0392, 0.1256, 1, 0.1201, -0.1475, 0, 0.0317]
      - [-0.0168, -0.9921, 0.1805, -0.0482, 0.9306, 0.1201, 1, 0.1038, 0, 0.0155]
      - [-0.0598, -0.1512, -0.1084, -0.1221, -0.1279, -0.1475, 0.1038, 1, 0, -0.0536]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [-0.6316, -0.0358, -0.2117, -0.6351, 0.0886, 0.0317, 0.0155, -0.0536, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -8.111121225452861e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 2.270342088735241e-05, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 4602049.018512139, posterior_over_prior_sigma: 2.0008908776139736}
    not_identifiable: []
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 24.1674, rmse: 0.10880433206921115, white: false, lags_outside: 20}, q_motor: {fit_percent: 24.1758, rmse: 29.08104487227731, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 85283
      non_finite_evaluations: 7
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: converged, iterations: 87}
        - {stage: 're-solve 1', termination: converged, iterations: 60}
      equation_error_condition_number: 3.1209659617405254
