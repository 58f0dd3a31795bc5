# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1905.028839020839  # kg m^2
    b_load: 3.70995979882454e-220  # N m s/rad
    g_load: 2647.555430249246  # N m
    k_s: 323167.3940922158  # N m/rad
    k_d: 12221.412792894589  # N m s/rad
    J_motor: 0.04054447382671757  # kg m^2
    b_motor: 0.031098943651384475  # N m s/rad
    tau_c_motor: 1.9606081395598032  # N m
  uncertainty:  # 1-sigma
    J_load: 3423.7835560923713
    g_load: 6058.7235258355795
    k_s: 81675.08942624457
    k_d: 72850.94802965996
    J_motor: 0.03854147266436317
    b_motor: 0.014072812706614864
    tau_c_motor: 0.927263891883839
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 182, initial_cost: 58592371435.24516, final_cost: 27469186.24280085, measurement_residuals: 5002, residual_rms_sigma: 78.5533, loss: none, rk4_substeps: 1, step_stiffness: 148.55225538651536}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9887, sigma_over_white: {J_load: 69.811, g_load: 73.633, k_s: 13.709, k_d: 226.711, J_motor: 168.721, b_motor: 32.72, tau_c_motor: 43.59, q_load_offset: 14.254, tau_load_bias: 73.523}}
    noise_sigma: {q_load: 0.000713824319598708, q_motor: 0.019039161617506246, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.9387, 0.879, 0.4697, -0.4922, -0.3406, 0.0739, 0, 0.8631, -0.0647]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9387, 0, 1, 0.8868, 0.4506, -0.3465, -0.3331, 0.1404, 0, 0.8778, 0.1475]
      - [0.879, 0, 0.8868, 1, 0.439, -0.2606, -0.4558, 0.3764, 0, 0.9975, 0.2052]
      - [0.4697, 0, 0.4506, 0.439, 1, -0.0878, -0.5957, 0.5081, 0, 0.4626, -0.3721]
      - [-0.4922, 0, -0.3465, -0.2606, -0.0878, 1, 0.0968, 0.2071, 0, -0.2591, 0.1513]
      - [-0.3406, 0, -0.3331, -0.4558, -0.5957, 0.0968, 1, -0.8046, 0, -0.4931, -0.1077]
      - [0.0739, 0, 0.1404, 0.3764, 0.5081, 0.2071, -0.8046, 1, 0, 0.4126, 0.1407]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.8631, 0, 0.8778, 0.9975, 0.4626, -0.2591, -0.4931, 0.4126, 0, 1, 0.2304]
      - [-0.0647, 0, 0.1475, 0.2052, -0.3721, 0.1513, -0.1077, 0.1407, 0, 0.2304, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005996876064761775, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0015856897166757488, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1834.7882067550877, sigma: 494.314657175671, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 81675.08942624457, posterior_sigma_log: 0.2527330755495048, posterior_over_prior_sigma: 0.157031888957601}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 72850.94802965996, posterior_sigma_log: 5.960926880075174, posterior_over_prior_sigma: 3.063310442657922}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0015856897166757488, posterior_over_prior_sigma: 0.1585689716675749}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 16
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 209.22646684882324, degrees_of_freedom: 3.662104407223769, threshold: 8.934546130920925}
      records:
        - {start: 1, outcome: plant, objective: 175803561.59288606, statistic: 218.42427327900035, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 236278787.50669035, statistic: 308.8923454315761, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 152345210.55158705, statistic: 185.15543822589902, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 162093822.27007994, statistic: 197.9613634835313, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 236526395.11846665, statistic: 307.81844120546583, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 179955376.11189616, statistic: 223.88735612489575, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 249539558.60669, statistic: 327.08442673621573, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 249081670.91402844, statistic: 326.38946066416355, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 1062807130.2279786, statistic: 1562.21867170674, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 170601053.85617393, statistic: 210.10551497360467, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 173719527.79655004, statistic: 215.4138556153612, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 175174454.10534844, statistic: 217.02088199711972, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 142163021.63009888, statistic: 169.21906935380707, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 27469186.242737893, statistic: 0, in_set: true, same_as_best: true}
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
        J_load: [2151.439313253675, 2667.957556470114, 3107.442359073489, 1291.8376049888132, 1014.8235914973504, 1414.456645320601, 1114.9860988614098, 4934.733872738617, 941.0190122432448, 1925.8619527163835]
        g_load: [2569.7541528362913, 3742.930316295706, 3548.2370895384715, 1874.273046446331, 743.8838363621353, 1456.8783478544756, 1400.9317888254277, 6075.424732870176, 1100.3852968939761, 1678.0152406084267]
        k_s: [336361.50874995685, 325091.8310211654, 368127.83748633304, 323263.4705568318, 322267.7062408736, 325582.7139559294, 324806.27018352953, 290430.3241485449, 323712.8184532169, 332852.71789528173]
        k_d: [41808.467583138474, 38111.055191235646, 295081.25359618204, 47409.71429185699, 16908.398792845477, 45783.027873740946, 27184.540716994634, 127317.98589842864, 32930.24061881659, 138474.4712898191]
        J_motor: [0.03398298172218571, 0.037046214077351224, 0.025104138147933306, 0.04301833695095696, 0.042889467264621436, 0.031959594220556053, 0.03897120744750755, 0.023119478662175143, 0.039359203785571076, 0.029396715586571653]
        b_motor: [0.036797359128981605, 0.030961265416332335, 0.0316313832668846, 0.037528683574536724, 0.025051449591631265, 0.025763518030186457, 0.02883759283261865, 0.035447744512483545, 0.03241422927524015, 0.03146371560726221]
        tau_c_motor: [1.526964264443148, 2.0356873254575403, 2.0798710679635644, 2.036925533732662, 2.0394691231871853, 1.9913482523495594, 1.9770421743468576, 1.3970799301427428, 1.9153092495635673, 1.9179982776437197]
        q_load_offset: [-0.005971435659019882, -0.005953288694625015, -0.005235539684478424, -0.006207798579051888, -0.006016456850646876, -0.006115091717362914, -0.006011626199596416, -0.006270905382259344, -0.006011748918932454, -0.005841144124228383]
        tau_load_bias: [-1775.2151785846065, -1712.7515615256534, -1653.1704686146081, -1891.448553180636, -1931.118437770875, -1970.6367985040054, -1966.9676708851864, -1533.7985774579593, -1950.0596913431993, -1844.1312672382212]
      intervals_95:
        J_load: [56.242505848063004, 64526.55020928577]
        g_load: [29.84702929592667, 234849.1599195397]
        k_s: [221509.30048490188, 471479.81766784546]
        k_d: [0.10305712367100398, 1449321748.3067827]
        J_motor: [0.006291682517947254, 0.261274206572921]
        b_motor: [0.012810174970470054, 0.07549813319969806]
        tau_c_motor: [0.7759078051503754, 4.954176580506452]
        q_load_offset: [-0.007844006105914403, -0.004149746023609146]
        tau_load_bias: [-2803.644934819403, -865.9314786907727]
      in_p: []
      widened:
        J_load: {interval: [56.242505848063004, 64526.55020928577], sigma_factor: 6.53360121005366}
        g_load: {interval: [29.84702929592667, 234849.1599195397], sigma_factor: 8.820497051276549}
        k_d: {interval: [0.10305712367100398, 1449321748.3067827], sigma_factor: 24.627934213933052}
        J_motor: {interval: [0.006291682517947254, 0.261274206572921], sigma_factor: 25.053030062074324}
        b_motor: {interval: [0.012810174970470054, 0.07549813319969806], sigma_factor: 4.641958597400728}
        tau_c_motor: {interval: [0.7759078051503754, 4.954176580506452], sigma_factor: 3.930471969040275}
        tau_load_bias: {interval: [-2803.644934819403, -865.9314786907727], sigma_factor: 8.716617819148677}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 68.3223, rmse: 0.004982254756205022, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.4065, rmse: 1.2309966249771773, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 32838
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 66}
        - {stage: 'full segments', termination: converged, iterations: 116}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [56.2, 6.45e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [29.8, 2.35e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.103, 1.45e+09] spans more than a factor 100; the log''s blocks do not determine it'
