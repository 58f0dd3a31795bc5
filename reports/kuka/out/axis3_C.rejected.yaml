# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 12030.338787338556  # kg m^2
    b_load: 9.962011295993545e-88  # N m s/rad
    g_load: 23918.351553222292  # N m
    k_s: 1114633.0745292548  # N m/rad
    k_d: 413327.71544766374  # N m s/rad
    J_motor: 0.010847990296573731  # kg m^2
    b_motor: 0  # N m s/rad
    tau_c_motor: 3.4874792496502645  # N m
  uncertainty:  # 1-sigma
    J_load: 127.93407947408195
    b_load: 169.4156526596129
    g_load: 205.81129333689051
    k_s: 7200.696301335011
    k_d: 17504.29660684298
    J_motor: 0.00046781420934901056
    tau_c_motor: 0.09143472033924471
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002938620737132697, tau_motor: 0.023626337677774792}
    channel_delays_sigma: {q_load: 2.1719872335185017e-05, tau_motor: 0.0012728832608698074}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002938620737132697, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.023626337677774792, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 1435.219689999337, b_load: 0, g_load: 11060.4598098603, k_s: 898216.1340092915, k_d: 1508.3273946545119, J_motor: 0.021480111755991585, b_motor: 0.0062215384487576695, tau_c_motor: 2.208098631323393, tau_sensor_offset: 0}, sigma: {J_load: 57.646721566682984, b_load: 0, g_load: 189.07791002674398, k_s: 6499.522423072424, k_d: 6436.570144635515, J_motor: 0.0008496210775943056, b_motor: 0.002539955277163045, tau_c_motor: 0.11200341489514765, tau_sensor_offset: 0}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 252, initial_cost: 29726961593.852062, final_cost: 7109.726791228106, loss: none}
    noise_sigma: {q_load: 0.00035038255631746615, q_motor: 0.08423547875024917, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset]
    correlation:
      - [1, 0.0959, 0.6658, 0.0581, -0.1747, -0.1716, 0, -0.0663, 0]
      - [0.0959, 1, 0.0309, 0.0173, -0.2266, -0.2444, 0, -0.5711, 0]
      - [0.6658, 0.0309, 1, 0.0324, 0.0316, 0.0342, 0, 0.015, 0]
      - [0.0581, 0.0173, 0.0324, 1, -0.0938, -0.0921, 0, -0.0254, 0]
      - [-0.1747, -0.2266, 0.0316, -0.0938, 1, 0.9971, 0, 0.3952, 0]
      - [-0.1716, -0.2444, 0.0342, -0.0921, 0.9971, 1, 0, 0.4261, 0]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.0663, -0.5711, 0.015, -0.0254, 0.3952, 0.4261, 0, 1, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 8.2681, rmse: 0.11019708504178717, white: false, lags_outside: 20}, q_motor: {fit_percent: 8.2209, rmse: 27.809254342753324, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 70201
      non_finite_evaluations: 7
      covariance: schur_complement
      at_zero: [b_motor]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: converged, iterations: 44}
        - {stage: 're-solve 1', termination: converged, iterations: 8}
      equation_error_condition_number: 2.6565929228629863
    warnings:
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
