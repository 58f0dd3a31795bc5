# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 22.6404015629408  # kg m^2
    b_load: 8.075871592855517e-206  # N m s/rad
    g_load: 455.5173493959557  # N m
    k_s: 360109.3008304769  # N m/rad
    k_d: 61.44107699570761  # N m s/rad
    J_motor: 0.04594799872100143  # kg m^2
    b_motor: 0.03187820233143691  # N m s/rad
    tau_c_motor: 1.9125872151887833  # N m
  uncertainty:  # 1-sigma
    J_load: 20.307390657834556
    g_load: 270.9147703366982
    k_s: 321660.0947630879
    k_d: 69.96006828155576
    J_motor: 0.001938132625365373
    b_motor: 0.0012507723033042268
    tau_c_motor: 0.09747470869518567
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_start_no_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_start_no_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_start_no_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 155, initial_cost: 3695157471.0843983, final_cost: 6732.50205628281, measurement_residuals: 5002, residual_rms_sigma: 132.0803, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 158, bandwidth_s: 0.632, score_rho: 0.9365, sigma_over_white: {J_load: 11.302, g_load: 8.567, k_s: 11.326, k_d: 7.505, J_motor: 9.435, b_motor: 3.886, tau_c_motor: 5.88, q_load_offset: 11.305, tau_load_bias: 8.765}}
    noise_sigma: {q_load: 0.0002955273146553309, q_motor: 0.041406213350148435, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.7019, 1, 0.8777, 0.5527, 0.157, 0.0532, 0, 0.9999, 0.6937]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.7019, 0, 1, 0.7029, 0.6341, 0.9443, -0.2608, 0.3476, 0, 0.7107, 0.9298]
      - [1, 0, 0.7029, 1, 0.8782, 0.5539, 0.1566, 0.0536, 0, 0.9999, 0.6945]
      - [0.8777, 0, 0.6341, 0.8782, 1, 0.5183, 0.2175, -0.0644, 0, 0.879, 0.596]
      - [0.5527, 0, 0.9443, 0.5539, 0.5183, 1, -0.3449, 0.4191, 0, 0.5617, 0.8195]
      - [0.157, 0, -0.2608, 0.1566, 0.2175, -0.3449, 1, -0.8448, 0, 0.1519, -0.2427]
      - [0.0532, 0, 0.3476, 0.0536, -0.0644, 0.4191, -0.8448, 1, 0, 0.0542, 0.2776]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9999, 0, 0.7107, 0.9999, 0.879, 0.5617, 0.1519, 0.0542, 0, 1, 0.7032]
      - [0.6937, 0, 0.9298, 0.6945, 0.596, 0.8195, -0.2427, 0.2776, 0, 0.7032, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005440209854152381, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.004807747101886496, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1919.187891489064, sigma: 28.631871634876376, estimated: true}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 76.451, rmse: 0.0037037707666442436, white: false, lags_outside: 20}, q_motor: {fit_percent: 76.1554, rmse: 0.9918606821743846, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 33826
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 81}
        - {stage: 'full segments', termination: converged, iterations: 40}
        - {stage: 're-solve 1', termination: converged, iterations: 34}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
