# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 0.7221834959720269  # kg m^2
    b_load: 99.88687334086181  # N m s/rad
    g_load: 3353.2311351990297  # N m
    k_s: 900000.2771059192  # N m/rad
    k_d: 999.9999999999998  # N m s/rad
    J_motor: 1.4691802856746344e+32  # kg m^2
    b_motor: 0  # N m s/rad
    tau_c_motor: 4.302118059453028e-11  # N m
  uncertainty:  # 1-sigma
    J_load: 9.187809228466119e+43
    b_load: 3.0392570969706725e+46
    g_load: 3.1958503751173635e+61
    k_s: 1448494.567175462
    k_d: 1945.9101490553128
    J_motor: 1.9127537667733606e+76
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['/tmp/tmp.5KDH6dmuJU/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181198948e-05, tau_motor: 0.002149144822907523}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.6879339555990298, b_load: 6.81171577819193, g_load: 3472.477830576685, k_s: 2354144.1507859468, k_d: -1058.242061159557, J_motor: 0.01757821115649036, b_motor: 0.017868338130522767, tau_c_motor: 2.085728164317575, tau_sensor_offset: 0, q_load_offset: 0.001176798138442627, tau_load_bias: 459.02852804436344}, sigma: {J_load: 9.968971581881757, b_load: 18.352928332260603, g_load: 101.13319720932104, k_s: 40877.23587487779, k_d: 1406.0127462662012, J_motor: 0.00041241974415713313, b_motor: 0.0005609011603251859, tau_c_motor: 0.03299426543672015, tau_sensor_offset: 0, q_load_offset: 4.139941082965744e-05, tau_load_bias: 96.5443123056779}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 106, initial_cost: 6.23279233195649e+65, final_cost: 1.8299027090390718e-14, measurement_residuals: 5002, residual_rms_sigma: 9.690077780976001e+48, loss: none, rk4_substeps: 1, step_stiffness: 18.9784972796971}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 0, bandwidth_s: 0, score_rho: 0, sigma_over_white: {J_load: 0.312, b_load: 0.365, g_load: 1.466, k_s: 1, k_d: 1, J_motor: 0.319, q_load_offset: 1, tau_load_bias: 1.276}}
    noise_sigma: {q_load: 2.364097239093653e+90, q_motor: 4.7878788040885697e+55, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655014067855e-06, q_motor: 0.00023643922605826043}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.5585, 0.0311, -0, -0, 0.9937, 0, 0, 0, 0, 0.1043]
      - [0.5585, 1, 0.0116, -0, -0, 0.6419, 0, 0, 0, 0, 0.0437]
      - [0.0311, 0.0116, 1, -0, 0, 0.0324, 0, 0, 0, -0, 0.6902]
      - [-0, -0, -0, 1, -0, -0, 0, 0, 0, -0, -0]
      - [-0, -0, 0, -0, 1, -0, 0, 0, 0, -0, 0]
      - [0.9937, 0.6419, 0.0324, -0, -0, 1, 0, 0, 0, 0, 0.104]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0, 0, -0, -0, -0, 0, 0, 0, 0, 1, -0]
      - [0.1043, 0.0437, 0.6902, -0, 0, 0.104, 0, 0, 0, -0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 1.0609096027395355e-139, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.01, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: 571.5453998036567, sigma: 2.872202252174774e+61, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 1448494.567175462, posterior_sigma_log: 1.6094379124340998, posterior_over_prior_sigma: 0.9999999999999998}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 1945.9101490553128, posterior_sigma_log: 1.9459101490553132, posterior_over_prior_sigma: 1}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.01, posterior_over_prior_sigma: 1}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.23 k_s + 0.97 k_d: eigenvalue 0 of the largest without the priors); the prior on k_s, k_d decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.23 k_s + 0.97 k_d: eigenvalue 0 of the largest without the priors); the prior on k_s, k_d decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data alone do not see it (the scaled combination 1.00 q_load_offset: eigenvalue 0 of the largest without the priors); the prior on q_load_offset decides it'}
      - {parameter: k_s, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.97 k_s - 0.23 k_d: eigenvalue 1.2e-17 of the largest without the priors); the prior on k_s, k_d decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.97 k_s - 0.23 k_d: eigenvalue 1.2e-17 of the largest without the priors); the prior on k_s, k_d decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: '/tmp/tmp.5KDH6dmuJU/kuka_A_axes23.csv', channels: {q_load: {fit_percent: -3.89033106717898e+118, rmse: 4.7864669665182363e+114, white: true, lags_outside: 1}, q_motor: {fit_percent: -2.8326005075625584e+81, rmse: 8.507538244334304e+79, white: true, lags_outside: 1}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 28935
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_motor, tau_c_motor]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 72}
        - {stage: 'full segments', termination: failed, iterations: 5}
        - {stage: 're-solve 1', termination: converged, iterations: 29}
      equation_error_condition_number: 91.7315332830304
    warnings:
      - '/tmp/tmp.5KDH6dmuJU/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s, k_d are not identifiable from this log: the data alone do not see them (the scaled combination 0.23 k_s + 0.97 k_d: eigenvalue 0 of the largest without the priors); the prior on k_s, k_d decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'q_load_offset is not identifiable from this log: the data alone do not see it (the scaled combination 1.00 q_load_offset: eigenvalue 0 of the largest without the priors); the prior on q_load_offset decides it'
      - 'k_s, k_d are not identifiable from this log: the data alone do not see them (the scaled combination 0.97 k_s - 0.23 k_d: eigenvalue 1.2e-17 of the largest without the priors); the prior on k_s, k_d decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove tau_c_motor to zero, its lower limit: the data put it at 0 (no interval)'
