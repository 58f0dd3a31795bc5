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
    J_load: 4663.971485445307
    b_load: 1005.3411869498001
    g_load: 18528.262018136335
    k_s: 7420378.463163475
    k_d: 244175.05604099765
    J_motor: 0.23983218394649905
    b_motor: 0.052089291514046746
    tau_c_motor: 1.295204176045526
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [21752630.017046902, 364969.28458643844, 61732060.9608808, 32237540076.29241, 964416426.4652916, 144.27583573450218, -24.9701148418243, 832.9305377897144]
    - [364969.28458643844, 1010710.9021776328, 2093030.6425533236, 181447511.24391982, 852711.3558232667, 18.81386205667688, -51.071655218569575, -127.22337779243536]
    - [61732060.9608808, 2093030.6425533236, 343296493.4127135, 88476990819.03613, 2714255621.755939, 3341.3191494949237, -148.52372901206155, 11325.723896783013]
    - [32237540076.29241, 181447511.24391982, 88476990819.03613, 55062016536580.33, 1723669046017.8425, 211320.62514013983, -22542.285256641528, 1084398.740165929]
    - [964416426.4652916, 852711.3558232667, 2714255621.755939, 1723669046017.8425, 59621457992.62435, 8160.606646655514, -333.69750965467125, 16107.898169125261]
    - [144.27583573450218, 18.81386205667688, 3341.3191494949237, 211320.62514013983, 8160.606646655514, 0.05751947645654735, -0.0016022462317468737, 0.15721423738672433]
    - [-24.9701148418243, -51.071655218569575, -148.52372901206155, -22542.285256641528, -333.69750965467125, -0.0016022462317468737, 0.0027132942904353427, -0.002813094085704519]
    - [832.9305377897144, -127.22337779243536, 11325.723896783013, 1084398.740165929, 16107.898169125261, 0.15721423738672433, -0.002813094085704519, 1.6775538576457698]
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 112, bandwidth_s: 0.448, score_rho: 0.9606, sigma_over_white: {J_load: 62.77, b_load: 2.568, g_load: 126.967, k_s: 14.473, k_d: 51.406, J_motor: 218.847, b_motor: 9.455, tau_c_motor: 37.46, q_load_offset: 11.505, tau_load_bias: 24.282}}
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
    sensor_offsets_sigma: {q_load: 0.00017429899774890233, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2262.1887523083037, sigma: 154.83549530247763, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 7420378.463163475, posterior_sigma_log: 0.781738955031872, posterior_over_prior_sigma: 0.4857217224674275}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 244175.05604099765, posterior_sigma_log: 5.026432839520642, posterior_over_prior_sigma: 2.583075504262537}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00017429899774890233, posterior_over_prior_sigma: 0.017429899774890234}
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
        J_load: [2218.4579404676383, 4726.361068374489, 5094.648281561932, 6679.11969760879, 3765.6804012757393]
        b_load: [8.867299277100399e-77, 8.867299277100399e-77, 8.867299277100399e-77, 8.867299277100399e-77, 8.867299277100399e-77]
        g_load: [2595.6283902131063, 17229.163577799252, 10323.886772037276, 14930.128200907928, 8276.646090004318]
        k_s: [7200374.289522441, 11880850.362726046, 10924013.982780978, 10245054.528256746, 15307651.645656325]
        k_d: [134851.2645242273, 143014.53746148586, 462053.6235942863, 247877.12043783456, 539990.2927651404]
        J_motor: [0.004039538638904459, 0.032205037799138574, 0.018522398072939542, 0.00902977010048827, 0.014023317968044575]
        b_motor: [0.038885268446683996, 0.054618618015811346, 0, 0.024220126855750375, 0.022657262995197748]
        tau_c_motor: [1.4812388077960785, 2.5907378225268665, 2.5366205965628446, 1.8344420360047926, 2.443549948966397]
        q_load_offset: [-8.989995594053601e-05, 3.247624860356164e-05, 2.625824347579716e-05, 2.196798849081589e-06, 7.620200081309467e-05]
        tau_load_bias: [-2198.2730967276216, -2272.320632260255, -2216.907044410858, -2168.937243446998, -2262.591770942042]
      intervals_95:
        J_load: [3.1126052937075324, 706132.1003434772]
        b_load: [8.867299277100399e-77, 8.867299277100399e-77]
        g_load: [227.47800239619005, 412061.8633420992]
        k_s: [2050853.649971794, 43933310.98967321]
        k_d: [2.557734149920185, 922629681.1714685]
        J_motor: [7.22983101631831e-06, 386.1332889945327]
        b_motor: [0, 0.1328682170455545]
        tau_c_motor: [0.5908167269072292, 7.076624373714482]
        q_load_offset: [-0.00035950455664479186, 0.0003237475145309053]
        tau_load_bias: [-2565.6663231011607, -1958.711181515447]
      in_p: ['b_motor']
      widened:
        J_load: {interval: [3.1126052937075324, 706132.1003434772], sigma_factor: 16.89464140888225}
        g_load: {interval: [227.47800239619005, 412061.8633420992], sigma_factor: 13.751052388681568}
        k_s: {interval: [2050853.649971794, 43933310.98967321], sigma_factor: 3.0424568549709194}
        k_d: {interval: [2.557734149920185, 922629681.1714685], sigma_factor: 12.45249071888739}
        J_motor: {interval: [7.22983101631831e-06, 386.1332889945327], sigma_factor: 47.69615319077502}
        b_motor: {interval: [0, 0.1328682170455545], sigma_factor: 3.5889345131728443}
        tau_c_motor: {interval: [0.5908167269072292, 7.076624373714482], sigma_factor: 10.420214681699541}
        q_load_offset: {interval: [-0.00035950455664479186, 0.0003237475145309053], sigma_factor: 2.508702926783617}
        tau_load_bias: {interval: [-2565.6663231011607, -1958.711181515447], sigma_factor: 4.915422660582856}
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
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [3.11, 7.06e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [227, 4.12e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [2.56, 9.23e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [7.23e-06, 386] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_motor: its jackknife interval [0, 0.133] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
