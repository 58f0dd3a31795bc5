# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1066.520176875081  # kg m^2
    b_load: 349.39864944176  # N m s/rad
    g_load: 2.130269892560939e-127  # N m
    k_s: 406303.14478555176  # N m/rad
    k_d: 6787.402527243824  # N m s/rad
    J_motor: 0.03170760991280118  # kg m^2
    b_motor: 0.03492816521659115  # N m s/rad
    tau_c_motor: 1.4095611725653923  # N m
  uncertainty:  # 1-sigma
    J_load: 280.18584665519546
    b_load: 339.7770806192755
    k_s: 93514.89625793282
    k_d: 2017.8149129701749
    J_motor: 0.0033797869639392284
    b_motor: 0.0048932403159148334
    tau_c_motor: 0.15245993793692644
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 518, initial_cost: 27063238102.809155, final_cost: 12571.458643253749, measurement_residuals: 5002, residual_rms_sigma: 82.5259, loss: none, rk4_substeps: 1, step_stiffness: 40.28236487258707}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9762, sigma_over_white: {J_load: 13.289, b_load: 8.349, k_s: 14.429, k_d: 12.587, J_motor: 11.479, b_motor: 8.248, tau_c_motor: 9.275, q_load_offset: 15.392, tau_load_bias: 8.702}}
    noise_sigma: {q_load: 0.0008292601220377172, q_motor: 0.01786141690785008, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.4433, 0, 0.9616, 0.9608, -0.9868, -0.4938, 0.013, 0, 0.9332, 0.0147]
      - [0.4433, 1, 0, 0.4443, 0.3236, -0.3348, -0.9145, 0.1059, 0, 0.4202, -0.2271]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9616, 0.4443, 0, 1, 0.9794, -0.9498, -0.5486, 0.1756, 0, 0.9901, 0.0079]
      - [0.9608, 0.3236, 0, 0.9794, 1, -0.9679, -0.3999, 0.0414, 0, 0.9755, 0.1042]
      - [-0.9868, -0.3348, 0, -0.9498, -0.9679, 1, 0.386, 0.0083, 0, -0.9263, -0.0851]
      - [-0.4938, -0.9145, 0, -0.5486, -0.3999, 0.386, 1, -0.4448, 0, -0.5145, 0.3519]
      - [0.013, 0.1059, 0, 0.1756, 0.0414, 0.0083, -0.4448, 1, 0, 0.1656, -0.5605]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9332, 0.4202, 0, 0.9901, 0.9755, -0.9263, -0.5145, 0.1656, 0, 1, 0.0126]
      - [0.0147, -0.2271, 0, 0.0079, 0.1042, -0.0851, 0.3519, -0.5605, 0, 0.0126, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004745989646579084, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0011862603013641664, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1900.6851652926252, sigma: 27.821826035674587, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 93514.89625793282, posterior_sigma_log: 0.23016040475711877, posterior_over_prior_sigma: 0.14300670002797816}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2017.8149129701749, posterior_sigma_log: 0.2972882343239415, posterior_over_prior_sigma: 0.15277593082510357}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0011862603013641664, posterior_over_prior_sigma: 0.11862603013641664}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 3
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 178.84113220392192, degrees_of_freedom: 3.64125242971027, threshold: 8.900044024836477}
      records:
        - {start: 1, outcome: plant, objective: 336155258.8660762, statistic: 518.796718477837, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 542726001.5316181, statistic: 926.8793819464951, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 77456034.74246384, statistic: 0, in_set: true, same_as_best: true}
        - {start: 4, outcome: plant, objective: 210187128.25377125, statistic: 267.6656645131185, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 1159585833.2470531, statistic: 1606.8263520199396, in_set: false, same_as_best: false}
        - {start: 6, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 84793937.75451021, statistic: 13.84349781478373, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 208366539.1696451, statistic: 269.2338425241235, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 185108705.94254568, statistic: 222.5795168537256, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 162495706.74232146, statistic: 177.25577121157446, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 210885444.66224787, statistic: 271.44413258192327, in_set: false, same_as_best: false}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 216028773.21492398, statistic: 281.48482602006567, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 72.4043, rmse: 0.004340230442718597, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.0723, rmse: 1.1201079188132363, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 64037
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 66}
        - {stage: 'full segments', termination: converged, iterations: 180}
        - {stage: 're-solve 1', termination: converged, iterations: 272}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
