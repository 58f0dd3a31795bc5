# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1854.900250825465  # kg m^2
    b_load: 245.4136396317116  # N m s/rad
    g_load: 2633.208485813956  # N m
    k_s: 9305774.025967652  # N m/rad
    k_d: 461284.3501801474  # N m s/rad
    J_motor: 0.03813699980158872  # kg m^2
    b_motor: 0.028364775755591723  # N m s/rad
    tau_c_motor: 1.9250945254765472  # N m
  uncertainty:  # 1-sigma
    J_load: 1464.6629671574415
    b_load: 727.3502381818967
    g_load: 5515.922159996268
    k_s: 15656269.278565098
    k_d: 552842.8073014837
    J_motor: 0.09951779097466246
    b_motor: 0.021093934791460777
    tau_c_motor: 0.843628946587769
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [2145237.607362441, -3867.102360514861, 7593915.637754267, 3476328455.0869694, 476254032.8820423, 120.61963560690936, -0.9039914620536645, 399.498943901284]
    - [-3867.102360514861, 529038.3689832618, -258372.7193719511, 227530156.8037588, -29601010.637296062, 7.082906057639009, -15.065490132605186, -14.07938520302583]
    - [7593915.637754267, -258372.7193719511, 30425397.2751379, 17279866180.28755, 1696210361.8219726, 488.61135039388176, 1.3182829380539158, 1632.6933944605553]
    - [3476328455.0869694, 227530156.8037588, 17279866180.28755, 245118767722941.2, 3454532589133.832, 393170.847097094, -6190.390944288174, -1646733.91305468]
    - [476254032.8820423, -29601010.637296062, 1696210361.8219726, 3454532589133.832, 305635169584.9855, 29850.131912799006, 240.5674576434342, 199618.97283716113]
    - [120.61963560690936, 7.082906057639009, 488.61135039388176, 393170.847097094, 29850.131912799006, 0.009903790720476608, -0.00028558528834808834, 0.03154044648992149]
    - [-0.9039914620536645, -15.065490132605186, 1.3182829380539158, -6190.390944288174, 240.5674576434342, -0.00028558528834808834, 0.0004449540849863994, -0.0015567207390197659]
    - [399.498943901284, -14.07938520302583, 1632.6933944605553, -1646733.91305468, 199618.97283716113, 0.03154044648992149, -0.0015567207390197659, 0.7117097995207888]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 2577, initial_cost: 1057073870.5559493, final_cost: 13633.881286474636, measurement_residuals: 5002, residual_rms_sigma: 130.23, loss: none, rk4_substeps: 1, step_stiffness: 27.38761741426276}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 93, bandwidth_s: 0.372, score_rho: 0.9647, sigma_over_white: {J_load: 59.349, b_load: 2.546, g_load: 123.924, k_s: 8.621, k_d: 29.764, J_motor: 334.128, b_motor: 5.277, tau_c_motor: 54.733, q_load_offset: 7.323, tau_load_bias: 58.975}}
    noise_sigma: {q_load: 0.00021938618693680912, q_motor: 0.038681676663688505, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.0036, 0.94, 0.1516, 0.5882, 0.8275, -0.0293, 0.3233, 0, 0.1429, 0.4734]
      - [-0.0036, 1, -0.0644, 0.02, -0.0736, 0.0979, -0.9819, -0.0229, 0, 0.0321, 0.0861]
      - [0.94, -0.0644, 1, 0.2001, 0.5562, 0.8901, 0.0113, 0.3509, 0, 0.1941, 0.6492]
      - [0.1516, 0.02, 0.2001, 1, 0.3991, 0.2523, -0.0187, -0.1247, 0, 0.9962, 0.2918]
      - [0.5882, -0.0736, 0.5562, 0.3991, 1, 0.5426, 0.0206, 0.428, 0, 0.3871, 0.3813]
      - [0.8275, 0.0979, 0.8901, 0.2523, 0.5426, 1, -0.136, 0.3757, 0, 0.2521, 0.6144]
      - [-0.0293, -0.9819, 0.0113, -0.0187, 0.0206, -0.136, 1, -0.0875, 0, -0.0327, -0.1326]
      - [0.3233, -0.0229, 0.3509, -0.1247, 0.428, 0.3757, -0.0875, 1, 0, -0.1285, 0.338]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1429, 0.0321, 0.1941, 0.9962, 0.3871, 0.2521, -0.0327, -0.1285, 0, 1, 0.2982]
      - [0.4734, 0.0861, 0.6492, 0.2918, 0.3813, 0.6144, -0.1326, 0.338, 0, 0.2982, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0002607873779568494, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00029750361364737387, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1841.6649152199316, sigma: 200.54230070589358, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 15656269.278565098, posterior_sigma_log: 1.6824252592934734, posterior_over_prior_sigma: 1.0453495883845483}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 552842.8073014837, posterior_sigma_log: 1.1984859384142983, posterior_over_prior_sigma: 0.615899937104563}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00029750361364737387, posterior_over_prior_sigma: 0.029750361364737386}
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
        J_load: [2360.6357640158494, 1684.0249371727923, 2476.2704199574036, 1448.8945296474076, 2823.186552105177]
        b_load: [5.4411277169117215e-227, 74.20271518727705, 0, 0, 3.15662474583471e-05]
        g_load: [0, 2039.1578397068663, 1.0651614056654611e-54, 999.9749145212502, 1196.1360911150562]
        k_s: [6710714.947563486, 9816092.05638677, 28217819.064607244, 4858695.545732341, 9078553.898185318]
        k_d: [186387.2180274233, 520892.74341715855, 505181.4305915392, 457693.50014912384, 368448.9936506472]
        J_motor: [0.008885585031870636, 0.03607725652819538, 0.01693539510100094, 0.028851631283492395, 0.011781725713312409]
        b_motor: [0.03622720687575896, 0.03581776747767435, 0.019287916648111324, 0.032052018414863194, 0.03671232622210281]
        tau_c_motor: [1.5876435787103562, 2.3064433909661566, 2.0924581715539303, 1.8547833447520878, 1.5703265783058364]
        q_load_offset: [-0.0003500630626720754, -0.00025985007626331776, -0.00010216811213789137, -0.0004090561547350632, -0.0002653050844192156]
        tau_load_bias: [-1994.1376355811049, -1840.1694395859843, -1847.626755690024, -1851.2476995899833, -1800.7351973539646]
      intervals_95:
        J_load: [394.62445279790273, 8718.808264713449]
        b_load: [0, 1536.32526693501]
        g_load: [0, 13444.415919406645]
        k_s: [344067.14981615404, 251687585.60253704]
        k_d: [44034.88784157403, 4832151.554164488]
        J_motor: [0.0002291453923471534, 6.347196157725604]
        b_motor: [0.0066032480481704806, 0.12184314413085215]
        tau_c_motor: [0.8155028132282073, 4.544422007999502]
        q_load_offset: [-0.0008438944607057021, 0.0003223197047920032]
        tau_load_bias: [-2234.727824603483, -1448.60200583638]
      in_p: ['b_load', 'g_load']
      widened:
        J_load: {interval: [394.62445279790273, 8718.808264713449], sigma_factor: 10.931879363759476}
        b_load: {interval: [0, 81792.39492735699], sigma_factor: 1}
        g_load: {interval: [0, 13444.415919406645], sigma_factor: 16.38936047276896}
        k_s: {interval: [344067.14981615404, 251687585.60253704], sigma_factor: 2.834426171177915}
        k_d: {interval: [44034.88784157403, 4832151.554164488], sigma_factor: 8.0812409895927}
        J_motor: {interval: [0.0002291453923471534, 6.347196157725604], sigma_factor: 103.57850485662843}
        b_motor: {interval: [0.0066032480481704806, 0.12184314413085215], sigma_factor: 2.039782152503771}
        tau_c_motor: {interval: [0.8155028132282073, 4.544422007999502], sigma_factor: 8.837154786060315}
        q_load_offset: {interval: [-0.0008438944607057021, 0.0003223197047920032], sigma_factor: 2.2931055678662955}
        tau_load_bias: {interval: [-2234.727824603483, -1448.60200583638], sigma_factor: 8.391546489814496}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 71.0762, rmse: 0.004549115300597132, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.7263, rmse: 1.2176938838589082, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 350173
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 413}
        - {stage: 'full segments', termination: converged, iterations: 1698}
        - {stage: 're-solve 1', termination: converged, iterations: 466}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 1.54e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0, 1.34e+04] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [3.44e+05, 2.52e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [4.4e+04, 4.83e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [0.000229, 6.35] spans more than a factor 100; the log''s blocks do not determine it'
