# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1956.153199506999  # kg m^2
    b_load: 3.717100144978682e-82  # N m s/rad
    g_load: 3700.455440086433  # N m
    k_s: 771319.1194201749  # N m/rad
    k_d: 19989.422243421897  # N m s/rad
    J_motor: 0.02485242849891798  # kg m^2
    b_motor: 0.030724635692080633  # N m s/rad
    tau_c_motor: 1.7872917201815575  # N m
  uncertainty:  # 1-sigma
    J_load: 509.78610485793996
    g_load: 542.8861794361525
    k_s: 118233.73321878021
    k_d: 2056.245008241709
    J_motor: 0.002122753202673391
    b_motor: 0.003083409874885553
    tau_c_motor: 0.18316037616991665
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 847, initial_cost: 44595631795.77413, final_cost: 6202.821256317146, measurement_residuals: 5002, residual_rms_sigma: 157.2055, loss: none, rk4_substeps: 1, step_stiffness: 131.29131868719693}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.984, sigma_over_white: {J_load: 15.993, g_load: 9.173, k_s: 10.06, k_d: 5.103, J_motor: 6.244, b_motor: 5.104, tau_c_motor: 4.458, q_load_offset: 7.825, tau_load_bias: 8.324}}
    noise_sigma: {q_load: 0.0008037504346891718, q_motor: 0.04897784740984238, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.8607, -0.0787, 0.7278, -0.9311, -0.0818, 0.0334, 0, -0.2216, -0.3917]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.8607, 0, 1, -0.2091, 0.8547, -0.7462, -0.005, -0.062, 0, -0.4649, -0.7177]
      - [-0.0787, 0, -0.2091, 1, -0.1157, -0.0362, -0.2086, 0.3362, 0, 0.8811, 0.4044]
      - [0.7278, 0, 0.8547, -0.1157, 1, -0.552, -0.2048, -0.1331, 0, -0.4515, -0.8049]
      - [-0.9311, 0, -0.7462, -0.0362, -0.552, 1, 0.1598, -0.122, 0, 0.0898, 0.1801]
      - [-0.0818, 0, -0.005, -0.2086, -0.2048, 0.1598, 1, -0.2868, 0, -0.1449, 0.0132]
      - [0.0334, 0, -0.062, 0.3362, -0.1331, -0.122, -0.2868, 1, 0, 0.3273, 0.1506]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.2216, 0, -0.4649, 0.8811, -0.4515, 0.0898, -0.1449, 0.3273, 0, 1, 0.7339]
      - [-0.3917, 0, -0.7177, 0.4044, -0.8049, 0.1801, 0.0132, 0.1506, 0, 0.7339, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00236507797414712, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0002967752928762845, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2399.561419758843, sigma: 106.05142615095664, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 118233.73321878021, posterior_sigma_log: 0.15328769926986935, posterior_over_prior_sigma: 0.09524300259463774}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2056.245008241709, posterior_sigma_log: 0.10286665533409182, posterior_over_prior_sigma: 0.05286300366131026}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0002967752928762845, posterior_over_prior_sigma: 0.02967752928762845}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 15
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 286.5197328094794, degrees_of_freedom: 3.16685068293618, threshold: 8.102041023955927}
      records:
        - {start: 1, outcome: plant, objective: 487949091.9117251, statistic: 97.01877390441301, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 736323114.7382957, statistic: 177.0546959252495, in_set: false, same_as_best: false}
        - {start: 4, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 455651381.1382363, statistic: 74.78470782661674, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 716285862.7063884, statistic: 144.04668284204436, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 229706461.88206443, statistic: 125.2838936549835, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 411956947.0132938, statistic: 63.2514341969353, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 305718570.5457657, statistic: 34.534372592260375, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 311280855.26668096, statistic: 43.22571817468929, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 307009969.9456868, statistic: 36.525388713732816, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 106132547.01548232, statistic: 0, in_set: true, same_as_best: true}
        - {start: 16, outcome: plant, objective: 263478439.81167445, statistic: 371.3018466224675, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 67.1824, rmse: 0.008274474864599951, white: false, lags_outside: 20}, q_motor: {fit_percent: 67.3899, rmse: 2.1514843906362424, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 212544
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 480}
        - {stage: 'full segments', termination: converged, iterations: 313}
        - {stage: 're-solve 1', termination: converged, iterations: 54}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
