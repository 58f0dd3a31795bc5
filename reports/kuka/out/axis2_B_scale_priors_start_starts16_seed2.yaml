# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 901.5423099747319  # kg m^2
    b_load: 81.79665116040452  # N m s/rad
    g_load: 1598.4944905003904  # N m
    k_s: 359515.914184915  # N m/rad
    k_d: 10364.075892248142  # N m s/rad
    J_motor: 0.04592934506416241  # kg m^2
    b_motor: 0.015663949803432425  # N m s/rad
    tau_c_motor: 3.044089732292809  # N m
  uncertainty:  # 1-sigma
    J_load: 509.84842231031644
    b_load: 19540.41949097164
    g_load: 655.4914639551522
    k_s: 353771.77894571406
    k_d: 23095.504843927767
    J_motor: 0.00990279547631825
    b_motor: 0.007283187747851556
    tau_c_motor: 1.1633051512832455
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [259945.4137323188, 1320707.2537025958, 142288.95235993716, 52693545.45700527, 8745146.209424516, -2.19087795970064, 0.7575872750461473, -524.888785562946]
    - [1320707.2537025958, 381827993.8831443, -323682.05229330825, -252586789.9921055, -19086856.519380827, 75.23260941452105, -112.90816361580865, 303.57809829741973]
    - [142288.95235993716, -323682.05229330825, 429669.0593180685, 165931493.60868075, 398857.72098116134, 1.344657266515983, 0.20327709008327352, -142.12786365408797]
    - [52693545.45700527, -252586789.9921055, 165931493.60868075, 125154471578.41518, -919102223.1379144, 192.51618490265886, 314.92804295979477, -58835.2925548735]
    - [8745146.209424516, -19086856.519380827, 398857.72098116134, -919102223.1379144, 533402343.995891, -78.77951868573318, 15.198337270567983, -16373.669122265985]
    - [-2.19087795970064, 75.23260941452105, 1.344657266515983, 192.51618490265886, -78.77951868573318, 9.80653582457892e-05, -5.083017379989721e-05, 0.008082099216484045]
    - [0.7575872750461473, -112.90816361580865, 0.20327709008327352, 314.92804295979477, 15.198337270567983, -5.083017379989721e-05, 5.304482377045501e-05, -0.0037986688576611026]
    - [-524.888785562946, 303.57809829741973, -142.12786365408797, -58835.2925548735, -16373.669122265985, 0.008082099216484045, -0.0037986688576611026, 1.353278875002135]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1112, initial_cost: 3619888943.6468067, final_cost: 5188.364879841978, measurement_residuals: 5002, residual_rms_sigma: 132.7993, loss: none, rk4_substeps: 1, step_stiffness: 47.553797800869276}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9862, sigma_over_white: {J_load: 26.449, b_load: 441.69, g_load: 12.681, k_s: 75.575, k_d: 69.716, J_motor: 32.953, b_motor: 10.465, tau_c_motor: 40.445, q_load_offset: 34.264, tau_load_bias: 16.141}}
    noise_sigma: {q_load: 0.0009149426922925678, q_motor: 0.03708154368400546, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.1326, 0.4258, 0.2921, 0.7427, -0.4339, 0.204, -0.885, 0, 0.0593, 0.0179]
      - [0.1326, 1, -0.0253, -0.0365, -0.0423, 0.3888, -0.7934, 0.0134, 0, 0.1, 0.1188]
      - [0.4258, -0.0253, 1, 0.7155, 0.0263, 0.2072, 0.0426, -0.1864, 0, 0.5745, 0.5447]
      - [0.2921, -0.0365, 0.7155, 1, -0.1125, 0.055, 0.1222, -0.143, 0, 0.8821, 0.502]
      - [0.7427, -0.0423, 0.0263, -0.1125, 1, -0.3445, 0.0904, -0.6094, 0, -0.3085, -0.3797]
      - [-0.4339, 0.3888, 0.2072, 0.055, -0.3445, 1, -0.7048, 0.7016, 0, 0.2005, 0.0762]
      - [0.204, -0.7934, 0.0426, 0.1222, 0.0904, -0.7048, 1, -0.4483, 0, -0.1382, -0.1272]
      - [-0.885, 0.0134, -0.1864, -0.143, -0.6094, 0.7016, -0.4483, 1, 0, 0.0593, 0.047]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.0593, 0.1, 0.5745, 0.8821, -0.3085, 0.2005, -0.1382, 0.0593, 0, 1, 0.6936]
      - [0.0179, 0.1188, 0.5447, 0.502, -0.3797, 0.0762, -0.1272, 0.047, 0, 0.6936, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005350535507096399, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0024842281353161006, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1758.2709755849164, sigma: 102.47471859827735, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 353771.77894571406, posterior_sigma_log: 0.9840225842234998, posterior_over_prior_sigma: 0.6114076079736883}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 23095.504843927767, posterior_sigma_log: 2.228419116575763, posterior_over_prior_sigma: 1.145180890113349}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0024842281353161006, posterior_over_prior_sigma: 0.24842281353161005}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 2
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 202.5538221743463, degrees_of_freedom: 2.796605986445937, threshold: 7.459041920592233}
      records:
        - {start: 1, outcome: plant, objective: 175803561.59288606, statistic: 22.835245835915256, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 257676980.71617228, statistic: 181.72458379308745, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 157639339.3543889, statistic: 12.907934501843197, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 220984697.23479372, statistic: 38.95402946357447, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 153039482.43767282, statistic: 10.880985239406218, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 505938516.0848542, statistic: 159.94317553596437, in_set: false, same_as_best: false}
        - {start: 13, outcome: plant, objective: 133520393.19923301, statistic: 4.178306677688058, in_set: true, same_as_best: false}
        - {start: 14, outcome: plant, objective: 81970490.78442065, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: plant, objective: 165406460.2651512, statistic: 16.476378472500993, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened:
        J_load: {interval: [599.897907473315, 2731.330233764444], sigma_factor: 2.7211093555373056}
        b_load: {interval: [3.67519381171158e-202, 34798.73297729872], sigma_factor: 77.35289733449024}
        g_load: {interval: [1307.2380657445788, 3570.821044391579], sigma_factor: 3.9957771829501416}
        k_s: {interval: [331930.4636324519, 2473631.7869987325], sigma_factor: 24.159002249474433}
        k_d: {interval: [8369.2507793917, 817333.3704834651], sigma_factor: 20.430707243964072}
        J_motor: {interval: [0.030099541683780054, 0.05100314683523309], sigma_factor: 4.033038868924693}
        b_motor: {interval: [0.008636891183287103, 0.03896614518870966], sigma_factor: 1.5308280778532548}
        tau_c_motor: {interval: [1.4393388659514237, 3.4479799761168413], sigma_factor: 6.012025899001576}
        q_load_offset: {interval: [-0.006000106940333719, -0.00048144836187684185], sigma_factor: 7.495845562285747}
        tau_load_bias: {interval: [-1840.0197601944374, -1557.4205271322928], sigma_factor: 2.456922747072026}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 68.6809, rmse: 0.004925840856618249, white: false, lags_outside: 20}, q_motor: {fit_percent: 69.1513, rmse: 1.283208227014354, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 119617
      non_finite_evaluations: 11
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 70}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000}
        - {stage: 're-solve 1', termination: converged, iterations: 42}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
