# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 55.21963368874536  # kg m^2
    b_load: 6.328802908415496e-32  # N m s/rad
    g_load: 0  # N m
    k_s: 978498.6103208438  # N m/rad
    k_d: 37734.48328592823  # N m s/rad
    J_motor: 0.028452746746623608  # kg m^2
    b_motor: 2.7931774522791207e-15  # N m s/rad
    tau_c_motor: 2.8015546976318215  # N m
  uncertainty:  # 1-sigma
    J_load: 32.99013304316834
    b_load: 44.29803035063166
    k_s: 778097.3072243336
    k_d: 21504.95455910366
    J_motor: 0.001037209757789033
    b_motor: 0.002185679844675464
    tau_c_motor: 0.11141957687308537
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 72.12558187350866, b_load: 14.420402788776997, g_load: 0, k_s: 988669.3956763484, k_d: 21.79104448659791, J_motor: 0.020525136015284665, b_motor: 0.01298625129861942, tau_c_motor: 1.9153369935680413, tau_sensor_offset: 0, q_load_offset: -0.0003455647941023566, tau_load_bias: -2861.266922378062}, sigma: {J_load: 5.144559393910953, b_load: 12.429977378400395, g_load: 0, k_s: 36363.353311286344, k_d: 815.0243124415514, J_motor: 0.0001948265650893255, b_motor: 0.0005585917205484943, tau_c_motor: 0.024789303274290762, tau_sensor_offset: 0, q_load_offset: 9.378311702893355e-05, tau_load_bias: 4.586635051628674}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1911, initial_cost: 7561186799.79262, final_cost: 1723484296.2977414, measurement_residuals: 5002, residual_rms_sigma: 412.2418, loss: none, rk4_substeps: 1, step_stiffness: 14.922400345910779}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 78, bandwidth_s: 0.312, score_rho: 0.94, sigma_over_white: {J_load: 2.568, b_load: 0.749, k_s: 2.958, k_d: 2.579, J_motor: 3.428, b_motor: 2.11, tau_c_motor: 6.515, q_load_offset: 2.959, tau_load_bias: 3.199}}
    noise_sigma: {q_load: 0.00036192552763930316, q_motor: 0.0929325487004413, tau_load: 1}
    data_noise_sigma: {q_load: 8.588040516141045e-07, q_motor: 0.00023069091078782163}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.3296, 0, 0.9413, 0.9998, -0.5623, -0.2721, 0.1338, 0, 0.9422, -0.6668]
      - [0.3296, 1, 0, 0.3421, 0.3292, -0.3772, -0.2813, 0.0989, 0, 0.344, -0.2418]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9413, 0.3421, 0, 1, 0.9471, -0.6037, -0.265, 0.1289, 0, 1, -0.5432]
      - [0.9998, 0.3292, 0, 0.9471, 1, -0.5649, -0.2683, 0.1294, 0, 0.9479, -0.6598]
      - [-0.5623, -0.3772, 0, -0.6037, -0.5649, 1, -0.0427, 0.2336, 0, -0.6023, 0.0422]
      - [-0.2721, -0.2813, 0, -0.265, -0.2683, -0.0427, 1, -0.8022, 0, -0.2677, 0.6728]
      - [0.1338, 0.0989, 0, 0.1289, 0.1294, 0.2336, -0.8022, 1, 0, 0.1315, -0.7334]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9422, 0.344, 0, 1, 0.9479, -0.6023, -0.2677, 0.1315, 0, 1, -0.5465]
      - [-0.6668, -0.2418, 0, -0.5432, -0.6598, 0.0422, 0.6728, -0.7334, 0, -0.5465, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00038141151982883147, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.002333787897055086, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2882.033738135152, sigma: 3.744486735027744, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 778097.3072243336, posterior_sigma_log: 0.7951951070928964, posterior_over_prior_sigma: 0.4940824998276883}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 21504.95455910366, posterior_sigma_log: 0.56990192223258, posterior_over_prior_sigma: 0.29287165314865743}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.002333787897055086, posterior_over_prior_sigma: 0.2333787897055086}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 0
      records:
        - {start: 1, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: not_identifiable, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 9, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 64.2972, rmse: 0.006504672648962354, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.7522, rmse: 1.6385583217514008, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 492384
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 911}
      equation_error_condition_number: 116.65580070697906
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
