# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 73.01632256026676  # kg m^2
    b_load: 87.62757957053907  # N m s/rad
    g_load: 1450.755283579074  # N m
    k_s: 342897.57150149357  # N m/rad
    k_d: 207.51244477464863  # N m s/rad
    J_motor: 0.036255125491074715  # kg m^2
    b_motor: 0.023548428232583463  # N m s/rad
    tau_c_motor: 2.299118113562059  # N m
  uncertainty:  # 1-sigma
    J_load: 132.87094300480183
    b_load: 287.76778658688903
    g_load: 1179.434483790728
    k_s: 141646.1644246416
    k_d: 2885.0124717302615
    J_motor: 0.01587423673584352
    b_motor: 0.010798085158853488
    tau_c_motor: 0.6001763035684116
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [17654.687494985294, -338.6162098714573, 81269.56752384723, 18748188.50180608, 238947.56304697652, -1.1279975340213426, 0.11036491863888871, -6.571580937838191]
    - [-338.6162098714573, 82810.29899711731, -19618.067646930296, 69056.6303899227, -431652.78971638327, 0.28538078617283336, -2.484427821664719, -20.70408972827932]
    - [81269.56752384723, -19618.067646930296, 1391065.7015547007, 84593270.48154053, 270849.9526364418, -0.23838289269779275, 5.128166099759286, -457.3995496605833]
    - [18748188.50180608, 69056.6303899227, 84593270.48154053, 20063635896.21261, 266622021.5503088, -1165.0938117478381, 80.21482803068034, -6308.105259149304]
    - [238947.56304697652, -431652.78971638327, 270849.9526364418, 266622021.5503088, 8323296.962039152, -13.167542559537177, 8.379581718915663, 465.1983190517545]
    - [-1.1279975340213426, 0.28538078617283336, -0.23838289269779275, -1165.0938117478381, -13.167542559537177, 0.00025199139194560403, -1.862113318064883e-05, -0.00015296548712632758]
    - [0.11036491863888871, -2.484427821664719, 5.128166099759286, 80.21482803068034, 8.379581718915663, -1.862113318064883e-05, 0.00011659864309785195, -0.0020497404029294654]
    - [-6.571580937838191, -20.70408972827932, -457.3995496605833, -6308.105259149304, 465.1983190517545, -0.00015296548712632758, -0.0020497404029294654, 0.3602115953650421]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 284, initial_cost: 352100816.66338253, final_cost: 6371.728065568223, measurement_residuals: 5002, residual_rms_sigma: 167.9225, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9646, sigma_over_white: {J_load: 49.286, b_load: 11.038, g_load: 37.345, k_s: 12.708, k_d: 31.448, J_motor: 90.798, b_motor: 20.411, tau_c_motor: 23.431, q_load_offset: 13.22, tau_load_bias: 16.571}}
    noise_sigma: {q_load: 0.0008512852625489776, q_motor: 0.06798910450007639, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.0089, 0.5186, 0.9961, 0.6233, -0.5348, 0.0769, -0.0824, 0, 0.9981, -0.1624]
      - [-0.0089, 1, -0.0578, 0.0017, -0.5199, 0.0625, -0.7995, -0.1199, 0, -0.007, 0.0736]
      - [0.5186, -0.0578, 1, 0.5064, 0.0796, -0.0127, 0.4027, -0.6462, 0, 0.5062, -0.8303]
      - [0.9961, 0.0017, 0.5064, 1, 0.6524, -0.5182, 0.0524, -0.0742, 0, 0.9951, -0.1678]
      - [0.6233, -0.5199, 0.0796, 0.6524, 1, -0.2875, 0.269, 0.2687, 0, 0.6223, 0.0907]
      - [-0.5348, 0.0625, -0.0127, -0.5182, -0.2875, 1, -0.1086, -0.0161, 0, -0.5423, -0.0049]
      - [0.0769, -0.7995, 0.4027, 0.0524, 0.269, -0.1086, 1, -0.3163, 0, 0.072, -0.3597]
      - [-0.0824, -0.1199, -0.6462, -0.0742, 0.2687, -0.0161, -0.3163, 1, 0, -0.0863, 0.628]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9981, -0.007, 0.5062, 0.9951, 0.6223, -0.5423, 0.072, -0.0863, 0, 1, -0.1452]
      - [-0.1624, 0.0736, -0.8303, -0.1678, 0.0907, -0.0049, -0.3597, 0.628, 0, -0.1452, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005082837985555859, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0021662446696537317, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1974.7618206070053, sigma: 112.34227359482654, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 141646.1644246416, posterior_sigma_log: 0.41308593643400776, posterior_over_prior_sigma: 0.2566647232817202}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2885.0124717302615, posterior_sigma_log: 13.902840742218066, posterior_over_prior_sigma: 7.144646811656499}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0021662446696537317, posterior_over_prior_sigma: 0.21662446696537316}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0.697 of its prior''s (posterior variance 0.589 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 5.72e+06 times the load encoder''s smallest step (1.8e-11 rad)'}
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
        J_load: [84.19194688636077, 76.37709410758978, 88.20895839011092, 85.92952301652532, 298.03033898532647]
        b_load: [2.3063383590336124e-23, 246.21574327372016, 29.321514693427673, 1.2332352537482453e-95, 3.316638842597128e-17]
        g_load: [1655.132244670585, 1513.4508652020936, 793.2605482147436, 1541.1377161269922, 1696.404580085209]
        k_s: [349045.35114507517, 343311.4972136477, 359480.6616781412, 347534.6469197727, 415712.39891619264]
        k_d: [6959.998777744642, 13275.452731860807, 50752.837174820634, 10174.16005063828, 174829.4470092506]
        J_motor: [0.034402716083500186, 0.036591329305827605, 0.026106550123423836, 0.03621888739976122, 0.033018590208772375]
        b_motor: [0.02689590077649225, 0.02639811144448596, 0.018088477938465436, 0.020053569082072523, 0.02196017941286656]
        tau_c_motor: [2.2519863548346146, 2.3227169999235184, 2.7136600345300685, 2.30944616197256, 2.5924229104179664]
        q_load_offset: [-0.00489548762827401, -0.005177520157876125, -0.005307459826529244, -0.005084455533522111, -0.004208084886450795]
        tau_load_bias: [-2038.9818603239307, -1955.9891812952028, -2012.111112731175, -1977.6439054450407, -2019.2820467428098]
      intervals_95:
        J_load: [2.0626399722733213, 2584.7377302346076]
        b_load: [0, 651.6524412808416]
        g_load: [294.8301782314256, 7138.6548875621975]
        k_s: [208921.3368005258, 562789.5472154856]
        k_d: [3.038835515380399e-10, 141703670759426.7]
        J_motor: [0.01536970780010093, 0.08552108741878253]
        b_motor: [0.009586012030685051, 0.057847671216150726]
        tau_c_motor: [1.3783330713134008, 3.8350266783283624]
        q_load_offset: [-0.0073854005977888266, -0.0027802753733228913]
        tau_load_bias: [-2194.952676852866, -1754.570964361145]
      in_p: ['b_load']
      widened:
        J_load: {interval: [2.0626399722733213, 2584.7377302346076], sigma_factor: 4.548693188849519}
        b_load: {interval: [0, 3661.275316613917], sigma_factor: 1.724491215204686}
        g_load: {interval: [294.8301782314256, 7138.6548875621975], sigma_factor: 8.716962145790047}
        k_d: {interval: [3.038835515380399e-10, 141703670759426.7], sigma_factor: 9.306995055487894}
        J_motor: {interval: [0.01536970780010093, 0.08552108741878253], sigma_factor: 21.081409190507916}
        b_motor: {interval: [0.009586012030685051, 0.057847671216150726], sigma_factor: 4.502474796557625}
        tau_c_motor: {interval: [1.3783330713134008, 3.8350266783283624], sigma_factor: 5.0666534544810835}
        tau_load_bias: {interval: [-2194.952676852866, -1754.570964361145], sigma_factor: 2.6137963041696985}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.5546, rmse: 0.006667817167369376, white: false, lags_outside: 20}, q_motor: {fit_percent: 72.7827, rmse: 1.7956914213575519, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 69524
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 159}
        - {stage: 'full segments', termination: converged, iterations: 33}
        - {stage: 're-solve 1', termination: converged, iterations: 92}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0.697 of its prior''s (posterior variance 0.589 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 5.72e+06 times the load encoder''s smallest step (1.8e-11 rad)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [2.06, 2.58e+03] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 652] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [3.04e-10, 1.42e+14] spans more than a factor 100; the log''s blocks do not determine it'
