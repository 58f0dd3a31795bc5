# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 6.658132780622702  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1502.4964397799367  # N m
    k_s: 499015.002937583  # N m/rad
    k_d: 2855.86172399806  # N m s/rad
    J_motor: 0.034283613689322916  # kg m^2
    b_motor: 0.023204692977261063  # N m s/rad
    tau_c_motor: 2.431145612377322  # N m
  uncertainty:  # 1-sigma
    J_load: 26.541693307381554
    g_load: 617.5030874539207
    k_s: 180048.6341818383
    k_d: 13408.346930142574
    J_motor: 0.006696423965153753
    b_motor: 0.009962881876491393
    tau_c_motor: 0.3424896545341837
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 123, initial_cost: 586236293.9017369, final_cost: 6468.514919443, measurement_residuals: 5002, residual_rms_sigma: 175.6408, loss: none, rk4_substeps: 1, step_stiffness: 24.313132753284478}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.8879, sigma_over_white: {J_load: 7.263, g_load: 33.433, k_s: 25.107, k_d: 16.722, J_motor: 46.216, b_motor: 31.53, tau_c_motor: 18.799, q_load_offset: 26.377, tau_load_bias: 7.243}}
    noise_sigma: {q_load: 0.0006622650700700418, q_motor: 0.06880433540844332, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3629, -0.5278, -0.3229, -0.1783, 0.4948, -0.3403, 0, -0.2481, -0.241]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3629, 0, 1, -0.6386, -0.02, 0.6323, 0.4596, -0.5327, 0, -0.6631, -0.711]
      - [-0.5278, 0, -0.6386, 1, 0.3928, 0.1019, -0.614, 0.8013, 0, 0.9397, 0.9016]
      - [-0.3229, 0, -0.02, 0.3928, 1, 0.426, -0.4874, 0.5379, 0, 0.3379, 0.3632]
      - [-0.1783, 0, 0.6323, 0.1019, 0.426, 1, -0.0824, 0.0826, 0, -0.0434, -0.1049]
      - [0.4948, 0, 0.4596, -0.614, -0.4874, -0.0824, 1, -0.6381, 0, -0.5414, -0.5934]
      - [-0.3403, 0, -0.5327, 0.8013, 0.5379, 0.0826, -0.6381, 1, 0, 0.7553, 0.8991]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.2481, 0, -0.6631, 0.9397, 0.3379, -0.0434, -0.5414, 0.7553, 0, 1, 0.9346]
      - [-0.241, 0, -0.711, 0.9016, 0.3632, -0.1049, -0.5934, 0.8991, 0, 0.9346, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.003610652774499571, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0014407183225406308, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2023.6933313218274, sigma: 22.251735856159286, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 180048.6341818383, posterior_sigma_log: 0.36080805811836253, posterior_over_prior_sigma: 0.2241826511795534}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 13408.346930142574, posterior_sigma_log: 4.695026659544138, posterior_over_prior_sigma: 2.4127664177215205}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0014407183225406308, posterior_over_prior_sigma: 0.1440718322540631}
    not_identifiable: []
    jackknife:
      blocks: 5
      t_quantile: 2.776445105197695
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [8.332070749753198, 6.658283661418565, 7.377771978885644, 8.007010074162281, 152.476877706393]
        g_load: [1626.375600154798, 1506.709692930905, 1237.5961499425612, 1841.9578008271967, 1729.6444998748848]
        k_s: [579384.5571706345, 499049.62467227434, 508950.010025894, 565713.1637771304, 613513.149926663]
        k_d: [5049.820444210608, 2855.7152779462735, 5063.482504902914, 5419.362762784517, 100347.24674487564]
        J_motor: [0.03554695493480714, 0.03431573766455233, 0.03267692514773417, 0.039377455735582614, 0.03536383480896739]
        b_motor: [0.024247479568676053, 0.0247038757900511, 0.021258835518536256, 0.01748060913295158, 0.020069332003192983]
        tau_c_motor: [2.421848188002393, 2.4312404209700085, 2.4708293297472035, 2.476704900132514, 2.709379510692726]
        q_load_offset: [-0.0029806996513328317, -0.003736148883994288, -0.0036468439706000217, -0.0031780966562433297, -0.0027787838360328553]
        tau_load_bias: [-2025.1576897018565, -2023.6943061646566, -2022.8294296514662, -2023.71276637077, -2029.7780037694893]
      intervals_95:
        J_load: [0.002692135941176397, 16466.750971361096]
        g_load: [671.392043678548, 3362.4103425214857]
        k_s: [246029.7263356461, 1012137.7480096691]
        k_d: [0.2879053938506398, 28328563.343375]
        J_motor: [0.02337885106374558, 0.05027476176626199]
        b_motor: [0.010002479606437622, 0.053832429293072095]
        tau_c_motor: [1.8445695906133173, 3.204253728706587]
        q_load_offset: [-0.006434460686679208, -0.0007868448623199343]
        tau_load_bias: [-2039.3824404418165, -2008.0042222018383]
      in_p: []
      widened:
        J_load: {interval: [0.002692135941176397, 16466.750971361096], sigma_factor: 2.626904441066004}
        g_load: {interval: [671.392043678548, 3362.4103425214857], sigma_factor: 4.976744578561799}
        k_s: {interval: [246029.7263356461, 1012137.7480096691], sigma_factor: 3.0873969646999946}
        k_d: {interval: [0.2879053938506398, 28328563.343375], sigma_factor: 4.910242905624626}
        J_motor: {interval: [0.02337885106374558, 0.05027476176626199], sigma_factor: 7.005724651218057}
        b_motor: {interval: [0.010002479606437622, 0.053832429293072095], sigma_factor: 7.821269627646545}
        tau_c_motor: {interval: [1.8445695906133173, 3.204253728706587], sigma_factor: 3.6977740332493103}
        q_load_offset: {interval: [-0.006434460686679208, -0.0007868448623199343], sigma_factor: 3.0437809901942066}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.6958, rmse: 0.006632222067973068, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.1889, rmse: 1.76888781956255, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 24878
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 53}
        - {stage: 'full segments', termination: converged, iterations: 46}
        - {stage: 're-solve 1', termination: converged, iterations: 24}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.00269, 1.65e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.288, 2.83e+07] spans more than a factor 100; the log''s blocks do not determine it'
