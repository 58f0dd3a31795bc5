# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the output-error fit''s residual RMS is 393.202 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 8.59e-07, q_motor 0.000231), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (a start far from the solution, or a prior the data contradict: give initial values or priors); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 77.92445112187757  # kg m^2
    b_load: 0.002011431048211025  # N m s/rad
    g_load: 0  # N m
    k_s: 813691.2067702266  # N m/rad
    k_d: 2806.5894182666275  # N m s/rad
    J_motor: 0.027041510017847818  # kg m^2
    b_motor: 0.001869030403525943  # N m s/rad
    tau_c_motor: 2.6504375651556313  # N m
  uncertainty:  # 1-sigma
    J_load: 133.2286883167981
    b_load: 37.001612697859095
    k_s: 1363534.909661243
    k_d: 4460.252092423283
    J_motor: 0.0019626623243738876
    b_motor: 0.003301933275991501
    tau_c_motor: 0.17459094728264818
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 72.12558187350866, b_load: 14.420402788776997, g_load: 0, k_s: 988669.3956763484, k_d: 21.79104448659791, J_motor: 0.020525136015284665, b_motor: 0.01298625129861942, tau_c_motor: 1.9153369935680413, tau_sensor_offset: 0, q_load_offset: -0.0003455647941023566, tau_load_bias: -2861.266922378062}, sigma: {J_load: 5.144559393910953, b_load: 12.429977378400395, g_load: 0, k_s: 36363.353311286344, k_d: 815.0243124415514, J_motor: 0.0001948265650893255, b_motor: 0.0005585917205484943, tau_c_motor: 0.024789303274290762, tau_sensor_offset: 0, q_load_offset: 9.378311702893355e-05, tau_load_bias: 4.586635051628674}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 842, initial_cost: 1444313703.5916216, final_cost: 6670.8481417407165, measurement_residuals: 5002, residual_rms_sigma: 393.202, loss: none, rk4_substeps: 1, step_stiffness: 14.922400345910779}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 77, bandwidth_s: 0.308, score_rho: 0.9413, sigma_over_white: {J_load: 11.125, b_load: 0.813, k_s: 11.514, k_d: 7.958, J_motor: 8.544, b_motor: 4.003, tau_c_motor: 9.157, q_load_offset: 11.507, tau_load_bias: 5.557}}
    noise_sigma: {q_load: 0.00036094696753465603, q_motor: 0.08200524069257072, tau_load: 1}
    data_noise_sigma: {q_load: 8.588040516141045e-07, q_motor: 0.00023069091078782163}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.1807, 0, 0.9972, 0.9752, -0.8833, -0.2466, 0.2377, 0, 0.9972, -0.2716]
      - [0.1807, 1, 0, 0.1741, 0.2539, 0.0085, -0.6177, 0.5774, 0, 0.1731, -0.4365]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9972, 0.1741, 0, 1, 0.9834, -0.8728, -0.2453, 0.2379, 0, 1, -0.2779]
      - [0.9752, 0.2539, 0, 0.9834, 1, -0.8127, -0.3255, 0.3087, 0, 0.9832, -0.335]
      - [-0.8833, 0.0085, 0, -0.8728, -0.8127, 1, -0.0441, 0.0564, 0, -0.8733, -0.0018]
      - [-0.2466, -0.6177, 0, -0.2453, -0.3255, -0.0441, 1, -0.9439, 0, -0.245, 0.3109]
      - [0.2377, 0.5774, 0, 0.2379, 0.3087, 0.0564, -0.9439, 1, 0, 0.2378, -0.2476]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9972, 0.1731, 0, 1, 0.9832, -0.8733, -0.245, 0.2378, 0, 1, -0.2749]
      - [-0.2716, -0.4365, 0, -0.2779, -0.335, -0.0018, 0.3109, -0.2476, 0, -0.2749, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0009692553025816282, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.005876389135293139, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2856.114739062413, sigma: 19.414146638921203, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 1363534.909661243, posterior_sigma_log: 1.6757400083915168, posterior_over_prior_sigma: 1.0411958084528665}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 4460.252092423283, posterior_sigma_log: 1.589207193397733, posterior_over_prior_sigma: 0.8166909423691788}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.005876389135293139, posterior_over_prior_sigma: 0.5876389135293139}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.08 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 6.3e-05 rad, 1.54e+04 times the load encoder''s smallest step (4.1e-09 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0.499 of its prior''s (posterior variance 0.667 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 6.3e-05 rad, 1.54e+04 times the load encoder''s smallest step (4.1e-09 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 65.2621, rmse: 0.006328875110335938, white: false, lags_outside: 20}, q_motor: {fit_percent: 65.7184, rmse: 1.5936417317764424, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 99703
      non_finite_evaluations: 1
      covariance: schur_complement_qr
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 80, initial_cost: 1444313703.5916216, final_cost: 110374463.11310932, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 140, initial_cost: 59665159281.69921, final_cost: 974706250.979243, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 622, initial_cost: 7041.257156548917, final_cost: 6670.8481417407165, weights: residuals}
      equation_error_condition_number: 116.65580070697906
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 1.08 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 6.3e-05 rad, 1.54e+04 times the load encoder''s smallest step (4.1e-09 rad)'
      - 'k_d is not identifiable from this log: the data''s information on it is 0.499 of its prior''s (posterior variance 0.667 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 6.3e-05 rad, 1.54e+04 times the load encoder''s smallest step (4.1e-09 rad)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
