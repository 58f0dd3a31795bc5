# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 48.2748397397307  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 3872.667418237288  # N m
    k_s: 428921.897895218  # N m/rad
    k_d: 1152.7768421491098  # N m s/rad
    J_motor: 0.046634939083776784  # kg m^2
    b_motor: 0.030718261992452547  # N m s/rad
    tau_c_motor: 2.138229943342037  # N m
  uncertainty:  # 1-sigma
    J_load: 32.52533173548837
    g_load: 918.57856141138
    k_s: 284665.3917402977
    k_d: 1164.6754885063324
    J_motor: 0.005134786430945843
    b_motor: 0.0017659074502674535
    tau_c_motor: 0.10725548658986135
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1033, initial_cost: 1682540396.78464, final_cost: 6874.469969081068, measurement_residuals: 5002, residual_rms_sigma: 217.0685, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9631, sigma_over_white: {J_load: 10.165, g_load: 10.702, k_s: 21.561, k_d: 3.958, J_motor: 13.372, b_motor: 2.835, tau_c_motor: 3.861, q_load_offset: 21.741, tau_load_bias: 4.721}}
    noise_sigma: {q_load: 0.0008887746437038314, q_motor: 0.06627248727141671, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.5044, 0.9751, 0.9128, 0.2183, -0.0962, 0.1147, 0, 0.9732, 0.6608]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5044, 0, 1, 0.5249, 0.7255, 0.9322, -0.5372, 0.8197, 0, 0.5281, -0.0631]
      - [0.9751, 0, 0.5249, 1, 0.8785, 0.246, -0.1644, 0.1785, 0, 0.9973, 0.6176]
      - [0.9128, 0, 0.7255, 0.8785, 1, 0.527, -0.3229, 0.3797, 0, 0.8718, 0.4581]
      - [0.2183, 0, 0.9322, 0.246, 0.527, 1, -0.6321, 0.866, 0, 0.2368, -0.3597]
      - [-0.0962, 0, -0.5372, -0.1644, -0.3229, -0.6321, 1, -0.7865, 0, -0.1511, 0.0848]
      - [0.1147, 0, 0.8197, 0.1785, 0.3797, 0.866, -0.7865, 1, 0, 0.1871, -0.2341]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9732, 0, 0.5281, 0.9973, 0.8718, 0.2368, -0.1511, 0.1871, 0, 1, 0.6455]
      - [0.6608, 0, -0.0631, 0.6176, 0.4581, -0.3597, 0.0848, -0.2341, 0, 0.6455, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005140971207442471, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.003636317324228803, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2272.8469430978776, sigma: 26.362823516420963, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 284665.3917402977, posterior_sigma_log: 0.6636765181194808, posterior_over_prior_sigma: 0.41236540595451865}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 1164.6754885063324, posterior_sigma_log: 1.010321725699347, posterior_over_prior_sigma: 0.5192026600970404}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.003636317324228803, posterior_over_prior_sigma: 0.3636317324228803}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 63.4712, rmse: 0.00611135480431352, white: false, lags_outside: 20}, q_motor: {fit_percent: 62.3186, rmse: 1.6547760971217906, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 305874
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 764}
        - {stage: 'full segments', termination: converged, iterations: 52}
        - {stage: 're-solve 1', termination: converged, iterations: 217}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
