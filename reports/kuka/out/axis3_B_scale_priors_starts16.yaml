# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 274.92468217031205  # kg m^2
    b_load: 9.317660059514806e-40  # N m s/rad
    g_load: 0  # N m
    k_s: 455188.4161322133  # N m/rad
    k_d: 169828.07152493965  # N m s/rad
    J_motor: 0.07490599163999972  # kg m^2
    b_motor: 4.961313493155864e-297  # N m s/rad
    tau_c_motor: 3.6693554043905054  # N m
  uncertainty:  # 1-sigma
    J_load: 159.07216144605277
    b_load: 72.16541719538291
    k_s: 293291.55950854684
    k_d: 87142.60207277427
    J_motor: 0.006458122141228045
    tau_c_motor: 0.3022260089732749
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1178, initial_cost: 80137427560.19801, final_cost: 252612872.2514145, measurement_residuals: 5002, residual_rms_sigma: 184.7296, loss: none, rk4_substeps: 1, step_stiffness: 0.14883085791264847}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 210, bandwidth_s: 0.84, score_rho: 0.977, sigma_over_white: {J_load: 2.659, b_load: 3.909, k_s: 2.814, k_d: 2.645, J_motor: 5.974, tau_c_motor: 13.663, q_load_offset: 2.925, tau_load_bias: 12.828}}
    noise_sigma: {q_load: 0.00018641447026987548, q_motor: 0.047685873063067236, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.0604, 0, 0.954, 0.9977, -0.6112, 0, -0.2112, 0, 0.9493, 0.1293]
      - [-0.0604, 1, 0, -0.0164, -0.0624, -0.0845, 0, -0.1682, 0, -0.0202, -0.0482]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.954, -0.0164, 0, 1, 0.9591, -0.6469, 0, -0.0905, 0, 0.9993, 0.2489]
      - [0.9977, -0.0624, 0, 0.9591, 1, -0.6094, 0, -0.1774, 0, 0.9567, 0.1944]
      - [-0.6112, -0.0845, 0, -0.6469, -0.6094, 1, 0, 0.2352, 0, -0.6446, -0.1606]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0]
      - [-0.2112, -0.1682, 0, -0.0905, -0.1774, 0.2352, 0, 1, 0, -0.065, 0.597]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9493, -0.0202, 0, 0.9993, 0.9567, -0.6446, 0, -0.065, 0, 1, 0.2833]
      - [0.1293, -0.0482, 0, 0.2489, 0.1944, -0.1606, 0, 0.597, 0, 0.2833, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0036315558871080596, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.004052936227678892, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2754.463415766725, sigma: 65.29982131800878, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 293291.55950854684, posterior_sigma_log: 0.6443300161297555, posterior_over_prior_sigma: 0.40034474840677525}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 87142.60207277427, posterior_sigma_log: 0.5131224849360501, posterior_over_prior_sigma: 0.2636927944412835}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.004052936227678892, posterior_over_prior_sigma: 0.4052936227678892}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 118.38945163003089, degrees_of_freedom: 2.7152719972972923, threshold: 7.31497915508562}
      records:
        - {start: 1, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 261505002.57366735, statistic: 4.260473546145511, in_set: true, same_as_best: false}
        - {start: 4, outcome: plant, objective: 333415754.18823963, statistic: 39.72747862246194, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 322271272.5124701, statistic: 35.33657125648282, in_set: false, same_as_best: false}
        - {start: 8, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 339894348.5467533, statistic: 41.96928838676173, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 380038891.19421136, statistic: 59.78897515122935, in_set: false, same_as_best: false}
        - {start: 12, outcome: not_identifiable, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 252612851.68328777, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: plant, objective: 632537338.4887309, statistic: 184.87311908983315, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 882101835.9014609, statistic: 311.49098065121154, in_set: false, same_as_best: false}
      widened:
        J_load: {interval: [88.44986542022528, 834.1835793213778], sigma_factor: 1.2539315472756676}
        k_s: {interval: [128743.82831916629, 1406171.1845276922], sigma_factor: 1.3858374159510047}
        k_d: {interval: [62119.90760096637, 409014.29898036586], sigma_factor: 1.2307803002970046}
        J_motor: {interval: [0.0632597845248418, 0.08228761466733717], sigma_factor: 1.7979568182273395}
        tau_c_motor: {interval: [3.2601919870631457, 4.312212733956332], sigma_factor: 1.4077776844301324}
        q_load_offset: {interval: [-0.011575310893358687, 0.0036850747546288013], sigma_factor: 1.4280269359345894}
        tau_load_bias: {interval: [-2851.369545106629, -2626.4757659834277], sigma_factor: 1.3207384368265613}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 54.0186, rmse: 0.005336951517356011, white: false, lags_outside: 20}, q_motor: {fit_percent: 54.2586, rmse: 1.3461012934309489, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 423358
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_motor, g_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 178}
      equation_error_condition_number: 45.97385679650377
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
