# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2087.319719235436  # kg m^2
    b_load: 115.92058540823706  # N m s/rad
    g_load: 2062.685012290819  # N m
    k_s: 442271.05476295075  # N m/rad
    k_d: 6520.523732073709  # N m s/rad
    J_motor: 0.0329321090121959  # kg m^2
    b_motor: 0.0389924309708476  # N m s/rad
    tau_c_motor: 1.3329919398406125  # N m
  uncertainty:  # 1-sigma
    J_load: 5122.444086228038
    b_load: 1852.3005542259953
    g_load: 6321.514769618126
    k_s: 181488.0749665895
    k_d: 57447.75604823828
    J_motor: 0.017497381536444232
    b_motor: 0.03541591726336407
    tau_c_motor: 1.616639673435669
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [26239433.416532595, -900495.800822601, 12955910.999441389, 700115891.298356, 242219548.11820528, -78.04564798624021, 0.6634421293832635, -441.6777645239222]
    - [-900495.800822601, 3431017.343185929, -4851815.433558382, 77865056.57553601, -33429814.25416204, -0.17307421502377937, -46.710280935676906, 288.2463254991439]
    - [12955910.999441389, -4851815.433558382, 39961548.98250011, 464496233.59224707, 217223181.29591873, 4.64630630437268, 93.50979670258631, -1812.7658371935602]
    - [700115891.298356, 77865056.57553601, 464496233.59224707, 32937921355.078415, 8581464592.860614, -1925.7618149967252, -2400.4490204458566, 84308.5678366974]
    - [242219548.11820528, -33429814.25416204, 217223181.29591873, 8581464592.860614, 3300244674.977898, -629.1705652376336, -37.55114364479259, 22299.86196951141]
    - [-78.04564798624021, -0.17307421502377937, 4.64630630437268, -1925.7618149967252, -629.1705652376336, 0.0003061583606318995, 6.391398856536518e-05, 0.0008649748876458134]
    - [0.6634421293832635, -46.710280935676906, 93.50979670258631, -2400.4490204458566, -37.55114364479259, 6.391398856536518e-05, 0.0012542871956054496, -0.041759746101691385]
    - [-441.6777645239222, 288.2463254991439, -1812.7658371935602, 84308.5678366974, 22299.86196951141, 0.0008649748876458134, -0.041759746101691385, 2.6135238337261866]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.6765625156556133, b_load: 0.2235162609319683, g_load: -7.2780523885575, k_s: 18070.72905568065, k_d: -2.0461023188172067, J_motor: 0.040921996786258644, b_motor: 0.0340916375703502, tau_c_motor: 1.7145277801043086, tau_sensor_offset: 0, q_load_offset: -0.10728917852229834, tau_load_bias: -1938.2288741342231}, sigma: {J_load: 0.6548382357408009, b_load: 2.9882177512342083, g_load: 5.121398928353395, k_s: 8387.34477136905, k_d: 103.78259764736787, J_motor: 0.00021314234504044724, b_motor: 0.0004503939202071418, tau_c_motor: 0.022005281028375387, tau_sensor_offset: 0, q_load_offset: 0.00024323902761011436, tau_load_bias: 4.413349561182997}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 20330, initial_cost: 25100199314.78728, final_cost: 4480.223093833048, measurement_residuals: 5002, residual_rms_sigma: 71.4792, loss: none, rk4_substeps: 1, step_stiffness: 40.28236487258707}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9863, sigma_over_white: {J_load: 118.073, b_load: 40.166, g_load: 90.624, k_s: 29.279, k_d: 298.431, J_motor: 53.643, b_motor: 57.061, tau_c_motor: 65.719, q_load_offset: 23.591, tau_load_bias: 35.398}}
    noise_sigma: {q_load: 0.0007423757804270499, q_motor: 0.015493678179350217, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.0949, 0.4001, 0.7531, 0.8231, -0.8708, 0.0037, -0.0533, 0, 0.7281, -0.3057]
      - [-0.0949, 1, -0.4144, 0.2316, -0.3142, -0.0053, -0.712, 0.0963, 0, 0.1838, -0.2646]
      - [0.4001, -0.4144, 1, 0.4049, 0.5982, 0.042, 0.4177, -0.1774, 0, 0.4906, 0.2857]
      - [0.7531, 0.2316, 0.4049, 1, 0.8231, -0.6064, -0.3735, 0.2873, 0, 0.9911, -0.0888]
      - [0.8231, -0.3142, 0.5982, 0.8231, 1, -0.6259, -0.0185, 0.2401, 0, 0.8342, -0.0017]
      - [-0.8708, -0.0053, 0.042, -0.6064, -0.6259, 1, 0.1031, 0.0306, 0, -0.5419, 0.3001]
      - [0.0037, -0.712, 0.4177, -0.3735, -0.0185, 0.1031, 1, -0.7294, 0, -0.2974, 0.4037]
      - [-0.0533, 0.0963, -0.1774, 0.2873, 0.2401, 0.0306, -0.7294, 1, 0, 0.2409, -0.3068]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.7281, 0.1838, 0.4906, 0.9911, 0.8342, -0.5419, -0.2974, 0.2409, 0, 1, -0.0072]
      - [-0.3057, -0.2646, 0.2857, -0.0888, -0.0017, 0.3001, 0.4037, -0.3068, 0, -0.0072, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004390656883018138, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0014911682834248708, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1848.1877257775473, sigma: 234.6977564644308, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 181488.0749665895, posterior_sigma_log: 0.4103548559465729, posterior_over_prior_sigma: 0.2549678075657828}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 57447.75604823828, posterior_sigma_log: 8.810297824032041, posterior_over_prior_sigma: 4.527597447553887}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0014911682834248708, posterior_over_prior_sigma: 0.14911682834248707}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 3
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 224.5142840874693, degrees_of_freedom: 4.06327130904603, threshold: 9.590150296186785}
      records:
        - {start: 1, outcome: plant, objective: 162164339.60742217, statistic: 297.21681168898147, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 605677134.2110069, statistic: 1212.8656869242566, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 23529803.783851895, statistic: 0, in_set: true, same_as_best: true}
        - {start: 4, outcome: plant, objective: 155726245.34768516, statistic: 283.7808393553284, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 162728521.41801935, statistic: 298.73028119585257, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 216163938.89320174, statistic: 409.5192459854373, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 57607884.946518704, statistic: 75.3705904702987, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 64649755.91123386, statistic: 88.02607888175888, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 168061709.29736525, statistic: 309.3245240239853, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 171363476.71566626, statistic: 316.7054274912373, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 88919792.61533888, statistic: 92.09718526706082, in_set: false, same_as_best: false}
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
        J_load: [2493.805590270632, 1805.468215240228, 1598.3384563254301, 5539.269902083912, 1403.4267369415177, 470.48972351159307, 3095.8256679162996, 2423.145043395685, 643.4367949050095, 1917.9541769168604]
        b_load: [35.49604790130745, 4.906138030973496e-11, 85.76398609380749, 1780.9670573519638, 54.301921651219246, 9.64818871006165e-24, 4.289533541421582e-42, 0, 2.9712505906266283e-85, 10.522225280669614]
        g_load: [3417.7264896578354, 1329.2660007107218, 1979.6374294559803, 6739.188932724588, 854.687847320286, 754.8725663690603, 3917.9031206416603, 2262.244027716622, 674.4779387038373, 1353.2122470388133]
        k_s: [442997.71897162136, 500291.90326242504, 435462.0995328747, 512827.7322698351, 446982.9786849621, 445572.17920184025, 442628.35091775947, 507558.82065684826, 453288.8153318629, 590325.3861943432]
        k_d: [6379.388428643801, 118980.52318275851, 55349.46696471994, 476378.7285148568, 25158.729297298392, 24227.24244920679, 59910.65518873679, 464513.82627871213, 40732.68448515489, 40124.40447736905]
        J_motor: [0.037674148833683634, 0.028088209618445457, 0.037656806449724495, 0.035675903012203525, 0.039320717037064676, 0.03852087263394048, 0.035328327456265476, 0.027125021676720748, 0.038691753658201065, 0.0267564430313487]
        b_motor: [0.03530828245471582, 0.032490630368444025, 0.03158343867961059, 0.03378396872945373, 0.029290980209229444, 0.025987042054464622, 0.023667528601061593, 0.032597352365025596, 0.03355549103324682, 0.032827241894544855]
        tau_c_motor: [1.5483079018172559, 1.8729055038988385, 2.086055461351755, 2.0120538655002895, 1.7584740059655544, 2.02172964974961, 1.9349044501407273, 1.9161939810784068, 1.8148648008974235, 1.8365143006460356]
        q_load_offset: [-0.004515119811749721, -0.003889267642957624, -0.004450276692713624, -0.004091864324276142, -0.004383368099285462, -0.00448293683847366, -0.004392746827669832, -0.003832254383130867, -0.004226692275561757, -0.003319334620803729]
        tau_load_bias: [-1801.3941082979297, -1858.78857173864, -1847.1296680153257, -1900.9177384579223, -1930.85879710117, -2005.053262346365, -1914.4365326352008, -1787.9701718634972, -1885.654426385634, -1849.4851227065176]
      intervals_95:
        J_load: [17.007330319997962, 256177.98492371623]
        b_load: [0, 3746.4296716911877]
        g_load: [-10327.483936160705, 14452.853960742344]
        k_s: [197873.39807632338, 988529.472797981]
        k_d: [0.00020644557153585966, 205948858211.04276]
        J_motor: [0.011623946056086899, 0.09330082906081981]
        b_motor: [0.006574149266838678, 0.23127093884003594]
        tau_c_motor: [0.12373130467139197, 14.360694865370393]
        q_load_offset: [-0.007313346718530885, -0.0014679670475053917]
        tau_load_bias: [-2308.1953284478313, -1388.180123107263]
      in_p: ['b_load']
      widened:
        J_load: {interval: [17.007330319997962, 256177.98492371623], sigma_factor: 11.75587243923245}
        b_load: {interval: [0, 511277.1993483992], sigma_factor: 3.732104644468172}
        g_load: {interval: [-10327.483936160705, 14452.853960742344], sigma_factor: 15.089507033707932}
        k_s: {interval: [197873.39807632338, 988529.472797981], sigma_factor: 2.141474014788355}
        k_d: {interval: [0.00020644557153585966, 205948858211.04276], sigma_factor: 42.788287607395745}
        J_motor: {interval: [0.011623946056086899, 0.09330082906081981], sigma_factor: 3.9889179184992734}
        b_motor: {interval: [0.006574149266838678, 0.23127093884003594], sigma_factor: 7.643886508736346}
        tau_c_motor: {interval: [0.12373130467139197, 14.360694865370393], sigma_factor: 6.3952871909380855}
        q_load_offset: {interval: [-0.007313346718530885, -0.0014679670475053917], sigma_factor: 1.532437807333296}
        tau_load_bias: {interval: [-2308.1953284478313, -1388.180123107263], sigma_factor: 4.194421613546783}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 69.9796, rmse: 0.004721582796173784, white: false, lags_outside: 20}, q_motor: {fit_percent: 71.3588, rmse: 1.1913818251192847, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 8343875
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 20000}
        - {stage: 'full segments', termination: converged, iterations: 65}
        - {stage: 're-solve 1', termination: converged, iterations: 265}
      equation_error_condition_number: 19.759208331162863
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [17, 2.56e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 3.75e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on the sign of g_load: its jackknife interval [-1.03e+04, 1.45e+04] holds 0; the log''s blocks do not determine whether the link''s gravity pulls it towards q = 0 or away'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.000206, 2.06e+11] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on tau_c_motor: its jackknife interval [0.124, 14.4] spans more than a factor 100; the log''s blocks do not determine it'
