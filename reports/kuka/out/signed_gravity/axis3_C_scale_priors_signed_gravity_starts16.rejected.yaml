# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 23.18055194998442  # kg m^2
    b_load: 2.854061655958758e-10  # N m s/rad
    g_load: -1220.7663756906122  # N m
    k_s: 1918522.0739815873  # N m/rad
    k_d: 2317.4560762136275  # N m s/rad
    J_motor: 0.021761293425924377  # kg m^2
    b_motor: 0.00200809686363025  # N m s/rad
    tau_c_motor: 2.8318763681121144  # N m
  uncertainty:  # 1-sigma
    J_load: 10.704395617438246
    g_load: 107.54900940357189
    k_s: 297477.987775969
    k_d: 1574.4729192320187
    J_motor: 0.0011263151183865893
    b_motor: 0.0019237337112227087
    tau_c_motor: 0.12455197443079868
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 48.3989308728136, b_load: 24.836511763130787, g_load: -603.4293634079914, k_s: 1687799.8277361782, k_d: 22.969118266650213, J_motor: 0.01940712596697718, b_motor: 0.013901881248333544, tau_c_motor: 1.8521115599547955, tau_sensor_offset: 0, q_load_offset: 0.0008527745407222361, tau_load_bias: -2928.060318893341}, sigma: {J_load: 5.220603910779484, b_load: 12.282092885829032, g_load: 26.29619426162987, k_s: 44955.98772079498, k_d: 797.1047599688147, J_motor: 0.00019006525335417792, b_motor: 0.0005299058578566219, tau_c_motor: 0.023601459215424232, tau_sensor_offset: 0, q_load_offset: 6.789010420480745e-05, tau_load_bias: 5.258970640790879}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1060, initial_cost: 1587018652.9362264, final_cost: 743376422.785232, measurement_residuals: 5002, residual_rms_sigma: 349.612, loss: none, rk4_substeps: 1, step_stiffness: 15.26136964174057}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 42, bandwidth_s: 0.168, score_rho: 0.8647, sigma_over_white: {J_load: 3.134, g_load: 4.553, k_s: 1.363, k_d: 2.048, J_motor: 6.54, b_motor: 5.423, tau_c_motor: 7.728, q_load_offset: 1.368, tau_load_bias: 1.814}}
    noise_sigma: {q_load: 0.00031145122067316575, q_motor: 0.07752622461708658, tau_load: 1}
    data_noise_sigma: {q_load: 8.588040516141045e-07, q_motor: 0.00023069091078782163}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, -0.2912, 0.8821, -0.2415, -0.3498, -0.1393, 0.1521, 0, 0.8805, -0.2529]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [-0.2912, 0, 1, -0.4383, -0.1103, 0.79, -0.1049, 0.1762, 0, -0.4506, 0.298]
      - [0.8821, 0, -0.4383, 1, -0.1599, -0.4451, -0.0161, -0.0234, 0, 0.9996, -0.2638]
      - [-0.2415, 0, -0.1103, -0.1599, 1, -0.1779, 0.3234, -0.409, 0, -0.1557, 0.0399]
      - [-0.3498, 0, 0.79, -0.4451, -0.1779, 1, -0.3396, 0.4043, 0, -0.455, 0.1742]
      - [-0.1393, 0, -0.1049, -0.0161, 0.3234, -0.3396, 1, -0.9393, 0, -0.0126, 0.2782]
      - [0.1521, 0, 0.1762, -0.0234, -0.409, 0.4043, -0.9393, 1, 0, -0.0295, -0.2779]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.8805, 0, -0.4506, 0.9996, -0.1557, -0.455, -0.0126, -0.0295, 0, 1, -0.2599]
      - [-0.2529, 0, 0.298, -0.2638, 0.0399, 0.1742, 0.2782, -0.2779, 0, -0.2599, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.0010320485189909163, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0002358613780376543, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -3037.9101408398637, sigma: 4.23346686532859, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 297477.987775969, posterior_sigma_log: 0.15505580665986335, posterior_over_prior_sigma: 0.09634158948409402}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 1574.4729192320187, posterior_sigma_log: 0.6793970920926662, posterior_over_prior_sigma: 0.34914103943725}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0002358613780376543, posterior_over_prior_sigma: 0.02358613780376543}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 0
      records:
        - {start: 1, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 9, outcome: not_identifiable, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 65.205, rmse: 0.00633928508997457, white: false, lags_outside: 20}, q_motor: {fit_percent: 65.6449, rmse: 1.5970580097854556, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 363232
      non_finite_evaluations: 6
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 60}
      equation_error_condition_number: 159.65280128655567
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
