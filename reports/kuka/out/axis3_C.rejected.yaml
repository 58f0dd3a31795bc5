# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 4013.8884035564315  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 23956.640086066396  # N m
    k_s: 1063067.931737748  # N m/rad
    k_d: 1885142.7927029075  # N m s/rad
    J_motor: 0.14325893197803027  # kg m^2
    b_motor: 1.2878873236520585e-19  # N m s/rad
    tau_c_motor: 4.236542326276362  # N m
  uncertainty:  # 1-sigma
    J_load: 416.2085355846942
    g_load: 2492.3941931901672
    k_s: 3096603.9293665616
    k_d: 196119.3658344654
    J_motor: 0.021429838048529933
    b_motor: 0.018712264220942944
    tau_c_motor: 0.823994054009036
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0.02800701048442441}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: 0.001582392948864213}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.02800701048442441, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 1154.5081805035713, b_load: 0, g_load: 11547.419989970716, k_s: -3778889.331639201, k_d: 299.1490907958567, J_motor: 0.029110888543016685, b_motor: 0, tau_c_motor: 2.6213376300522153, tau_sensor_offset: 0, q_load_offset: .nan}, sigma: {J_load: 56.99384175284938, b_load: 0, g_load: 194.7975589963358, k_s: 310937.08544296044, k_d: 6559.562012257623, J_motor: 0.0010282022338593847, b_motor: 0, tau_c_motor: 0.07963733417987146, tau_sensor_offset: 0, q_load_offset: .nan}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 285, initial_cost: 94731958379.1712, final_cost: 1400837594.096132, loss: none}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.976, sigma_over_white: {J_load: 3.251, g_load: 5.943, k_s: 3.728, k_d: 4.911, J_motor: 6.904, b_motor: 5.253, tau_c_motor: 4.645, q_load_offset: 3.767}}
    noise_sigma: {q_load: 0.0003361859361882658, q_motor: 0.08632874277660209, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, 0, 0.8156, -0.5097, 0.9424, 0.6128, -0.1448, 0.3748, 0, -0.5174]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.8156, 0, 1, -0.76, 0.9208, 0.882, 0.1895, 0.0994, 0, -0.7693]
      - [-0.5097, 0, -0.76, 1, -0.5743, -0.5789, -0.0833, -0.0318, 0, 0.9998]
      - [0.9424, 0, 0.9208, -0.5743, 1, 0.8376, -0.0181, 0.3194, 0, -0.583]
      - [0.6128, 0, 0.882, -0.5789, 0.8376, 1, 0.2152, 0.1158, 0, -0.5869]
      - [-0.1448, 0, 0.1895, -0.0833, -0.0181, 0.2152, 1, -0.8, 0, -0.0926]
      - [0.3748, 0, 0.0994, -0.0318, 0.3194, 0.1158, -0.8, 1, 0, -0.0268]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [-0.5174, 0, -0.7693, 0.9998, -0.583, -0.5869, -0.0926, -0.0268, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 7.948192547352028e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.007240560012358328, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    not_identifiable: []
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 6.8413, rmse: 0.11191108675958897, white: false, lags_outside: 20}, q_motor: {fit_percent: 6.9561, rmse: 28.19247122178104, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 84692
      non_finite_evaluations: 8
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: converged, iterations: 85}
      equation_error_condition_number: 111.4611245868444
    warnings:
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
