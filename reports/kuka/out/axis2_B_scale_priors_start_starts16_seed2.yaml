# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2.865154609873869  # kg m^2
    b_load: 7.17524472897359e-82  # N m s/rad
    g_load: 1077.2205330798388  # N m
    k_s: 1361663.032459869  # N m/rad
    k_d: 1455.9655734738576  # N m s/rad
    J_motor: 0.050630833364931585  # kg m^2
    b_motor: 0.03197550387024726  # N m s/rad
    tau_c_motor: 1.8985899611786377  # N m
  uncertainty:  # 1-sigma
    J_load: 9.88774157276438
    g_load: 351.5213374047851
    k_s: 1640130.093400025
    k_d: 4453.75490841353
    J_motor: 0.021897322095168627
    b_motor: 0.0033745652985314543
    tau_c_motor: 0.2986714197147079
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 589, initial_cost: 80552544066.42406, final_cost: 6397.369008417186, measurement_residuals: 5002, residual_rms_sigma: 122.9232, loss: none, rk4_substeps: 1, step_stiffness: 31.37972968429856}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 183, bandwidth_s: 0.732, score_rho: 0.8322, sigma_over_white: {J_load: 53.775, g_load: 9.641, k_s: 18.678, k_d: 47.576, J_motor: 84.142, b_motor: 10.706, tau_c_motor: 22.364, q_load_offset: 51.701, tau_load_bias: 9.415}}
    noise_sigma: {q_load: 0.0002698987816233731, q_motor: 0.04022935758258995, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3011, 1, 0.9999, 0.1452, 0.4904, -0.2215, 0, 0.9996, 0.2801]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3011, 0, 1, 0.3017, 0.301, 0.9375, 0.3921, -0.3136, 0, 0.3112, 0.8569]
      - [1, 0, 0.3017, 1, 1, 0.1459, 0.4903, -0.2215, 0, 0.9996, 0.2805]
      - [0.9999, 0, 0.301, 1, 1, 0.1454, 0.4903, -0.2231, 0, 0.9996, 0.2796]
      - [0.1452, 0, 0.9375, 0.1459, 0.1454, 1, 0.3216, -0.2422, 0, 0.1541, 0.7543]
      - [0.4904, 0, 0.3921, 0.4903, 0.4903, 0.3216, 1, -0.5569, 0, 0.4918, 0.4301]
      - [-0.2215, 0, -0.3136, -0.2215, -0.2231, -0.2422, -0.5569, 1, 0, -0.2385, -0.4855]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9996, 0, 0.3112, 0.9996, 0.9996, 0.1541, 0.4918, -0.2385, 0, 1, 0.294]
      - [0.2801, 0, 0.8569, 0.2805, 0.2796, 0.7543, 0.4301, -0.4855, 0, 0.294, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0014378343369387655, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.004633813193845923, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1830.5983607513724, sigma: 31.812161793583886, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1640130.093400025, posterior_sigma_log: 1.2045051193297802, posterior_over_prior_sigma: 0.7484011094954864}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 4453.75490841353, posterior_sigma_log: 3.0589699300287054, posterior_over_prior_sigma: 1.571999576400664}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.004633813193845923, posterior_over_prior_sigma: 0.4633813193845923}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 2
      best: 12
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 187.8877989314808, degrees_of_freedom: 2.235605569392231, threshold: 6.440231303569998}
      records:
        - {start: 1, outcome: plant, objective: 336155258.8660762, statistic: 108.18244238715351, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 58014734.834780894, statistic: 16.507594280886238, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 76120252.38091382, statistic: 0, in_set: true, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 200540824.72897032, statistic: 104.89595278679104, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 180961771.2170434, statistic: 13.43977553808082, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 179697392.11885133, statistic: 7.455738217152341, in_set: false, same_as_best: false}
        - {start: 10, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 155443267.4021722, statistic: 0, in_set: true, same_as_best: true}
        - {start: 13, outcome: plant, objective: 80971423.03940715, statistic: 215.37444612384797, in_set: false, same_as_best: false}
        - {start: 14, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 432103060.58156514, statistic: 200.47497431722775, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened:
        J_load: {interval: [0.5239249161351498, 2481.5681130897037], sigma_factor: 3.981110857521634}
        g_load: {interval: [700.3686408932793, 2042.0951519404603], sigma_factor: 1.4855836206067494}
        k_s: {interval: [128461.85548531059, 7518911.10071885], sigma_factor: 1.381640968133536}
        k_d: {interval: [265.18170134312584, 584788.5727240432], sigma_factor: 3.5205802847598022}
        J_motor: {interval: [0.021690635372983526, 0.054516124575494845], sigma_factor: 11.465087331701527}
        b_motor: {interval: [0.0299559909301871, 0.03932343198860588], sigma_factor: 3.170570633481646}
        tau_c_motor: {interval: [1.3948397235073942, 2.037671994288633], sigma_factor: 4.36134751813038}
        q_load_offset: {interval: [-0.010520108196876776, 0.0008645665633044643], sigma_factor: 3.9446969721817524}
        tau_load_bias: {interval: [-1874.788628720701, -1768.246523635948], sigma_factor: 1.4109857210800674}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 73.8436, rmse: 0.004113866970651053, white: false, lags_outside: 20}, q_motor: {fit_percent: 75.5782, rmse: 1.0158675053189994, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 181439
      non_finite_evaluations: 3
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 454}
        - {stage: 'full segments', termination: converged, iterations: 87}
        - {stage: 're-solve 1', termination: converged, iterations: 48}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
