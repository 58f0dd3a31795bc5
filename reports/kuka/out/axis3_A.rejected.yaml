# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 20056.322612608594  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 11751.454423327792  # N m
    k_s: 1229405.9936337867  # N m/rad
    k_d: 1187695.8152906883  # N m s/rad
    J_motor: 0.031245387693337935  # kg m^2
    b_motor: 0  # N m s/rad
    tau_c_motor: 3.9967276048332914  # N m
  uncertainty:  # 1-sigma
    J_load: 268.1269684342261
    g_load: 113.13825649611272
    k_s: 12315.161760306713
    k_d: 54938.02530080562
    J_motor: 0.0015056417552823307
    tau_c_motor: 0.09323242248918907
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0029883106573749606, tau_motor: 0.0035949353370821513}
    channel_delays_sigma: {q_load: 2.4649794020845202e-05, tau_motor: 0.0021032672623778944}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0029883106573749606, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.0035949353370821513, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 900.6055674566438, b_load: 0, g_load: 3837.19229974569, k_s: 843880.0223431465, k_d: 680.0291317100458, J_motor: 0.022993993687090698, b_motor: 0, tau_c_motor: 3.6040012351974178, tau_sensor_offset: 0}, sigma: {J_load: 60.491830542072535, b_load: 0, g_load: 83.42680063091716, k_s: 7856.005456174659, k_d: 7221.1888362736245, J_motor: 0.001572620296956739, b_motor: 0, tau_c_motor: 0.08794991053156527, tau_sensor_offset: 0}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 351, initial_cost: 24775743426.79199, final_cost: 7439.41077318548, loss: none}
    noise_sigma: {q_load: 0.00022846531385676267, q_motor: 0.05383801553621324, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset]
    correlation:
      - [1, 0, 0.7118, 0.131, -0.2157, -0.3061, 0, 0.0095, 0]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0]
      - [0.7118, 0, 1, 0.1321, 0.1012, 0.0333, 0, 0.0659, 0]
      - [0.131, 0, 0.1321, 1, 0.1205, 0.0731, 0, 0.0388, 0]
      - [-0.2157, 0, 0.1012, 0.1205, 1, 0.9844, 0, 0.2136, 0]
      - [-0.3061, 0, 0.0333, 0.0731, 0.9844, 1, 0, 0.2058, 0]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.0095, 0, 0.0659, 0.0388, 0.2136, 0.2058, 0, 1, 0]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 38.9911, rmse: 0.18193339197506386, white: false, lags_outside: 20}, q_motor: {fit_percent: 39.0149, rmse: 45.87770677988594, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 90834
      non_finite_evaluations: 2
      covariance: schur_complement
      at_zero: [b_load, b_motor]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: converged, iterations: 143}
        - {stage: 're-solve 1', termination: converged, iterations: 8}
      equation_error_condition_number: 1.7515331458495853
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
