# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2385.503154664811  # kg m^2
    b_load: 576.8582866125508  # N m s/rad
    g_load: 3922.4610502756177  # N m
    k_s: 753489.1995647486  # N m/rad
    k_d: 234.66204208195964  # N m s/rad
    J_motor: 0.04555598647243089  # kg m^2
    b_motor: 0.0423415800236235  # N m s/rad
    tau_c_motor: 1.3798856190814168  # N m
  uncertainty:  # 1-sigma
    J_load: 366.0085246202612
    b_load: 446.5391937531696
    g_load: 403.9157942992078
    k_s: 65577.2652564303
    k_d: 533.3482548274353
    J_motor: 0.003118703116977756
    b_motor: 0.004255450155278699
    tau_c_motor: 0.23715716597512737
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [133962.24009470033, -26610.470034944123, 120389.7729039427, 2485438.8948702486, 1917.2800428172752, -0.37548609123582444, 0.7001915146706885, -44.07233547417537]
    - [-26610.470034944123, 199397.25155773078, -33705.88540307876, -1310254.0401224422, -189641.34840383392, 0.4446458328104345, -1.2172598515363275, 0.3966192534008528]
    - [120389.7729039427, -33705.88540307876, 163147.96888435993, 15353924.789083319, -18831.465805211956, 0.09752176472397923, 0.7996225308939772, -37.42587587399705]
    - [2485438.8948702486, -1310254.0401224422, 15353924.789083319, 4300377718.51222, -2212509.4911767077, 135.4371333109179, 16.2760462862393, 3050.194532146624]
    - [1917.2800428172752, -189641.34840383392, -18831.465805211956, -2212509.4911767077, 284460.36092747084, -0.7064559641831722, 0.43650292156202886, 33.83379048997186]
    - [-0.37548609123582444, 0.4446458328104345, 0.09752176472397923, 135.4371333109179, -0.7064559641831722, 9.726309131846772e-06, -1.5842015431907571e-06, 0.00011884571467318256]
    - [0.7001915146706885, -1.2172598515363275, 0.7996225308939772, 16.2760462862393, 0.43650292156202886, -1.5842015431907571e-06, 1.81088560240615e-05, -0.0006466076952991466]
    - [-44.07233547417537, 0.3966192534008528, -37.42587587399705, 3050.194532146624, 33.83379048997186, 0.00011884571467318256, -0.0006466076952991466, 0.05624352137335411]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 751, initial_cost: 3665295182.425046, final_cost: 7372.79721831672, measurement_residuals: 5002, residual_rms_sigma: 76.634, loss: none, rk4_substeps: 1, step_stiffness: 9.547972448388828}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 304, bandwidth_s: 1.216, score_rho: 0.9844, sigma_over_white: {J_load: 6.572, b_load: 7.718, g_load: 4.139, k_s: 6.8, k_d: 3.279, J_motor: 8.352, b_motor: 5.287, tau_c_motor: 8.228, q_load_offset: 8.067, tau_load_bias: 5.678}}
    noise_sigma: {q_load: 0.0005736855576095799, q_motor: 0.02127138505643341, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.1628, 0.8143, 0.1036, 0.0098, -0.3289, 0.4496, -0.5077, 0, 0.1834, 0.0073]
      - [-0.1628, 1, -0.1869, -0.0447, -0.7963, 0.3193, -0.6406, 0.0037, 0, -0.0684, -0.3767]
      - [0.8143, -0.1869, 1, 0.5797, -0.0874, 0.0774, 0.4652, -0.3907, 0, 0.6182, -0.0577]
      - [0.1036, -0.0447, 0.5797, 1, -0.0633, 0.6622, 0.0583, 0.1961, 0, 0.9718, -0.101]
      - [0.0098, -0.7963, -0.0874, -0.0633, 1, -0.4247, 0.1923, 0.2675, 0, -0.0061, 0.5761]
      - [-0.3289, 0.3193, 0.0774, 0.6622, -0.4247, 1, -0.1194, 0.1607, 0, 0.5866, -0.3293]
      - [0.4496, -0.6406, 0.4652, 0.0583, 0.1923, -0.1194, 1, -0.6407, 0, 0.0896, 0.0895]
      - [-0.5077, 0.0037, -0.3907, 0.1961, 0.2675, 0.1607, -0.6407, 1, 0, 0.0953, -0.1794]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1834, -0.0684, 0.6182, 0.9718, -0.0061, 0.5866, 0.0896, 0.0953, 0, 1, 0.0698]
      - [0.0073, -0.3767, -0.0577, -0.101, 0.5761, -0.3293, 0.0895, -0.1794, 0, 0.0698, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0026363367498787667, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00028703591338781107, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1699.2725352341827, sigma: 48.39635298545618, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 65577.2652564303, posterior_sigma_log: 0.08703146016467239, posterior_over_prior_sigma: 0.054075686606044185}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 533.3482548274353, posterior_sigma_log: 2.2728356494961144, posterior_over_prior_sigma: 1.1680064727549289}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00028703591338781107, posterior_over_prior_sigma: 0.028703591338781108}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.36 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'}
    starts:
      count: 48
      factor: 10
      seed: 1
      best: 32
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 147.43975091168682, degrees_of_freedom: 4.084680776915052, threshold: 9.624728975362196}
      records:
        - {start: 1, outcome: plant, objective: 336155258.8660762, statistic: 473.9628877528791, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 542726001.5316181, statistic: 817.5069513229276, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 77456034.74246384, statistic: 70.37178789267182, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 210187128.25377125, statistic: 272.5445598037981, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 1159585833.2470531, statistic: 3650.7306817322105, in_set: false, same_as_best: false}
        - {start: 6, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 84793937.75451021, statistic: 84.8850747940716, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 208366539.1696451, statistic: 252.48954105377075, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 185108705.94254568, statistic: 215.8307360417345, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 162495706.74232146, statistic: 180.56403917908227, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 210885444.66224787, statistic: 265.6855014421894, in_set: false, same_as_best: false}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 216028773.21492398, statistic: 274.6144013666863, in_set: false, same_as_best: false}
        - {start: 17, outcome: plant, objective: 63808168.16933858, statistic: 11.465032483769214, in_set: false, same_as_best: false}
        - {start: 18, outcome: plant, objective: 174994653.04726934, statistic: 196.50570575458593, in_set: false, same_as_best: false}
        - {start: 19, outcome: plant, objective: 172874689.28556314, statistic: 193.05644212608993, in_set: false, same_as_best: false}
        - {start: 20, outcome: plant, objective: 531319300.6639983, statistic: 892.5659406498434, in_set: false, same_as_best: false}
        - {start: 21, outcome: plant, objective: 953672695.7463526, statistic: 1737.371571068155, in_set: false, same_as_best: false}
        - {start: 22, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 23, outcome: plant, objective: 228805485.07149085, statistic: 327.2204164837151, in_set: false, same_as_best: false}
        - {start: 24, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 25, outcome: plant, objective: 153653508.4966428, statistic: 161.63087736747536, in_set: false, same_as_best: false}
        - {start: 26, outcome: plant, objective: 193527854.47664848, statistic: 253.28265866912304, in_set: false, same_as_best: false}
        - {start: 27, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 28, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 29, outcome: plant, objective: 298595366.95900136, statistic: 418.54932301365386, in_set: false, same_as_best: false}
        - {start: 30, outcome: plant, objective: 239357186.57765847, statistic: 471.3518599260494, in_set: false, same_as_best: false}
        - {start: 31, outcome: plant, objective: 316067775.1008248, statistic: 436.61111653217887, in_set: false, same_as_best: false}
        - {start: 32, outcome: plant, objective: 45385758.53222185, statistic: 0, in_set: true, same_as_best: true}
        - {start: 33, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 34, outcome: plant, objective: 275412410.032488, statistic: 571.1881962510473, in_set: false, same_as_best: false}
        - {start: 35, outcome: plant, objective: 160970682.82381797, statistic: 175.96912343933994, in_set: false, same_as_best: false}
        - {start: 36, outcome: plant, objective: 615139353.0363625, statistic: 1143.8137672318608, in_set: false, same_as_best: false}
        - {start: 37, outcome: plant, objective: 414810999.5274164, statistic: 609.4102381418596, in_set: false, same_as_best: false}
        - {start: 38, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 39, outcome: plant, objective: 234720771.04817224, statistic: 345.1827237150733, in_set: false, same_as_best: false}
        - {start: 40, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 41, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 42, outcome: plant, objective: 201410484.05992618, statistic: 242.2070220277337, in_set: false, same_as_best: false}
        - {start: 43, outcome: plant, objective: 171471719.03650007, statistic: 191.9415155756952, in_set: false, same_as_best: false}
        - {start: 44, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 45, outcome: plant, objective: 299245984.2371778, statistic: 406.5733939046973, in_set: false, same_as_best: false}
        - {start: 46, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 47, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 48, outcome: plant, objective: 180840385.86689615, statistic: 211.11744431732305, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 66.3395, rmse: 0.005294096346139989, white: false, lags_outside: 20}, q_motor: {fit_percent: 67.0855, rmse: 1.369140392122496, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 93964
      non_finite_evaluations: 10
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 107}
        - {stage: 'full segments', termination: converged, iterations: 117}
        - {stage: 're-solve 1', termination: converged, iterations: 527}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 1.36 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'
