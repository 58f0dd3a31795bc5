# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1956.153199506999  # kg m^2
    b_load: 3.717100144978682e-82  # N m s/rad
    g_load: 3700.455440086433  # N m
    k_s: 771319.1194201749  # N m/rad
    k_d: 19989.422243421897  # N m s/rad
    J_motor: 0.02485242849891798  # kg m^2
    b_motor: 0.030724635692080633  # N m s/rad
    tau_c_motor: 1.7872917201815575  # N m
  uncertainty:  # 1-sigma
    J_load: 1545.7490632035258
    g_load: 4896.041690067438
    k_s: 994122.5483310479
    k_d: 74144.95525660047
    J_motor: 0.02583111960087693
    b_motor: 0.028417183751178677
    tau_c_motor: 1.4503985649179656
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 847, initial_cost: 44595631795.77413, final_cost: 6202.821256317146, measurement_residuals: 5002, residual_rms_sigma: 157.2055, loss: none, rk4_substeps: 1, step_stiffness: 131.29131868719693}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.984, sigma_over_white: {J_load: 48.494, g_load: 82.73, k_s: 84.584, k_d: 184.003, J_motor: 75.977, b_motor: 47.036, tau_c_motor: 35.298, q_load_offset: 50.697, tau_load_bias: 52.568}}
    noise_sigma: {q_load: 0.0008037504346891718, q_motor: 0.04897784740984238, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.8607, -0.0787, 0.7278, -0.9311, -0.0818, 0.0334, 0, -0.2216, -0.3917]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.8607, 0, 1, -0.2091, 0.8547, -0.7462, -0.005, -0.062, 0, -0.4649, -0.7177]
      - [-0.0787, 0, -0.2091, 1, -0.1157, -0.0362, -0.2086, 0.3362, 0, 0.8811, 0.4044]
      - [0.7278, 0, 0.8547, -0.1157, 1, -0.552, -0.2048, -0.1331, 0, -0.4515, -0.8049]
      - [-0.9311, 0, -0.7462, -0.0362, -0.552, 1, 0.1598, -0.122, 0, 0.0898, 0.1801]
      - [-0.0818, 0, -0.005, -0.2086, -0.2048, 0.1598, 1, -0.2868, 0, -0.1449, 0.0132]
      - [0.0334, 0, -0.062, 0.3362, -0.1331, -0.122, -0.2868, 1, 0, 0.3273, 0.1506]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.2216, 0, -0.4649, 0.8811, -0.4515, 0.0898, -0.1449, 0.3273, 0, 1, 0.7339]
      - [-0.3917, 0, -0.7177, 0.4044, -0.8049, 0.1801, 0.0132, 0.1506, 0, 0.7339, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00236507797414712, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0019227233810706567, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2399.561419758843, sigma: 669.76028791743, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 994122.5483310479, posterior_sigma_log: 1.288860243835731, posterior_over_prior_sigma: 0.8008138952601593}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 74144.95525660047, posterior_sigma_log: 3.7092095185992697, posterior_over_prior_sigma: 1.9061566231102658}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0019227233810706567, posterior_over_prior_sigma: 0.19227233810706568}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 15
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 286.5197328094794, degrees_of_freedom: 3.16685068293618, threshold: 8.102041023955927}
      records:
        - {start: 1, outcome: plant, objective: 461750567.7343136, statistic: 75.22910407837276, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 736323114.7382957, statistic: 177.0546959252495, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 584119910.3278301, statistic: 249.6228360806625, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 716285862.7063884, statistic: 144.04668284204436, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 229706461.88206443, statistic: 125.2838936549835, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 411956947.0132938, statistic: 63.2514341969353, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 305718570.5457657, statistic: 34.534372592260375, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 287335016.6475, statistic: 36.37206163015157, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 307009969.9456868, statistic: 36.525388713732816, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 106132547.01548232, statistic: 0, in_set: true, same_as_best: true}
        - {start: 16, outcome: plant, objective: 263478439.81167445, statistic: 371.3018466224675, in_set: false, same_as_best: false}
      widened: {}
    jackknife:
      blocks: 10
      t_quantile: 2.262157162798246
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [1112.255203453079, 1963.0059296757636, 1987.2177158753188, 1499.9152930576583, 2375.7247538098254, 1835.4940666113923, 1450.9043632801656, 1933.6175224906783, 1944.7962568252253, 1964.861955970344]
        g_load: [2708.437472237084, 3683.788733470173, 3598.843751772675, 3043.6173413883016, 4015.206843485123, 3036.7266201791304, 1417.440782004777, 2088.7077804496116, 3823.132874352496, 3120.363532861322]
        k_s: [773696.8322589517, 771204.4745078892, 763363.8247679542, 779781.0825341825, 771535.03334043, 772118.8375846478, 769023.6790080565, 2211768.85706177, 771173.3442167804, 1303851.325644839]
        k_d: [68474.26109313536, 20197.572135562383, 21561.72777995323, 36534.778156234184, 30047.19947242664, 21334.520129068125, 64289.69300586873, 135744.24895020603, 20185.63660331301, 162300.03135730122]
        J_motor: [0.02491145155834219, 0.025137814830092257, 0.018693988195184676, 0.021606991151884383, 0.022626688224164998, 0.018979042782769316, 0.017721559600061998, 0.012051872057278366, 0.025085396792869818, 0.018711347467844176]
        b_motor: [0.0318301416058567, 0.03108947194147991, 0.035819243906123524, 0.019416524465641193, 0.030586236547743728, 0.028672559519276355, 0.022448031703342627, 0.01927044008975905, 0.03091579375791169, 0.02067265971828802]
        tau_c_motor: [1.7371829303494895, 1.7991007915827495, 1.904971593239789, 2.762663407387819, 1.7936505558619875, 1.9484457101493042, 2.468278080203467, 2.3836360691712675, 1.7912033284611184, 2.6667964438976695]
        q_load_offset: [-0.00242244113685645, -0.0023383582629520677, -0.002377178236366416, -0.0024487138415214497, -0.0024182986851543904, -0.002464237424022652, -0.0022586553237095297, -0.0008679472221036509, -0.0022739470064912374, -0.0014713466977237706]
        tau_load_bias: [-2301.0942122758897, -2382.5011128579563, -2386.9076586508068, -2421.997441777505, -2357.332230771277, -2341.924165378596, -1929.6371031244596, -2037.390352195906, -2398.797075917982, -2319.488164583816]
      intervals_95:
        J_load: [415.69273589529473, 9205.201365138368]
        g_load: [276.704887740985, 49487.27352038401]
        k_s: [61678.54338383705, 9645707.426661069]
        k_d: [13.914171711517067, 28717268.257877808]
        J_motor: [0.003240638827881221, 0.1905930389341335]
        b_motor: [0.0050141445417702536, 0.18826805460972873]
        tau_c_motor: [0.36427326659879744, 8.769272922099454]
        q_load_offset: [-0.0061336158010456086, 0.0014034598527513688]
        tau_load_bias: [-3712.2915840770056, -1086.8312554406805]
      in_p: []
      widened:
        J_load: {interval: [415.69273589529473, 9205.201365138368], sigma_factor: 3.0321522075111744}
        g_load: {interval: [276.704887740985, 49487.27352038401], sigma_factor: 9.018541778227842}
        k_s: {interval: [61678.54338383705, 9645707.426661069], sigma_factor: 8.408112653361957}
        k_d: {interval: [13.914171711517067, 28717268.257877808], sigma_factor: 36.05842443843872}
        J_motor: {interval: [0.003240638827881221, 0.1905930389341335], sigma_factor: 12.168687140994663}
        b_motor: {interval: [0.0050141445417702536, 0.18826805460972873], sigma_factor: 9.216155134819187}
        tau_c_motor: {interval: [0.36427326659879744, 8.769272922099454], sigma_factor: 7.91873545603794}
        q_load_offset: {interval: [-0.0061336158010456086, 0.0014034598527513688], sigma_factor: 6.478717828684527}
        tau_load_bias: {interval: [-3712.2915840770056, -1086.8312554406805], sigma_factor: 6.315429336745306}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 67.1824, rmse: 0.008274474864599951, white: false, lags_outside: 20}, q_motor: {fit_percent: 67.3899, rmse: 2.1514843906362424, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 212544
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 480}
        - {stage: 'full segments', termination: converged, iterations: 313}
        - {stage: 're-solve 1', termination: converged, iterations: 54}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [277, 4.95e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [6.17e+04, 9.65e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [13.9, 2.87e+07] spans more than a factor 100; the log''s blocks do not determine it'
