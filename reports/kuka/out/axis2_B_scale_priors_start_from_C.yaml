# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3335.12874317315  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 974.6205838209381  # N m
    k_s: 3914877.9537826353  # N m/rad
    k_d: 111052.9982458309  # N m s/rad
    J_motor: 0.004002364517200241  # kg m^2
    b_motor: 0.03268790472203792  # N m s/rad
    tau_c_motor: 1.852192217457824  # N m
  uncertainty:  # 1-sigma
    J_load: 319.59412955537687
    g_load: 573.6179912864833
    k_s: 893177.4030394305
    k_d: 34259.86825489482
    J_motor: 0.0008689701632075045
    b_motor: 0.0023329957076280734
    tau_c_motor: 0.18579036887515674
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 863, initial_cost: 4176199726.1059275, final_cost: 5277.880516873002, measurement_residuals: 5002, residual_rms_sigma: 122.2903, loss: none, rk4_substeps: 1, step_stiffness: 27.38761741426276}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 194, bandwidth_s: 0.776, score_rho: 0.9785, sigma_over_white: {J_load: 13.299, g_load: 13.595, k_s: 9.133, k_d: 5.972, J_motor: 4.893, b_motor: 5.509, tau_c_motor: 8.599, q_load_offset: 9.432, tau_load_bias: 14.565}}
    noise_sigma: {q_load: 0.00024719446107496527, q_motor: 0.033801659232989764, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.9211, -0.0538, -0.1295, -0.0819, -0.2828, 0.3962, 0, 0.1163, 0.7451]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9211, 0, 1, 0.143, 0.1384, 0.1906, -0.2171, 0.2789, 0, 0.2863, 0.8869]
      - [-0.0538, 0, 0.143, 1, 0.3948, 0.2997, 0.2001, -0.0423, 0, 0.9624, 0.1926]
      - [-0.1295, 0, 0.1384, 0.3948, 1, 0.8921, 0.3935, -0.49, 0, 0.3427, 0.2086]
      - [-0.0819, 0, 0.1906, 0.2997, 0.8921, 1, 0.3003, -0.379, 0, 0.275, 0.2213]
      - [-0.2828, 0, -0.2171, 0.2001, 0.3935, 0.3003, 1, -0.7619, 0, 0.167, -0.1668]
      - [0.3962, 0, 0.2789, -0.0423, -0.49, -0.379, -0.7619, 1, 0, 0.0499, 0.1667]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1163, 0, 0.2863, 0.9624, 0.3427, 0.275, 0.167, 0.0499, 0, 1, 0.2623]
      - [0.7451, 0, 0.8869, 0.1926, 0.2086, 0.2213, -0.1668, 0.1667, 0, 0.2623, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00054467564090185, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00012632994113548354, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1870.4048622538487, sigma: 62.50646126975749, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 893177.4030394305, posterior_sigma_log: 0.2281494885878688, posterior_over_prior_sigma: 0.14175724756155236}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 34259.86825489482, posterior_sigma_log: 0.3085001647506711, posterior_over_prior_sigma: 0.1585377232861649}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00012632994113548354, posterior_over_prior_sigma: 0.012632994113548355}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 73.9983, rmse: 0.0040895244994505475, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.9613, rmse: 1.0831272635766556, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 88294
      non_finite_evaluations: 0
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 40}
        - {stage: 'full segments', termination: converged, iterations: 637}
        - {stage: 're-solve 1', termination: converged, iterations: 186}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
