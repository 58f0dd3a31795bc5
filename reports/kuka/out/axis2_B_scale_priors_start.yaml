# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 5.42673466826193  # kg m^2
    b_load: 8.073714223022179e-206  # N m s/rad
    g_load: 1163.7724750081377  # N m
    k_s: 403067.0633881272  # N m/rad
    k_d: 7.421283938361156  # N m s/rad
    J_motor: 0.05183822357670905  # kg m^2
    b_motor: 0.033582015399225604  # N m s/rad
    tau_c_motor: 1.7766301426557953  # N m
  uncertainty:  # 1-sigma
    J_load: 3.0234828748939813
    g_load: 224.88090204615287
    k_s: 224908.845640762
    k_d: 23.59653844286271
    J_motor: 0.0017368141255090863
    b_motor: 0.001297523636168126
    tau_c_motor: 0.08158581190324864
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1226, initial_cost: 3695157472.4067183, final_cost: 7627.562275053009, measurement_residuals: 5002, residual_rms_sigma: 125.6599, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 131, bandwidth_s: 0.524, score_rho: 0.7629, sigma_over_white: {J_load: 13.573, g_load: 6.215, k_s: 13.714, k_d: 3.46, J_motor: 6.536, b_motor: 4.091, tau_c_motor: 6.836, q_load_offset: 13.428, tau_load_bias: 8.523}}
    noise_sigma: {q_load: 0.0005131657739125801, q_motor: 0.04010666097851993, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3792, 1, 0.1685, 0.2341, 0.0802, 0.1333, 0, 0.9994, 0.3697]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3792, 0, 1, 0.3783, 0.1411, 0.9429, -0.4847, 0.6976, 0, 0.3978, 0.8932]
      - [1, 0, 0.3783, 1, 0.1702, 0.2333, 0.0809, 0.1325, 0, 0.9994, 0.3688]
      - [0.1685, 0, 0.1411, 0.1702, 1, 0.1287, -0.0765, 0.1272, 0, 0.1713, 0.1164]
      - [0.2341, 0, 0.9429, 0.2333, 0.1287, 1, -0.4487, 0.6505, 0, 0.2523, 0.802]
      - [0.0802, 0, -0.4847, 0.0809, -0.0765, -0.4487, 1, -0.7755, 0, 0.0577, -0.5872]
      - [0.1333, 0, 0.6976, 0.1325, 0.1272, 0.6505, -0.7755, 1, 0, 0.1504, 0.7818]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9994, 0, 0.3978, 0.9994, 0.1713, 0.2523, 0.0577, 0.1504, 0, 1, 0.3894]
      - [0.3697, 0, 0.8932, 0.3688, 0.1164, 0.802, -0.5872, 0.7818, 0, 0.3894, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004763478293223236, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0025607847166878505, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1840.5444998797893, sigma: 25.204138936200025, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 224908.845640762, posterior_sigma_log: 0.5579936096743026, posterior_over_prior_sigma: 0.3467009229516644}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 23.59653844286271, posterior_sigma_log: 3.1795762887996357, posterior_over_prior_sigma: 1.6339789842522965}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0025607847166878505, posterior_over_prior_sigma: 0.25607847166878506}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 2.67 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 75.5586, rmse: 0.0038441223353844465, white: false, lags_outside: 20}, q_motor: {fit_percent: 75.352, rmse: 1.025279694917096, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 191682
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 293}
        - {stage: 'full segments', termination: converged, iterations: 515}
        - {stage: 're-solve 1', termination: converged, iterations: 418}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 2.67 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
