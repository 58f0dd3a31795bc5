# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.566840476233895  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 77.56082302556608  # N m
    k_s: 99896.02188214548  # N m/rad
    k_d: 3.1740942924107785  # N m s/rad
    J_motor: 0.025781430562646212  # kg m^2
    b_motor: 0.029441860468405533  # N m s/rad
    tau_c_motor: 2.082085491746082  # N m
  uncertainty:  # 1-sigma
    J_load: 5.719620502755862
    g_load: 102.50333779109023
    k_s: 124599.75836075601
    k_d: 5.981079125305097
    J_motor: 0.001484807711466647
    b_motor: 0.0018865689328370465
    tau_c_motor: 0.11238166138227572
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 705, initial_cost: 3357796873.385306, final_cost: 6753.743901299842, measurement_residuals: 5002, residual_rms_sigma: 330.0231, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 52, bandwidth_s: 0.208, score_rho: 0.8971, sigma_over_white: {J_load: 3.996, g_load: 3.87, k_s: 3.985, k_d: 2.368, J_motor: 8.793, b_motor: 3.724, tau_c_motor: 5.405, q_load_offset: 3.981, tau_load_bias: 4.944}}
    noise_sigma: {q_load: 0.0004865826819116867, q_motor: 0.11371119073933794, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.9816, 1, 0.7623, 0.5549, -0.4444, 0.4194, 0, 1, -0.0577]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9816, 0, 1, 0.9815, 0.7546, 0.6383, -0.5168, 0.479, 0, 0.9807, -0.1686]
      - [1, 0, 0.9815, 1, 0.7612, 0.5541, -0.4433, 0.418, 0, 1, -0.0565]
      - [0.7623, 0, 0.7546, 0.7612, 1, 0.4692, -0.4326, 0.4385, 0, 0.7605, -0.135]
      - [0.5549, 0, 0.6383, 0.5541, 0.4692, 1, -0.5874, 0.6637, 0, 0.5498, -0.6245]
      - [-0.4444, 0, -0.5168, -0.4433, -0.4326, -0.5874, 1, -0.8523, 0, -0.4388, 0.6645]
      - [0.4194, 0, 0.479, 0.418, 0.4385, 0.6637, -0.8523, 1, 0, 0.4124, -0.8088]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [1, 0, 0.9807, 1, 0.7605, 0.5498, -0.4388, 0.4124, 0, 1, -0.0495]
      - [-0.0577, 0, -0.1686, -0.0565, -0.135, -0.6245, 0.6645, -0.8088, 0, -0.0495, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.02332633569197364, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.029362341041753975, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2353.9850104708257, sigma: 20.878200800634783, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 124599.75836075601, posterior_sigma_log: 1.2472944969495914, posterior_over_prior_sigma: 0.7749876446387384}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 5.981079125305097, posterior_sigma_log: 1.8843419805157604, posterior_over_prior_sigma: 0.9683602202447824}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.029362341041753975, posterior_over_prior_sigma: 2.9362341041753974}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0.665 of its prior''s (posterior variance 0.601 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 7.4e-05 rad, 3.04e+04 times the load encoder''s smallest step (2.4e-09 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0.0664 of its prior''s (posterior variance 0.938 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 7.4e-05 rad, 3.04e+04 times the load encoder''s smallest step (2.4e-09 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 8.62 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 44.1323, rmse: 0.00934678441534588, white: false, lags_outside: 20}, q_motor: {fit_percent: 43.0805, rmse: 2.499615967788785, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 236171
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 635}
        - {stage: 'full segments', termination: converged, iterations: 18}
        - {stage: 're-solve 1', termination: converged, iterations: 52}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from this log: the data''s information on it is 0.665 of its prior''s (posterior variance 0.601 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 7.4e-05 rad, 3.04e+04 times the load encoder''s smallest step (2.4e-09 rad)'
      - 'k_d is not identifiable from this log: the data''s information on it is 0.0664 of its prior''s (posterior variance 0.938 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 7.4e-05 rad, 3.04e+04 times the load encoder''s smallest step (2.4e-09 rad)'
      - 'q_load_offset is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 8.62 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
