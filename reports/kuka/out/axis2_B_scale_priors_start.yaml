# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 26.08816880461268  # kg m^2
    b_load: 6.968819249533781e-64  # N m s/rad
    g_load: 583.0652243494292  # N m
    k_s: 360510.8438801767  # N m/rad
    k_d: 122.1374874694277  # N m s/rad
    J_motor: 0.04688342382473291  # kg m^2
    b_motor: 0.03180599630466891  # N m s/rad
    tau_c_motor: 1.9157305977840067  # N m
  uncertainty:  # 1-sigma
    J_load: 18.67160684437779
    g_load: 298.6297004526795
    k_s: 257071.36279537107
    k_d: 105.88485599310842
    J_motor: 0.0024115492168256514
    b_motor: 0.0010674456025840922
    tau_c_motor: 0.07834723436769861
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1036, initial_cost: 477247224.42195404, final_cost: 11137.748482536848, measurement_residuals: 5002, residual_rms_sigma: 171.37, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 183, bandwidth_s: 0.732, score_rho: 0.9269, sigma_over_white: {J_load: 11.153, g_load: 9.324, k_s: 11.242, k_d: 5.902, J_motor: 10.828, b_motor: 3.11, tau_c_motor: 5.17, q_load_offset: 11.243, tau_load_bias: 10}}
    noise_sigma: {q_load: 0.0004166921460195388, q_motor: 0.04545621292396654, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.5646, 1, 0.6289, 0.487, -0.2744, 0.5066, 0, 0.9996, 0.5551]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5646, 0, 1, 0.567, 0.3637, 0.9629, -0.6545, 0.6905, 0, 0.5823, 0.8792]
      - [1, 0, 0.567, 1, 0.629, 0.4895, -0.2772, 0.5103, 0, 0.9996, 0.5572]
      - [0.6289, 0, 0.3637, 0.629, 1, 0.3303, -0.2019, 0.329, 0, 0.6325, 0.408]
      - [0.487, 0, 0.9629, 0.4895, 0.3303, 1, -0.6593, 0.6919, 0, 0.5027, 0.7741]
      - [-0.2744, 0, -0.6545, -0.2772, -0.2019, -0.6593, 1, -0.7499, 0, -0.2908, -0.6132]
      - [0.5066, 0, 0.6905, 0.5103, 0.329, 0.6919, -0.7499, 1, 0, 0.515, 0.5852]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9996, 0, 0.5823, 0.9996, 0.6325, 0.5027, -0.2908, 0.515, 0, 1, 0.577]
      - [0.5551, 0, 0.8792, 0.5572, 0.408, 0.7741, -0.6132, 0.5852, 0, 0.577, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005394605225620168, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0037961437264414353, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1897.7779681075474, sigma: 33.663059646249685, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 257071.36279537107, posterior_sigma_log: 0.7130752574000634, posterior_over_prior_sigma: 0.44305856839274677}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 105.88485599310842, posterior_sigma_log: 0.8669316700952483, posterior_over_prior_sigma: 0.4455147482097877}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0037961437264414353, posterior_over_prior_sigma: 0.37961437264414355}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 76.4382, rmse: 0.0037057800146800407, white: false, lags_outside: 20}, q_motor: {fit_percent: 76.1464, rmse: 0.9922321590056343, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 142864
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 177, initial_cost: 477247224.42195404, final_cost: 27051402.28302578, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 65, initial_cost: 6920155263.41476, final_cost: 206744828.72428375, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 794, initial_cost: 11661.313363203426, final_cost: 11137.748482536848, weights: residuals}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
