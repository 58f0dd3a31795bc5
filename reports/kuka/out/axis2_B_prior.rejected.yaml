# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 449.5203443738004  # kg m^2
    b_load: 1.8518999473828147e-29  # N m s/rad
    g_load: 21921.46956159164  # N m
    k_s: 50940844.18248921  # N m/rad
    k_d: 1.0862903998645739e-11  # N m s/rad
    J_motor: 0.21589708944347952  # kg m^2
    b_motor: 0.012813551458970803  # N m s/rad
    tau_c_motor: 3.4397373205436277  # N m
  uncertainty:  # 1-sigma
    J_load: 20.751918916694542
    b_load: 2314.57083803802
    g_load: 273.9428883927537
    k_s: 2161705.9331830107
    k_d: 3048.317557489013
    J_motor: 0.0024228961271428534
    b_motor: 0.03238811495078636
    tau_c_motor: 0.09559451169772049
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [430.64213872506474, -559.2595629235586, 197.03436902994005, 42345115.15372321, 1293.254075187413, -0.0044504864369667285, 0.006015400507432952, 0.13869510325140494]
    - [-559.2595629235586, 5357238.164296024, -398.23916812566813, 5742510.946068289, -4956902.773763394, 0.004146135415796346, -74.79139897092764, -3.4996547608722883]
    - [197.03436902994005, -398.23916812566813, 75044.7061009647, 21369827.466052294, -14020.199304235866, 0.5500073262753036, -0.01853108307314763, 2.0067427556658224]
    - [42345115.15372321, 5742510.946068289, 21369827.466052294, 4672972541558.632, 31527954.913232416, -417.45283304943956, -166.67716641709393, 6760.507737267575]
    - [1293.254075187413, -4956902.773763394, -14020.199304235866, 31527954.913232416, 9292239.931295782, -0.15135213990921603, 69.6100427250114, -27.913200130066805]
    - [-0.0044504864369667285, 0.004146135415796346, 0.5500073262753036, -417.45283304943956, -0.15135213990921603, 5.870425642923839e-06, -2.2248831528579189e-07, 1.4378361761105024e-05]
    - [0.006015400507432952, -74.79139897092764, -0.01853108307314763, -166.67716641709393, 69.6100427250114, -2.2248831528579189e-07, 0.0010489899900653513, -7.232477117618465e-05]
    - [0.13869510325140494, -3.4996547608722883, 2.0067427556658224, 6760.507737267575, -27.913200130066805, 1.4378361761105024e-05, -7.232477117618465e-05, 0.00913831066672562]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: 0.0024009006020038813}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.0006764145949120175, applied: false, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 23.20144444425216, b_load: 0, g_load: 3290.1302927572406, k_s: -1748616.6242975732, k_d: 76.69143825764267, J_motor: 0.046951311415138856, b_motor: 0.042910920411949244, tau_c_motor: 1.0715731277562575, tau_sensor_offset: 0, q_load_offset: .nan}, sigma: {J_load: 22.05614054963834, b_load: 0, g_load: 153.35363986268942, k_s: 205654.92081438436, k_d: 2653.6067462075484, J_motor: 0.0011600071269479938, b_motor: 0.001963418576227227, tau_c_motor: 0.0954336326113117, tau_sensor_offset: 0, q_load_offset: .nan}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 347, initial_cost: 8554918037.397955, final_cost: 7014.604163604646, loss: none}
    noise_sigma: {q_load: 0.0003147405982533793, q_motor: 0.06677518914003729, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, -0.0116, 0.0347, 0.9439, 0.0204, -0.0885, 0.0089, 0.0699, 0, 0.1178]
      - [-0.0116, 1, -0.0006, 0.0011, -0.7026, 0.0007, -0.9977, -0.0158, 0, -0.0004]
      - [0.0347, -0.0006, 1, 0.0361, -0.0168, 0.8287, -0.0021, 0.0766, 0, -0.0348]
      - [0.9439, 0.0011, 0.0361, 1, 0.0048, -0.0797, -0.0024, 0.0327, 0, 0.1241]
      - [0.0204, -0.7026, -0.0168, 0.0048, 1, -0.0205, 0.7051, -0.0958, 0, 0.0023]
      - [-0.0885, 0.0007, 0.8287, -0.0797, -0.0205, 1, -0.0028, 0.0621, 0, -0.043]
      - [0.0089, -0.9977, -0.0021, -0.0024, 0.7051, -0.0028, 1, -0.0234, 0, 0.0005]
      - [0.0699, -0.0158, 0.0766, 0.0327, -0.0958, 0.0621, -0.0234, 1, 0, -0.0004]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [0.1178, -0.0004, -0.0348, 0.1241, 0.0023, -0.043, 0.0005, -0.0004, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -8.111121225452861e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 8.10141510990534e-06, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 2161705.9331830107, posterior_over_prior_sigma: 0.9398721448621785}
    not_identifiable: []
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 24.1674, rmse: 0.10880433206921115, white: false, lags_outside: 20}, q_motor: {fit_percent: 24.1758, rmse: 29.08104487227731, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 85283
      non_finite_evaluations: 7
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: converged, iterations: 87}
        - {stage: 're-solve 1', termination: converged, iterations: 60}
      equation_error_condition_number: 3.1209659617405254
