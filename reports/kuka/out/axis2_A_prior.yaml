# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 19.082455730983934  # kg m^2
    b_load: 5.258873253702755e-29  # N m s/rad
    g_load: 2470.7753184485596  # N m
    k_s: 310983.33125363226  # N m/rad
    k_d: 94.11843680571857  # N m s/rad
    J_motor: 0.03659639993124397  # kg m^2
    b_motor: 0.027272246785571358  # N m s/rad
    tau_c_motor: 2.2372929164356843  # N m
  uncertainty:  # 1-sigma
    J_load: 7.00668828422734
    b_load: 296.16204758666834
    g_load: 100.79239181857943
    k_s: 117356.3544757207
    k_d: 309.4361106432098
    J_motor: 0.0005012315656420526
    b_motor: 0.0033253491304591726
    tau_c_motor: 0.13952691198732528
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [49.09368071232866, 33.99140229092665, -464.4582754936837, 821305.973187213, 377.77328505191485, 4.461848100842747e-05, -0.001512531104356104, 0.042632154691323323]
    - [33.99140229092665, 87711.95843072799, 7266.1149202008555, 897201.4643039149, -87576.10816796804, 0.03447793600481387, -0.8535186962850478, -6.880059160691873]
    - [-464.4582754936837, 7266.1149202008555, 10159.106248510037, -7877166.028787239, -11904.058438746852, 0.013866890357653849, -0.021908707440248656, -5.381854991433072]
    - [821305.973187213, 897201.4643039149, -7877166.028787239, 13772513935.83101, 6332034.925607868, 0.33922852492241606, -28.869285141685925, 708.7250659778429]
    - [377.77328505191485, -87576.10816796804, -11904.058438746852, 6332034.925607868, 95750.70656999678, -0.04874346030650078, 0.86785817731272, 3.9727201512360852]
    - [4.461848100842747e-05, 0.03447793600481387, 0.013866890357653849, 0.33922852492241606, -0.04874346030650078, 2.5123308239598326e-07, -7.736192698417016e-07, 3.139236182532063e-05]
    - [-0.001512531104356104, -0.8535186962850478, -0.021908707440248656, -28.869285141685925, 0.86785817731272, -7.736192698417016e-07, 1.1057946839445576e-05, -9.007150310633632e-05]
    - [0.042632154691323323, -6.880059160691873, -5.381854991433072, 708.7250659778429, 3.9727201512360852, 3.139236182532063e-05, -9.007150310633632e-05, 0.019467759168718818]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 609, initial_cost: 4193163813.3289604, final_cost: 5879.337271847824, loss: none}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9386, sigma_over_white: {J_load: 13.644, b_load: 7.066, g_load: 3.008, k_s: 14.369, k_d: 6.887, J_motor: 2.644, b_motor: 4.464, tau_c_motor: 4.51, q_load_offset: 14.764, tau_load_bias: 5.201}}
    noise_sigma: {q_load: 0.001557548159857505, q_motor: 0.08025081791161359, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0164, -0.6577, 0.9988, 0.1742, 0.0127, -0.0649, 0.0436, 0, 0.9867, 0.3317]
      - [0.0164, 1, 0.2434, 0.0258, -0.9556, 0.2323, -0.8667, -0.1665, 0, 0.0225, -0.1449]
      - [-0.6577, 0.2434, 1, -0.6659, -0.3817, 0.2745, -0.0654, -0.3827, 0, -0.6682, -0.5854]
      - [0.9988, 0.0258, -0.6659, 1, 0.1744, 0.0058, -0.074, 0.0433, 0, 0.9836, 0.3473]
      - [0.1742, -0.9556, -0.3817, 0.1744, 1, -0.3143, 0.8434, 0.092, 0, 0.154, 0.1949]
      - [0.0127, 0.2323, 0.2745, 0.0058, -0.3143, 1, -0.4641, 0.4489, 0, -0.0083, 0.3906]
      - [-0.0649, -0.8667, -0.0654, -0.074, 0.8434, -0.4641, 1, -0.1941, 0, -0.0515, -0.1736]
      - [0.0436, -0.1665, -0.3827, 0.0433, 0.092, 0.4489, -0.1941, 1, 0, 0.0154, 0.8249]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9867, 0.0225, -0.6682, 0.9836, 0.154, -0.0083, -0.0515, 0.0154, 0, 1, 0.3189]
      - [0.3317, -0.1449, -0.5854, 0.3473, 0.1949, 0.3906, -0.1736, 0.8249, 0, 0.3189, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005256446490863383, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00211074285692488, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2053.508651333609, sigma: 30.81392378384859, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 117356.3544757207, posterior_over_prior_sigma: 0.05102450194596552}
    not_identifiable: []
    min_fit_percent: 50
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 69.6497, rmse: 0.00765238135555936, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.5876, rmse: 1.940513800106623, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 206035
      non_finite_evaluations: 4
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 522}
        - {stage: 'full segments', termination: converged, iterations: 63}
        - {stage: 're-solve 1', termination: converged, iterations: 24}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
