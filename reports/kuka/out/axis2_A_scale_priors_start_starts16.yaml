# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3082.1742469266705  # kg m^2
    b_load: 6.717734160799844e-16  # N m s/rad
    g_load: 2885.417040050612  # N m
    k_s: 4287281.711784811  # N m/rad
    k_d: 112408.53127572604  # N m s/rad
    J_motor: 0.0024096758443931782  # kg m^2
    b_motor: 0.05192861653727336  # N m s/rad
    tau_c_motor: 5.666039159353486e-31  # N m
  uncertainty:  # 1-sigma
    J_load: 195.93150508037587
    b_load: 740.2048168536185
    g_load: 491.80018913622416
    k_s: 1054531.634506807
    k_d: 31657.167910377495
    J_motor: 0.0007123005551857979
    b_motor: 0.010090396760987035
    tau_c_motor: 0.5337932277067111
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [38389.15468306135, -25117.77799150913, 35481.399966486395, -162677798.3747547, -2448070.0283410237, -0.053653300053559755, 0.5040654776082644, -11.164282361411402]
    - [-25117.77799150913, 547903.1708932988, 86203.65454001445, 185192244.73491916, -10989355.260931278, -0.2551336347979383, -5.830235801901063, -19.15156235472318]
    - [35481.399966486395, 86203.65454001445, 241867.42603442585, 2149935.7460377775, -4799989.989109769, -0.1097102012536132, -0.6763468935698846, -12.98845867102844]
    - [-162677798.3747547, 185192244.73491916, 2149935.7460377775, 1112036968175.598, 5784756124.981794, 119.31986750164414, -2568.3491362005752, 22972.83681008894]
    - [-2448070.0283410237, -10989355.260931278, -4799989.989109769, 5784756124.981794, 1002176280.1058346, 22.54321027665114, 83.1029071382825, 5119.081848568291]
    - [-0.053653300053559755, -0.2551336347979383, -0.1097102012536132, 119.31986750164414, 22.54321027665114, 5.073720809179958e-07, 2.014504646641526e-06, 0.00011051193192823293]
    - [0.5040654776082644, -5.830235801901063, -0.6763468935698846, -2568.3491362005752, 83.1029071382825, 2.014504646641526e-06, 0.00010181610679413765, -0.0027540208478524894]
    - [-11.164282361411402, -19.15156235472318, -12.98845867102844, 22972.83681008894, 5119.081848568291, 0.00011051193192823293, -0.0027540208478524894, 0.2849352099455487]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1182, initial_cost: 7632735456.450068, final_cost: 4050.037673556996, measurement_residuals: 5002, residual_rms_sigma: 162.0848, loss: none, rk4_substeps: 1, step_stiffness: 0.7536336262045598}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 136, bandwidth_s: 0.544, score_rho: 0.8984, sigma_over_white: {J_load: 7.149, b_load: 3.015, g_load: 8.59, k_s: 4.587, k_d: 3.522, J_motor: 3.554, b_motor: 2.878, tau_c_motor: 9.972, q_load_offset: 4.168, tau_load_bias: 12.689}}
    noise_sigma: {q_load: 0.0006478426442034424, q_motor: 0.04675307918183762, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.1732, 0.3682, -0.7873, -0.3947, -0.3844, 0.255, -0.1067, 0, -0.8098, -0.0884]
      - [-0.1732, 1, 0.2368, 0.2373, -0.469, -0.4839, -0.7806, -0.0485, 0, 0.1754, -0.2557]
      - [0.3682, 0.2368, 1, 0.0041, -0.3083, -0.3132, -0.1363, -0.0495, 0, -0.1898, -0.8459]
      - [-0.7873, 0.2373, 0.0041, 1, 0.1733, 0.1589, -0.2414, 0.0408, 0, 0.9341, -0.1918]
      - [-0.3947, -0.469, -0.3083, 0.1733, 1, 0.9997, 0.2602, 0.3029, 0, 0.1927, 0.3096]
      - [-0.3844, -0.4839, -0.3132, 0.1589, 0.9997, 1, 0.2803, 0.2907, 0, 0.1803, 0.3157]
      - [0.255, -0.7806, -0.1363, -0.2414, 0.2602, 0.2803, 1, -0.5113, 0, -0.2006, 0.1919]
      - [-0.1067, -0.0485, -0.0495, 0.0408, 0.3029, 0.2907, -0.5113, 1, 0, 0.0662, 0.0795]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.8098, 0.1754, -0.1898, 0.9341, 0.1927, 0.1803, -0.2006, 0.0662, 0, 1, -0.0943]
      - [-0.0884, -0.2557, -0.8459, -0.1918, 0.3096, 0.3157, 0.1919, 0.0795, 0, -0.0943, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0004950310864105936, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00010593464648589834, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2246.3124167036244, sigma: 156.41668833615554, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1054531.634506807, posterior_sigma_log: 0.24596742304293356, posterior_over_prior_sigma: 0.1528281527001775}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 31657.167910377495, posterior_sigma_log: 0.2816260256325729, posterior_over_prior_sigma: 0.14472714774076012}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00010593464648589834, posterior_over_prior_sigma: 0.010593464648589833}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 198.25965824170387, degrees_of_freedom: 3.3891851323778726, threshold: 8.479288284847142}
      records:
        - {start: 1, outcome: plant, objective: 327429661.4079295, statistic: 99.8348325515516, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 489578303.72999096, statistic: 685.9880256447054, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 835436725.6266246, statistic: 353.8093107280523, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 315072166.24983805, statistic: 102.42300929378187, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 293849229.3018058, statistic: 83.41035537492002, in_set: false, same_as_best: false}
        - {start: 7, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 138126594.21905255, statistic: 103.93648684561659, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 266983881.60766116, statistic: 391.43066981211376, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 288559564.2851096, statistic: 78.44682474992882, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 290908873.3688803, statistic: 90.05417179213163, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 68940482.41621582, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 362963338.2521831, statistic: 160.11722996223907, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 62.1588, rmse: 0.00954109624241866, white: false, lags_outside: 20}, q_motor: {fit_percent: 61.4028, rmse: 2.546487341608598, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 394240
      non_finite_evaluations: 17
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 904}
        - {stage: 'full segments', termination: converged, iterations: 60}
        - {stage: 're-solve 1', termination: converged, iterations: 218}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
