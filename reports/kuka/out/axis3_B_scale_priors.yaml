# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 223.68682447848835  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 0  # N m
    k_s: 396701.31787652645  # N m/rad
    k_d: 135937.5477352887  # N m s/rad
    J_motor: 0.0630428300694678  # kg m^2
    b_motor: 0.0015430146129954438  # N m s/rad
    tau_c_motor: 3.212275012719891  # N m
  uncertainty:  # 1-sigma
    J_load: 231.5358291778036
    k_s: 372766.23870464205
    k_d: 123563.1557169421
    J_motor: 0.0035038971639431097
    b_motor: 0.002356313772792185
    tau_c_motor: 0.12881778810525077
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 820, initial_cost: 1062114108.6398507, final_cost: 479248696.59086365, measurement_residuals: 5002, residual_rms_sigma: 225.2539, loss: none, rk4_substeps: 1, step_stiffness: 6.956044489072661}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 107, bandwidth_s: 0.428, score_rho: 0.9524, sigma_over_white: {J_load: 5.288, k_s: 4.424, k_d: 5.242, J_motor: 4.587, b_motor: 4.552, tau_c_motor: 6.195, q_load_offset: 4.449, tau_load_bias: 4.374}}
    noise_sigma: {q_load: 0.00023796449958639158, q_motor: 0.055766565431945775, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.9854, 0.9997, -0.7982, 0.0522, -0.173, 0, 0.9853, 0.0607]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9854, 0, 0, 1, 0.9829, -0.8398, 0.0253, -0.1238, 0, 1, 0.125]
      - [0.9997, 0, 0, 0.9829, 1, -0.79, 0.0566, -0.1858, 0, 0.9826, 0.036]
      - [-0.7982, 0, 0, -0.8398, -0.79, 1, -0.0273, 0.0171, 0, -0.8405, -0.2436]
      - [0.0522, 0, 0, 0.0253, 0.0566, -0.0273, 1, -0.5912, 0, 0.0253, 0.0096]
      - [-0.173, 0, 0, -0.1238, -0.1858, 0.0171, -0.5912, 1, 0, -0.1223, 0.192]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9853, 0, 0, 1, 0.9826, -0.8405, 0.0253, -0.1223, 0, 1, 0.1304]
      - [0.0607, 0, 0, 0.125, 0.036, -0.2436, 0.0096, 0.192, 0, 0.1304, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004469744355162416, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.006557335342563144, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2766.089428719935, sigma: 18.784533039737294, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 372766.23870464205, posterior_sigma_log: 0.9396647349194484, posterior_over_prior_sigma: 0.5838465265791505}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 123563.1557169421, posterior_sigma_log: 0.9089700217158303, posterior_over_prior_sigma: 0.4671181874235615}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.006557335342563144, posterior_over_prior_sigma: 0.6557335342563143}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 56.7998, rmse: 0.005014140473187628, white: false, lags_outside: 20}, q_motor: {fit_percent: 57.2005, rmse: 1.2595241280864955, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 200754
      non_finite_evaluations: 0
      covariance: schur_complement
      at_zero: [b_load, g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 478, initial_cost: 1062114108.6398507, final_cost: 39857447.57682159, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 342, initial_cost: 18160345354.165825, final_cost: 479248696.59086365, weights: data_noise}
      equation_error_condition_number: 45.97385679650377
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
