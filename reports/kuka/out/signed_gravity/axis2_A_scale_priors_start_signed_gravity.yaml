# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 52.79124791603249  # kg m^2
    b_load: 42.88897706096493  # N m s/rad
    g_load: 1582.3854721256944  # N m
    k_s: 382997.3044192353  # N m/rad
    k_d: 1000.9109101979057  # N m s/rad
    J_motor: 0.03628489912984626  # kg m^2
    b_motor: 0.021605364523527692  # N m s/rad
    tau_c_motor: 2.575147000469883  # N m
  uncertainty:  # 1-sigma
    J_load: 21.299263395169614
    b_load: 185.49013024205567
    g_load: 135.87396224787884
    k_s: 150221.09592290423
    k_d: 784.9933018616061
    J_motor: 0.000669532338738897
    b_motor: 0.002588103983721014
    tau_c_motor: 0.12296354518981477
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [453.6586211768122, -93.38832725420787, 961.9921152010329, 3143646.9833056643, 11615.343974677291, -0.008297757555628539, 0.011638344452386054, -0.8571127267908025]
    - [-93.38832725420787, 34406.58841721477, -957.8465776457764, 144312.99299175714, -23632.120672716563, 0.008588473420387148, -0.39593497545691236, -2.962693650291746]
    - [961.9921152010329, -957.8465776457764, 18461.733616938007, 5759834.26956362, -11451.458313412486, 0.010479494171795603, 0.13985294257980935, -13.051922824238979]
    - [3143646.9833056643, 144312.99299175714, 5759834.26956362, 22566377660.278397, 90633175.35143812, -52.83817646208414, 57.25518825128365, -5559.4522953336555]
    - [11615.343974677291, -23632.120672716563, -11451.458313412486, 90633175.35143812, 616214.4839675868, -0.13973543035854605, 0.024088645508534425, 12.650610200451025]
    - [-0.008297757555628539, 0.008588473420387148, 0.010479494171795603, -52.83817646208414, -0.13973543035854605, 4.482735526171771e-07, -3.0335813010341116e-07, 6.575431160440382e-06]
    - [0.011638344452386054, -0.39593497545691236, 0.13985294257980935, 57.25518825128365, 0.024088645508534425, -3.0335813010341116e-07, 6.698282230552583e-06, -9.463514397430328e-05]
    - [-0.8571127267908025, -2.962693650291746, -13.051922824238979, -5559.4522953336555, 12.650610200451025, 6.575431160440382e-06, -9.463514397430328e-05, 0.01512003344564762]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 187, initial_cost: 352100816.6633826, final_cost: 6631.024707670558, measurement_residuals: 5002, residual_rms_sigma: 169.2756, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9573, sigma_over_white: {J_load: 8.143, b_load: 7.149, g_load: 4.23, k_s: 13.439, k_d: 4.04, J_motor: 3.964, b_motor: 4.783, tau_c_motor: 4.448, q_load_offset: 14.144, tau_load_bias: 6.571}}
    noise_sigma: {q_load: 0.0007524560973950301, q_motor: 0.06659228833602118, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.0236, 0.3324, 0.9825, 0.6947, -0.5819, 0.2111, -0.3273, 0, 0.9921, -0.0608]
      - [-0.0236, 1, -0.038, 0.0052, -0.1623, 0.0692, -0.8247, -0.1299, 0, 0.0007, 0.0468]
      - [0.3324, -0.038, 1, 0.2822, -0.1074, 0.1152, 0.3977, -0.7812, 0, 0.2758, -0.8927]
      - [0.9825, 0.0052, 0.2822, 1, 0.7686, -0.5253, 0.1473, -0.301, 0, 0.9936, -0.0278]
      - [0.6947, -0.1623, -0.1074, 0.7686, 1, -0.2659, 0.0119, 0.1311, 0, 0.7499, 0.2863]
      - [-0.5819, 0.0692, 0.1152, -0.5253, -0.2659, 1, -0.1751, 0.0799, 0, -0.5653, -0.1443]
      - [0.2111, -0.8247, 0.3977, 0.1473, 0.0119, -0.1751, 1, -0.2974, 0, 0.1596, -0.3115]
      - [-0.3273, -0.1299, -0.7812, -0.301, 0.1311, 0.0799, -0.2974, 1, 0, -0.3014, 0.6723]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9921, 0.0007, 0.2758, 0.9936, 0.7499, -0.5653, 0.1596, -0.3014, 0, 1, -0.0023]
      - [-0.0608, 0.0468, -0.8927, -0.0278, 0.2863, -0.1443, -0.3115, 0.6723, 0, -0.0023, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004607527437170371, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0018766738045674902, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2015.7252811478022, sigma: 48.49217117403044, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 150221.09592290423, posterior_sigma_log: 0.39222494307288824, posterior_over_prior_sigma: 0.2437030593368405}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 784.9933018616061, posterior_sigma_log: 0.78427889421886, posterior_over_prior_sigma: 0.40303962369465324}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0018766738045674902, posterior_over_prior_sigma: 0.18766738045674902}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 74.2864, rmse: 0.0064833027934730805, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.5858, rmse: 1.7427024664580146, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 32732
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 62}
        - {stage: 'full segments', termination: converged, iterations: 75}
        - {stage: 're-solve 1', termination: converged, iterations: 50}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
