# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 77.66841543548179  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 7214.4533658145065  # N m
    k_s: 732166.7473178621  # N m/rad
    k_d: 150.6704456301942  # N m s/rad
    J_motor: 0.06200000611339521  # kg m^2
    b_motor: 0.029393591632562926  # N m s/rad
    tau_c_motor: 2.086894346433069  # N m
  uncertainty:  # 1-sigma
    J_load: 46.75932020684411
    g_load: 1204.4242660170494
    k_s: 440567.18956644874
    k_d: 151.84352075431056
    J_motor: 0.006235794298225355
    b_motor: 0.002423199487564856
    tau_c_motor: 0.10849392266973866
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1283, initial_cost: 1682540396.7846408, final_cost: 6603.464914853709, measurement_residuals: 5002, residual_rms_sigma: 189.7205, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9464, sigma_over_white: {J_load: 20.886, g_load: 9.251, k_s: 21.771, k_d: 2.753, J_motor: 10.195, b_motor: 3.133, tau_c_motor: 2.927, q_load_offset: 22.233, tau_load_bias: 5.594}}
    noise_sigma: {q_load: 0.0009815298833612245, q_motor: 0.057032023242704254, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.2912, 0.9999, 0.8136, 0.0544, 0.219, -0.1712, 0, 0.9913, 0.6429]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.2912, 0, 1, 0.2971, 0.1217, 0.9414, -0.2808, 0.6975, 0, 0.3229, -0.174]
      - [0.9999, 0, 0.2971, 1, 0.8126, 0.061, 0.2159, -0.1649, 0, 0.9913, 0.6392]
      - [0.8136, 0, 0.1217, 0.8126, 1, -0.0879, 0.2339, -0.2146, 0, 0.8056, 0.5789]
      - [0.0544, 0, 0.9414, 0.061, -0.0879, 1, -0.4749, 0.7256, 0, 0.0628, -0.3729]
      - [0.219, 0, -0.2808, 0.2159, 0.2339, -0.4749, 1, -0.4677, 0, 0.2596, -0.0023]
      - [-0.1712, 0, 0.6975, -0.1649, -0.2146, 0.7256, -0.4677, 1, 0, -0.137, -0.3089]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9913, 0, 0.3229, 0.9913, 0.8056, 0.0628, 0.2596, -0.137, 0, 1, 0.6593]
      - [0.6429, 0, -0.174, 0.6392, 0.5789, -0.3729, -0.0023, -0.3089, 0, 0.6593, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0030500329654401044, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.002073777116071494, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2328.3919683174913, sigma: 37.5632180700907, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 440567.18956644874, posterior_sigma_log: 0.6017306729380614, posterior_over_prior_sigma: 0.37387628829248154}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 151.84352075431056, posterior_sigma_log: 1.0077857015635008, posterior_over_prior_sigma: 0.5178994014974193}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.002073777116071494, posterior_over_prior_sigma: 0.2073777116071494}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 65.2715, rmse: 0.005810159625597143, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.6165, rmse: 1.553863516727518, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 226321
      non_finite_evaluations: 3
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 389, initial_cost: 1682540396.7846408, final_cost: 71235653.76301439, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 40, initial_cost: 17041513751.988127, final_cost: 312907434.4163823, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 854, initial_cost: 6745.950307900962, final_cost: 6603.464914853709, weights: residuals}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
