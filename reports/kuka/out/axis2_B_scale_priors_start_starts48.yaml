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
    J_load: 524.0270175694197
    g_load: 686.8913951916949
    k_s: 81675.08942624457
    k_d: 2958.0616626970336
    J_motor: 0.0015383956578852258
    b_motor: 0.0030316540769008493
    tau_c_motor: 0.23591667850267206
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9887, sigma_over_white: {J_load: 10.685, g_load: 8.348, k_s: 13.709, k_d: 9.205, J_motor: 6.735, b_motor: 7.049, tau_c_motor: 11.09, q_load_offset: 14.254, tau_load_bias: 8.435}}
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
    load_bias: {value: -1834.7882067550877, sigma: 56.70945628587271, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 81675.08942624457, posterior_sigma_log: 0.2527330755495048, posterior_over_prior_sigma: 0.157031888957601}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2958.0616626970336, posterior_sigma_log: 0.24203925624841197, posterior_over_prior_sigma: 0.12438357257446624}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0015856897166757488, posterior_over_prior_sigma: 0.1585689716675749}
    not_identifiable: []
    starts:
      count: 48
      factor: 10
      seed: 1
      best: 16
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 209.22646684882324, degrees_of_freedom: 3.662104407223769, threshold: 8.934546130920925}
      records:
        - {start: 1, outcome: plant, objective: 175803561.59288606, statistic: 218.42427327900035, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 221965135.29373172, statistic: 287.18979422931517, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 152345210.55158705, statistic: 185.15543822589902, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 162093822.27007994, statistic: 197.9613634835313, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 179955376.11189616, statistic: 223.88735612489575, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 249539558.60669, statistic: 327.08442673621573, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 249081670.91402844, statistic: 326.38946066416355, in_set: false, same_as_best: false}
        - {start: 9, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 170601053.85617393, statistic: 210.10551497360467, in_set: false, same_as_best: false}
        - {start: 12, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 178488789.0596423, statistic: 221.88862677770152, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 142163021.63009888, statistic: 169.21906935380707, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 27469186.242737893, statistic: 0, in_set: true, same_as_best: true}
        - {start: 17, outcome: plant, objective: 48373234.106899135, statistic: 29.25595866741125, in_set: false, same_as_best: false}
        - {start: 18, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 19, outcome: plant, objective: 158449836.34899068, statistic: 192.08650638311062, in_set: false, same_as_best: false}
        - {start: 20, outcome: plant, objective: 654103946.6811347, statistic: 928.237034263312, in_set: false, same_as_best: false}
        - {start: 21, outcome: plant, objective: 220225501.18562648, statistic: 284.2508590887128, in_set: false, same_as_best: false}
        - {start: 22, outcome: plant, objective: 337707622.0018911, statistic: 458.2544639964556, in_set: false, same_as_best: false}
        - {start: 23, outcome: plant, objective: 255741084.88222846, statistic: 336.4009391284506, in_set: false, same_as_best: false}
        - {start: 24, outcome: plant, objective: 167662802.79888782, statistic: 205.86852531690315, in_set: false, same_as_best: false}
        - {start: 25, outcome: plant, objective: 158699818.7654312, statistic: 192.98006362809915, in_set: false, same_as_best: false}
        - {start: 26, outcome: plant, objective: 162100658.8177694, statistic: 197.6227289825169, in_set: false, same_as_best: false}
        - {start: 27, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 28, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 29, outcome: plant, objective: 594793721.8064635, statistic: 839.0657466627653, in_set: false, same_as_best: false}
        - {start: 30, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 31, outcome: plant, objective: 671141836.9559007, statistic: 952.581391117965, in_set: false, same_as_best: false}
        - {start: 32, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 33, outcome: plant, objective: 53326675.86750348, statistic: 41.00529507438053, in_set: false, same_as_best: false}
        - {start: 34, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 35, outcome: plant, objective: 212396452.09112123, statistic: 272.3470523770333, in_set: false, same_as_best: false}
        - {start: 36, outcome: plant, objective: 500937992.2834793, statistic: 711.0174647678381, in_set: false, same_as_best: false}
        - {start: 37, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 38, outcome: plant, objective: 209542410.71547619, statistic: 267.82606789452524, in_set: false, same_as_best: false}
        - {start: 39, outcome: plant, objective: 221436937.54076952, statistic: 288.62575212375674, in_set: false, same_as_best: false}
        - {start: 40, outcome: plant, objective: 85383138.67819601, statistic: 85.02534675188274, in_set: false, same_as_best: false}
        - {start: 41, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 42, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 43, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 44, outcome: not_identifiable, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 45, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 46, outcome: plant, objective: 170142416.31611067, statistic: 209.42221089077066, in_set: false, same_as_best: false}
        - {start: 47, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 48, outcome: plant, objective: 359336701.2821426, statistic: 493.5254130573935, in_set: false, same_as_best: false}
      widened: {}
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
