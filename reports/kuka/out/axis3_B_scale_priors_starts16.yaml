# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 6.651875096490975  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 0  # N m
    k_s: 915895.475063903  # N m/rad
    k_d: 2326.5595395393493  # N m s/rad
    J_motor: 0.07581978900209979  # kg m^2
    b_motor: 0  # N m s/rad
    tau_c_motor: 3.2471509345531113  # N m
  uncertainty:  # 1-sigma
    J_load: 19.72985896713597
    k_s: 2364337.8139365967
    k_d: 8058.466573425409
    J_motor: 0.005694380677255796
    tau_c_motor: 0.3539855561903077
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (39.53125000000435 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: -0.025983781895680874}
    channel_delays_sigma: {q_load: 2.277468356812124e-05, tau_motor: 0.00041900017011558096}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.025983781895680874, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 71.30033325155505, b_load: 0, g_load: 0, k_s: 409075.65227833175, k_d: -208.80825989085258, J_motor: 0.04964538586766565, b_motor: 0.015253859209059004, tau_c_motor: 2.1591436848917764, tau_sensor_offset: 0, q_load_offset: -0.004197310345565663, tau_load_bias: -2695.102813797317}, sigma: {J_load: 8.428660239522221, b_load: 0, g_load: 0, k_s: 22983.260663739533, k_d: 1294.3680519036564, J_motor: 0.0005297629387728619, b_motor: 0.000762505019429682, tau_c_motor: 0.03852515961843211, tau_sensor_offset: 0, q_load_offset: 0.00013505894082892268, tau_load_bias: 7.475411973846184}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1039, initial_cost: 205256679617.4487, final_cost: 231235562.2280391, measurement_residuals: 5002, residual_rms_sigma: 192.3073, loss: none, rk4_substeps: 1, step_stiffness: 70.310289935251}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 315, bandwidth_s: 1.26, score_rho: 0.781, sigma_over_white: {J_load: 2.392, k_s: 2.206, k_d: 2.878, J_motor: 12.266, tau_c_motor: 16.216, q_load_offset: 6.593, tau_load_bias: 10.343}}
    noise_sigma: {q_load: 0.0001985607437539989, q_motor: 0.04865918107930132, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.6627, 0.587, -0.4175, 0, -0.2982, 0, 0.6534, -0.0752]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.6627, 0, 0, 1, 0.805, -0.0437, 0, 0.0536, 0, 0.9997, 0.0637]
      - [0.587, 0, 0, 0.805, 1, -0.1366, 0, -0.0404, 0, 0.8039, 0.0973]
      - [-0.4175, 0, 0, -0.0437, -0.1366, 1, 0, 0.2135, 0, -0.0445, -0.4721]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0]
      - [-0.2982, 0, 0, 0.0536, -0.0404, 0.2135, 0, 1, 0, 0.0673, 0.38]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.6534, 0, 0, 0.9997, 0.8039, -0.0445, 0, 0.0673, 0, 1, 0.0841]
      - [-0.0752, 0, 0, 0.0637, 0.0973, -0.4721, 0, 0.38, 0, 0.0841, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0005453115788066785, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.02267354642295269, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2692.0127403844767, sigma: 54.92610608621738, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 2364337.8139365967, posterior_sigma_log: 2.581449388394057, posterior_over_prior_sigma: 1.6039446868067715}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 8058.466573425409, posterior_sigma_log: 3.463683794235052, posterior_over_prior_sigma: 1.779981360350362}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.02267354642295269, posterior_over_prior_sigma: 2.267354642295269}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.71 k_s + 0.71 q_load_offset: eigenvalue 8.9e-09 of the largest without the priors); the prior on k_s, q_load_offset decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00015 rad, 1.43e+05 times the load encoder''s smallest step (1.1e-09 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data alone do not see them (the scaled combination 0.71 k_s + 0.71 q_load_offset: eigenvalue 8.9e-09 of the largest without the priors); the prior on k_s, q_load_offset decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00015 rad, 1.43e+05 times the load encoder''s smallest step (1.1e-09 rad)'}
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 13
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 145.63356824070308, degrees_of_freedom: 2.6539102833322086, threshold: 7.205549646017285}
      records:
        - {start: 1, outcome: plant, objective: 479248696.5908641, statistic: 91.85679443470984, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 258011896.8876437, statistic: 9.787475156302765, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 239499387.97888312, statistic: 2.9785463086167536, in_set: true, same_as_best: false}
        - {start: 9, outcome: plant, objective: 303194710.2317244, statistic: 26.47682693187768, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 12, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: plant, objective: 231235562.22803923, statistic: 0, in_set: true, same_as_best: true}
        - {start: 14, outcome: plant, objective: 279031555.97302026, statistic: 17.508737194147614, in_set: false, same_as_best: false}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 246290552.41103536, statistic: 5.588141485188735, in_set: true, same_as_best: false}
      widened:
        J_load: {interval: [0.21049087570643016, 2226.922549812271], sigma_factor: 1.6834985844274841}
        k_s: {interval: [5813.957235755786, 13429454.637515664], sigma_factor: 2.1547546282985577}
        k_d: {interval: [147.3583960621977, 2065671.8851151618], sigma_factor: 2.7671372553782043}
        J_motor: {interval: [0.06842255685626916, 0.08784408290784197], sigma_factor: 1.6501400855625703}
        tau_c_motor: {interval: [2.657651710201186, 4.02065894232545], sigma_factor: 1.5542687423889692}
        q_load_offset: {interval: [-0.04498546256779394, 0.03036408427198453], sigma_factor: 6.423556415648867}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 57.4116, rmse: 0.0049431339982966465, white: false, lags_outside: 20}, q_motor: {fit_percent: 57.4711, rmse: 1.251560797557795, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 373798
      non_finite_evaluations: 0
      covariance: schur_complement
      at_zero: [b_load, g_load, b_motor]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 39}
      equation_error_condition_number: 45.97385679650377
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'k_s, q_load_offset are not identifiable from this log: the data alone do not see them (the scaled combination 0.71 k_s + 0.71 q_load_offset: eigenvalue 8.9e-09 of the largest without the priors); the prior on k_s, q_load_offset decides it; the spring deflection q_motor/eta - q_load varies by RMS 0.00015 rad, 1.43e+05 times the load encoder''s smallest step (1.1e-09 rad)'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
