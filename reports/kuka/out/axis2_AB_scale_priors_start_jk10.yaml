# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 22.842559156484782  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 845.6252551407297  # N m
    k_s: 339181.8598188414  # N m/rad
    k_d: 15.341252111201857  # N m s/rad
    J_motor: 0.040349518163098605  # kg m^2
    b_motor: 0.030504634386872845  # N m s/rad
    tau_c_motor: 1.884244164129379  # N m
  uncertainty:  # 1-sigma
    J_load: 84.2248170504992
    g_load: 1763.2184723356538
    k_s: 584993.5334394306
    k_d: 231.505840481796
    J_motor: 0.03759879726212461
    b_motor: 0.01433839355867906
    tau_c_motor: 0.6366051545269643
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030882505650236345, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.2366444053350395e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030882505650236345, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 10.283145477294374, b_load: 0, g_load: 0, k_s: 228575.69738568974, k_d: 17.136772273291037, J_motor: 0.03115323311433917, b_motor: 0.032528439438043386, tau_c_motor: 1.7002688269201338, tau_sensor_offset: 0, q_load_offset: -0.008132862218925146, tau_load_bias: -1842.5791609903658}, sigma: {J_load: 1.4004723787324938, b_load: 0, g_load: 0, k_s: 14685.706627097446, k_d: 229.07203857138737, J_motor: 0.00016246800181392103, b_motor: 0.00041724559986803985, tau_c_motor: 0.024026600600067737, tau_sensor_offset: 0, q_load_offset: 1.972813870242135e-05, tau_load_bias: 4.588588957189036}}
    output_error: {status: converged, segments: 100, segment_duration_s: 0.2, decimation: 1, residuals: 10399, iterations: 388, initial_cost: 7799144428.193208, final_cost: 13697.431288498476, measurement_residuals: 10004, residual_rms_sigma: 178.3261, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac_and_logs, kernel: bartlett, bandwidth_samples: 328, bandwidth_s: 1.312, score_rho: 0.9479, sigma_over_white: {J_load: 18.109, g_load: 5.462, k_s: 18.071, k_d: 1.488, J_motor: 5.482, b_motor: 4.172, tau_c_motor: 5.993, q_load_offset: 18.191, tau_load_bias: 6.706}, logs: 2, logs_t_quantile: 12.7062, cluster_correction: cr2, interval: 'the wider of 1.96 sigma_hac and logs_t_quantiles sigma_logs; sigma and the covariance: the HAC ones scaled to that half-width / 1.96 (normal tails, not Student-t ones; the between-log scatter has rank <= logs - 1)', sigma_logs_over_hac: {J_load: 0.534, g_load: 2.862, k_s: 0.543, k_d: 0.893, J_motor: 8.049, b_motor: 2.019, tau_c_motor: 1.167, q_load_offset: 0.476, tau_load_bias: 3.7}, logs_degrees_of_freedom: {J_load: 1, g_load: 1, k_s: 1, k_d: 1, J_motor: 1, b_motor: 1, tau_c_motor: 1, q_load_offset: 1, tau_load_bias: 1}, logs_t_quantiles: {J_load: 12.7062, g_load: 12.7062, k_s: 12.7062, k_d: 12.7062, J_motor: 12.7062, b_motor: 12.7062, tau_c_motor: 12.7062, q_load_offset: 12.7062, tau_load_bias: 12.7062}, logs_information_share: [0.602, 0.398]}
    noise_sigma: {q_load: 0.000566210891786331, q_motor: 0.06341928494809404, tau_load: 1}
    data_noise_sigma: {q_load: 1.1660661780561654e-05, q_motor: 0.00026706114071670204}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.5039, 0.9999, 0.5814, -0.2342, 0.0687, 0.0575, 0, 0.9987, 0.2839]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5039, 0, 1, 0.5032, 0.2621, -0.1293, -0.0261, 0.0264, 0, 0.5323, 0.1375]
      - [0.9999, 0, 0.5032, 1, 0.5781, -0.2334, 0.071, 0.0576, 0, 0.9988, 0.2916]
      - [0.5814, 0, 0.2621, 0.5781, 1, -0.2333, -0.3138, 0.239, 0, 0.5723, -0.0964]
      - [-0.2342, 0, -0.1293, -0.2334, -0.2333, 1, -0.0938, 0.1003, 0, -0.2529, 0.3046]
      - [0.0687, 0, -0.0261, 0.071, -0.3138, -0.0938, 1, -0.5979, 0, 0.0644, -0.1428]
      - [0.0575, 0, 0.0264, 0.0576, 0.239, 0.1003, -0.5979, 1, 0, 0.0611, 0.4192]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9987, 0, 0.5323, 0.9988, 0.5723, -0.2529, 0.0644, 0.0611, 0, 1, 0.3029]
      - [0.2839, 0, 0.1375, 0.2916, -0.0964, 0.3046, -0.1428, 0.4192, 0, 0.3029, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005303567863347002, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.008011727415286331, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1829.0483982933029, sigma: 455.27508508454883, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 584993.5334394306, posterior_sigma_log: 1.7247193990618437, posterior_over_prior_sigma: 1.0716284149497837}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 231.505840481796, posterior_sigma_log: 15.09041366400304, posterior_over_prior_sigma: 7.754938567604999}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.008011727415286331, posterior_over_prior_sigma: 0.801172741528633}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.15 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 6.07 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0.558 of its prior''s (posterior variance 0.642 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
    jackknife:
      blocks: 10
      t_quantile: 2.262157162798246
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [22.030897613741793, 396.9065788590386, 23.61543324028636, 36.278506308571906, 29.822242183733422, 90.24880931786316, 23.18214078735661, 22.842303923093798, 31.51532088413931, 59.28343807755383]
        g_load: [835.4312678174726, 989.0721874783844, 909.2212306866876, 847.1291926941633, 968.9558555909713, 1073.2871828084062, 835.2371221907457, 845.62597546526, 863.7950353263035, 1166.2849903393792]
        k_s: [339115.2312120404, 340788.31120751967, 339651.03426636365, 349594.5583324949, 348325.3371769479, 907491.4071134084, 339129.44216000737, 339181.94228663546, 376359.8945027031, 909008.5747180884]
        k_d: [43.93570882192004, 5166.945298553031, 9084.08942389889, 22301.496247789764, 2959.839837005462, 540.507612284913, 193.07759662463314, 15.380184662896047, 209.40294360530527, 240.21824363833952]
        J_motor: [0.03926093179045833, 0.03631503371279953, 0.04122019141453208, 0.041616198413607614, 0.03977105910282628, 0.03878426158635364, 0.03925574029576508, 0.04034958513700975, 0.03880038541820391, 0.04031342948101983]
        b_motor: [0.03082008185295337, 0.03454706815564182, 0.029788807964260953, 0.025802915925692838, 0.029123114423225026, 0.02940402980243237, 0.028545263074030082, 0.030052031518109985, 0.026782846921600368, 0.027170659810051002]
        tau_c_motor: [1.9167370020341072, 1.9369870728945788, 1.895183994126355, 2.096629814248216, 1.9919309874817028, 2.0704556590493675, 2.058091660827951, 1.8842519322808733, 2.2142523458135632, 2.1655363830950654]
        q_load_offset: [-0.005359244769266099, -0.005371812741669789, -0.005325886049256338, -0.0053206266745813675, -0.005226322027452771, -0.0021039808735811966, -0.005356342923486562, -0.00518977752357125, -0.004887682421306248, -0.002066842789505008]
        tau_load_bias: [-1850.938897280884, -1852.184536571135, -1829.8239044811278, -1871.1389973236312, -1863.796437072424, -1907.9677915811578, -1846.8264365382063, -1829.048728744301, -1870.717703152073, -1890.2280348767108]
      intervals_95:
        J_load: [0.01660147622473082, 31429.886219408625]
        g_load: [316.79722896199445, 2257.223254366316]
        k_s: [16903.555707297284, 6805925.097788946]
        k_d: [2.1909949397047984e-12, 107418785901515.95]
        J_motor: [0.03042137118105842, 0.05351775915373385]
        b_motor: [0.016460711447580812, 0.05653052858863785]
        tau_c_motor: [1.0361041531094304, 3.426659433224607]
        q_load_offset: [-0.015118634330754695, 0.004511498604060691]
        tau_load_bias: [-2100.6576142095187, -1557.439182377087]
      in_p: []
      widened:
        J_load: {interval: [0.01660147622473082, 31429.886219408625], sigma_factor: 2.144842959720627}
        k_d: {interval: [2.1909949397047984e-12, 107418785901515.95], sigma_factor: 3.1480953743642037}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 68.7508, rmse: 0.007877752105016714, white: false, lags_outside: 20}, q_motor: {fit_percent: 67.6401, rmse: 2.134977029182768, white: false, lags_outside: 20}}}
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 71.095, rmse: 0.004546229445790868, white: false, lags_outside: 20}, q_motor: {fit_percent: 71.4909, rmse: 1.1858867108427156, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 136892
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 125}
        - {stage: 'full segments', termination: converged, iterations: 87}
        - {stage: 're-solve 1', termination: converged, iterations: 176}
      equation_error_condition_number: 7.496825769883337
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 1.15 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'
      - 'k_d is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 6.07 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'
      - 'q_load_offset is not identifiable from these logs: the data''s information on it is 0.558 of its prior''s (posterior variance 0.642 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.0166, 3.14e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [1.69e+04, 6.81e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [2.19e-12, 1.07e+14] spans more than a factor 100; the log''s blocks do not determine it'
