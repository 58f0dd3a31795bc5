# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load -inf % on /tmp/tmp.bQruolEG8Q/kuka_A_axes23.csv, q_motor -inf % on /tmp/tmp.bQruolEG8Q/kuka_A_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
    - 'validation_rejected: the output-error fit''s residual RMS is 4.12476934207635e+82 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 1.68e-06, q_motor 0.000236), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (a start far from the solution, or a prior the data contradict: give initial values or priors); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 0.7325218993577628  # kg m^2
    b_load: 101.3230762236194  # N m s/rad
    g_load: 3462.084789549903  # N m
    k_s: 2308423.2089991234  # N m/rad
    k_d: 1002.2790321242395  # N m s/rad
    J_motor: 1170.7842639992173  # kg m^2
    b_motor: 0  # N m s/rad
    tau_c_motor: 0  # N m
  uncertainty:  # 1-sigma
    J_load: 6.093056464982844
    b_load: 842.1999980721015
    g_load: 6258.059524604831
    k_s: 16997085.68812776
    k_d: 6875.398448934416
    J_motor: 9739.787778804244
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['/tmp/tmp.bQruolEG8Q/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181195072e-05, tau_motor: 0.002149144869355385}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.6879339557193851, b_load: 6.811715778351621, g_load: 3472.4778305560867, k_s: 2354144.1507729557, k_d: -1058.242061196088, J_motor: 0.017578211156532807, b_motor: 0.017868338130493277, tau_c_motor: 2.085728164319736, tau_sensor_offset: 0, q_load_offset: 0.0011767981384359313, tau_load_bias: 459.0285280247135}, sigma: {J_load: 9.9689715818797, b_load: 18.352928332270167, g_load: 101.13319720912077, k_s: 40877.23587464819, k_d: 1406.012746266617, J_motor: 0.0004124197441567127, b_motor: 0.0005609011603249031, tau_c_motor: 0.0329942654367004, tau_sensor_offset: 0, q_load_offset: 4.139941082965241e-05, tau_load_bias: 96.54431230548711}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 79, initial_cost: 6.232792247135255e+65, final_cost: 110739349002.87314, measurement_residuals: 5002, residual_rms_sigma: 4.12476934207635e+82, loss: none, rk4_substeps: 1, step_stiffness: 18.97849727967092}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.777, sigma_over_white: {J_load: 2094.006, b_load: 2093.564, g_load: 522.476, k_s: 1974.692, k_d: 1709.324, J_motor: 2094.008, q_load_offset: 1, tau_load_bias: 946.636}}
    noise_sigma: {q_load: 2.1981509121135006e+76, q_motor: 8.471294710693338e+70, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655013929085e-06, q_motor: 0.00023643922605768946}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, -1]
      - [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, -1]
      - [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, -1]
      - [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, -1]
      - [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, -1]
      - [1, 1, 1, 1, 1, 1, 0, 0, 0, 0, -1]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 0, 1, -0]
      - [-1, -1, -1, -1, -1, -1, 0, 0, 0, -0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 1.1734873623936437e-06, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.010000000000000002, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: 468.3310337270557, sigma: 11038.194316248146, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 16997085.68812776, posterior_sigma_log: 7.363071737394845, posterior_over_prior_sigma: 4.5749336961119536}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 6875.398448934416, posterior_sigma_log: 6.859764824534573, posterior_over_prior_sigma: 3.525221772374641}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.010000000000000002, posterior_over_prior_sigma: 1.0000000000000002}
    not_identifiable:
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data alone do not see it (the scaled combination -1.00 q_load_offset: eigenvalue 0 of the largest without the priors); the prior on q_load_offset decides it'}
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 20.9 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 12.4 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: '/tmp/tmp.bQruolEG8Q/kuka_A_axes23.csv', channels: {q_load: {fit_percent: -.inf, rmse: .inf, white: null, lags_outside: null}, q_motor: {fit_percent: -.inf, rmse: .inf, white: null, lags_outside: null}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 14026
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_motor, tau_c_motor]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 30, initial_cost: 6.232792247135255e+65, final_cost: 8.820076413167027e+36, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 36, initial_cost: 8.290187988916142e+197, final_cost: 1.2168845668478198e+174, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 13, initial_cost: 1.6443825797853993e+150, final_cost: 110739349002.87314, weights: residuals}
      equation_error_condition_number: 91.73153328251436
    warnings:
      - '/tmp/tmp.bQruolEG8Q/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'q_load_offset is not identifiable from this log: the data alone do not see it (the scaled combination -1.00 q_load_offset: eigenvalue 0 of the largest without the priors); the prior on q_load_offset decides it'
      - 'k_s is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 20.9 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'k_d is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 12.4 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove tau_c_motor to zero, its lower limit: the data put it at 0 (no interval)'
