# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the output-error fit''s residual RMS is 349.2928 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 1.06e-06, q_motor 0.000247), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (2 of the solves stopped short: ''short segments'' no_convergence after 1000 iterations, ''full segments'' no_convergence after 1000 iterations; give initial values or priors, or more max_iterations); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 573.6844319607028  # kg m^2
    b_load: 1.524280442640981e-29  # N m s/rad
    g_load: 1.79836032378671e-251  # N m
    k_s: 410811.2142760709  # N m/rad
    k_d: 8685.115781112985  # N m s/rad
    J_motor: 0.05966220257256913  # kg m^2
    b_motor: 0.009313387215320873  # N m s/rad
    tau_c_motor: 2.8489624951591996  # N m
  uncertainty:  # 1-sigma
    J_load: 329.970504090495
    k_s: 224632.11580525184
    k_d: 6727.83828714226
    J_motor: 0.005003286786187367
    b_motor: 0.002621316648089455
    tau_c_motor: 0.1910787861481776
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (39.53125000000435 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: -0.025983781895680874}
    channel_delays_sigma: {q_load: 2.277468356812124e-05, tau_motor: 0.00041900017011558096}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.025983781895680874, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 71.30033325155505, b_load: 0, g_load: 0, k_s: 409075.65227833175, k_d: -208.80825989085258, J_motor: 0.04964538586766565, b_motor: 0.015253859209059004, tau_c_motor: 2.1591436848917764, tau_sensor_offset: 0, q_load_offset: -0.004197310345565663, tau_load_bias: -2695.102813797317}, sigma: {J_load: 8.428660239522221, b_load: 0, g_load: 0, k_s: 22983.260663739533, k_d: 1294.3680519036564, J_motor: 0.0005297629387728619, b_motor: 0.000762505019429682, tau_c_motor: 0.03852515961843211, tau_sensor_offset: 0, q_load_offset: 0.00013505894082892268, tau_load_bias: 7.475411973846184}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 2399, initial_cost: 1183703565.4943864, final_cost: 7212.376021332694, measurement_residuals: 5002, residual_rms_sigma: 349.2928, loss: none, rk4_substeps: 1, step_stiffness: 6.954779078621907}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 180, bandwidth_s: 0.72, score_rho: 0.965, sigma_over_white: {J_load: 12.149, k_s: 11.561, k_d: 12.038, J_motor: 7.643, b_motor: 3.631, tau_c_motor: 4.939, q_load_offset: 11.394, tau_load_bias: 3.913}}
    noise_sigma: {q_load: 0.00044589387794592684, q_motor: 0.05860268013765349, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.9887, 0.9569, -0.9436, 0.4492, -0.418, 0, 0.9881, -0.3675]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9887, 0, 0, 1, 0.9614, -0.9043, 0.5186, -0.5009, 0, 0.9999, -0.3779]
      - [0.9569, 0, 0, 0.9614, 1, -0.886, 0.3854, -0.357, 0, 0.9601, -0.3784]
      - [-0.9436, 0, 0, -0.9043, -0.886, 1, -0.3662, 0.346, 0, -0.9046, 0.2169]
      - [0.4492, 0, 0, 0.5186, 0.3854, -0.3662, 1, -0.8556, 0, 0.5225, -0.0842]
      - [-0.418, 0, 0, -0.5009, -0.357, 0.346, -0.8556, 1, 0, -0.5062, 0.0776]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9881, 0, 0, 0.9999, 0.9601, -0.9046, 0.5225, -0.5062, 0, 1, -0.3657]
      - [-0.3675, 0, 0, -0.3779, -0.3784, 0.2169, -0.0842, 0.0776, 0, -0.3657, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004167085538450888, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0035867768506437133, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2709.7524738516745, sigma: 22.3334272703427, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 224632.11580525184, posterior_over_prior_sigma: 0.09766613730663123}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 58.1274, rmse: 0.004860044186103226, white: false, lags_outside: 20}, q_motor: {fit_percent: 58.6235, rmse: 1.2176475204126953, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 491650
      non_finite_evaluations: 8
      covariance: schur_complement_qr
      at_zero: [b_load, g_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000, initial_cost: 1183703565.4943864, final_cost: 57645762.25483989, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 19014109623.0124, final_cost: 768687409.6280965, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 399, initial_cost: 7658.956361736013, final_cost: 7212.376021332694, weights: residuals}
      equation_error_condition_number: 45.97385679650377
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
