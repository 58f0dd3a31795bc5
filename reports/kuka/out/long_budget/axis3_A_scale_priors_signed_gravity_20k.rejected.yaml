# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 120.4621897646878  # kg m^2
    b_load: 194.87107456880395  # N m s/rad
    g_load: 1977.6053174731828  # N m
    k_s: 6538907.824421753  # N m/rad
    k_d: 88581.14034058618  # N m s/rad
    J_motor: 0.11024549581567043  # kg m^2
    b_motor: 3.604951261686505e-09  # N m s/rad
    tau_c_motor: 3.4355956262217653  # N m
  uncertainty:  # 1-sigma
    J_load: 168.33875239998787
    b_load: 431.28330054877915
    g_load: 620.3183628449848
    k_s: 8099576.214301797
    k_d: 121298.59411135603
    J_motor: 0.016152542684177255
    tau_c_motor: 0.49903128812934267
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181199432e-05, tau_motor: 0.003943320402733124}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 36.78352073402355, b_load: 6.409548494760472, g_load: -600.1115591539924, k_s: 2172559.4627972962, k_d: -713.6838826868693, J_motor: 0.018223078005770575, b_motor: 0.017448102492126548, tau_c_motor: 2.1195013380028973, tau_sensor_offset: 0, q_load_offset: 0.0010762084179427223, tau_load_bias: -2996.881368408778}, sigma: {J_load: 9.821594941953345, b_load: 18.547841113318377, g_load: 19.811124275187375, k_s: 40265.38439194847, k_d: 1428.5301941176301, J_motor: 0.00042085156892511424, b_motor: 0.0005744912486266298, tau_c_motor: 0.03376145983747041, tau_sensor_offset: 0, q_load_offset: 4.419421626167486e-05, tau_load_bias: 8.63725525336193}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 8858, initial_cost: 3191877541.749209, final_cost: 5788.1151959939125, measurement_residuals: 5002, residual_rms_sigma: 214.3637, loss: none, rk4_substeps: 1, step_stiffness: 18.60312118060761}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9365, sigma_over_white: {J_load: 3.012, b_load: 6.296, g_load: 6.72, k_s: 10.854, k_d: 3.393, J_motor: 6.67, tau_c_motor: 7.586, q_load_offset: 10.216, tau_load_bias: 6.586}}
    noise_sigma: {q_load: 0.00033954433084663964, q_motor: 0.06355647839649202, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655014003662e-06, q_motor: 0.00023643922605824408}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.1999, 0.7404, 0.7967, 0.9962, 0.5159, 0, 0.1971, 0, 0.774, 0.5085]
      - [-0.1999, 1, -0.4637, -0.291, -0.2416, -0.665, 0, -0.5821, 0, -0.332, -0.1793]
      - [0.7404, -0.4637, 1, 0.833, 0.776, 0.8793, 0, 0.4376, 0, 0.8547, 0.8271]
      - [0.7967, -0.291, 0.833, 1, 0.8363, 0.6693, 0, 0.287, 0, 0.995, 0.5994]
      - [0.9962, -0.2416, 0.776, 0.8363, 1, 0.569, 0, 0.2486, 0, 0.8187, 0.539]
      - [0.5159, -0.665, 0.8793, 0.6693, 0.569, 1, 0, 0.7262, 0, 0.7189, 0.6302]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0]
      - [0.1971, -0.5821, 0.4376, 0.287, 0.2486, 0.7262, 0, 1, 0, 0.3386, 0.1808]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.774, -0.332, 0.8547, 0.995, 0.8187, 0.7189, 0, 0.3386, 0, 1, 0.6299]
      - [0.5085, -0.1793, 0.8271, 0.5994, 0.539, 0.6302, 0, 0.1808, 0, 0.6299, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.001929936841216159, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0005340583836606658, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2477.6651140532376, sigma: 156.41823869871106, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 8099576.214301797, posterior_sigma_log: 1.2386741688040321, posterior_over_prior_sigma: 0.769631533614535}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 121298.59411135603, posterior_sigma_log: 1.3693501082168766, posterior_over_prior_sigma: 0.7037067507364917}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0005340583836606658, posterior_over_prior_sigma: 0.05340583836606658}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0.688 of its prior''s (posterior variance 0.592 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 36.7814, rmse: 0.007778094540034401, white: false, lags_outside: 20}, q_motor: {fit_percent: 34.5541, rmse: 1.9656279094820437, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 1017970
      non_finite_evaluations: 4
      covariance: schur_complement
      at_zero: [b_motor]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 603}
        - {stage: 'full segments', termination: converged, iterations: 2151}
        - {stage: 're-solve 1', termination: converged, iterations: 6104}
      equation_error_condition_number: 73.15206216071819
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from this log: the data''s information on it is 0.688 of its prior''s (posterior variance 0.592 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
