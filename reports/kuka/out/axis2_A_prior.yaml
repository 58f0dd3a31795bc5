# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 17.783452889675118  # kg m^2
    b_load: 4.751022655417285  # N m s/rad
    g_load: 115.80943939010037  # N m
    k_s: 338096.7662203693  # N m/rad
    k_d: 124.9298190438181  # N m s/rad
    J_motor: 0.027660573494966683  # kg m^2
    b_motor: 0.031875218537184904  # N m s/rad
    tau_c_motor: 1.699358628446516  # N m
  uncertainty:  # 1-sigma
    J_load: 26.041577245328664
    b_load: 18.00293241144745
    g_load: 157.18498389438042
    k_s: 492062.97041732736
    k_d: 181.93694848451312
    J_motor: 0.0009300620168917506
    b_motor: 0.0018068374730789414
    tau_c_motor: 0.15399479061309054
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [678.1637454244197, 160.40433072280547, 4026.5762794878924, 12811665.399701716, 4512.564304431577, 0.015550726011673361, 0.030213546614162465, -2.9053386883932775]
    - [160.40433072280547, 324.1055754111451, 914.3038057283964, 3031503.994858108, 690.0845481049539, 0.004990046650118297, 0.009854741759194192, -0.5185942617160857]
    - [4026.5762794878924, 914.3038057283964, 24707.11916187663, 75989559.48750795, 26419.941213905437, 0.09311955424155718, 0.20078754808313823, -19.315559640431534]
    - [12811665.399701716, 3031503.994858108, 75989559.48750795, 242125966855.92358, 85533574.30670723, 297.21372149172, 565.8201881434632, -54457.6426633908]
    - [4512.564304431577, 690.0845481049539, 26419.941213905437, 85533574.30670723, 33101.05322385638, 0.11463732742259972, 0.17382570637440076, -17.630873680657448]
    - [0.015550726011673361, 0.004990046650118297, 0.09311955424155718, 297.21372149172, 0.11463732742259972, 8.65015355264751e-07, 2.811151238650475e-07, -3.318323199832396e-05]
    - [0.030213546614162465, 0.009854741759194192, 0.20078754808313823, 565.8201881434632, 0.17382570637440076, 2.811151238650475e-07, 3.2646616541222945e-06, -0.00023834377780084513]
    - [-2.9053386883932775, -0.5185942617160857, -19.315559640431534, -54457.6426633908, -17.630873680657448, -3.318323199832396e-05, -0.00023834377780084513, 0.0237143955359696]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 846, initial_cost: 505595116.586278, final_cost: 6858.027135953808, measurement_residuals: 5002, residual_rms_sigma: 219.1298, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 65, bandwidth_s: 0.26, score_rho: 0.9143, sigma_over_white: {J_load: 5.635, b_load: 1.253, g_load: 6.911, k_s: 5.669, k_d: 4.12, J_motor: 8.388, b_motor: 4.539, tau_c_motor: 6.755, q_load_offset: 5.669, tau_load_bias: 7.235}}
    noise_sigma: {q_load: 0.00036744381476278807, q_motor: 0.09061651433040765, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.3421, 0.9837, 0.9998, 0.9524, 0.6421, 0.6421, -0.7245, 0, 0.9997, -0.6643]
      - [0.3421, 1, 0.3231, 0.3422, 0.2107, 0.298, 0.303, -0.1871, 0, 0.3425, -0.1784]
      - [0.9837, 0.3231, 1, 0.9825, 0.9238, 0.637, 0.707, -0.798, 0, 0.9815, -0.7443]
      - [0.9998, 0.3422, 0.9825, 1, 0.9554, 0.6494, 0.6364, -0.7187, 0, 1, -0.6578]
      - [0.9524, 0.2107, 0.9238, 0.9554, 1, 0.6775, 0.5288, -0.6293, 0, 0.9562, -0.5523]
      - [0.6421, 0.298, 0.637, 0.6494, 0.6775, 1, 0.1673, -0.2317, 0, 0.6522, -0.1273]
      - [0.6421, 0.303, 0.707, 0.6364, 0.5288, 0.1673, 1, -0.8566, 0, 0.632, -0.8454]
      - [-0.7245, -0.1871, -0.798, -0.7187, -0.6293, -0.2317, -0.8566, 1, 0, -0.7135, 0.9688]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9997, 0.3425, 0.9815, 1, 0.9562, 0.6522, 0.632, -0.7135, 0, 1, -0.6519]
      - [-0.6643, -0.1784, -0.7443, -0.6578, -0.5523, -0.1273, -0.8454, 0.9688, 0, -0.6519, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005213451682549364, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0074579038814784554, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1750.6640314405706, sigma: 33.69481113767633, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 492062.97041732736, posterior_over_prior_sigma: 0.2139404219205771}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 64.9153, rmse: 0.008846092770296658, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.256, rmse: 2.3582482295885856, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 256573
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 669, initial_cost: 505595116.586278, final_cost: 93053752.83981067, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 102, initial_cost: 25153906650.338326, final_cost: 515364094.62112826, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 75, initial_cost: 16610.60710180617, final_cost: 6858.027135953808, weights: residuals}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
