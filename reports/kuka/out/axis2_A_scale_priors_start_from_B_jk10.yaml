# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 11.484936457697456  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1918.5076525607772  # N m
    k_s: 921586.6930696036  # N m/rad
    k_d: 771.3965584071473  # N m s/rad
    J_motor: 0.03890367996462519  # kg m^2
    b_motor: 0.023893249609159114  # N m s/rad
    tau_c_motor: 2.370067852070583  # N m
  uncertainty:  # 1-sigma
    J_load: 57.72878332807904
    g_load: 1368.7358097397891
    k_s: 1486528.1681593142
    k_d: 3414.9424636959957
    J_motor: 0.015001955088826959
    b_motor: 0.021788120553953617
    tau_c_motor: 1.3755763372267529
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 261, initial_cost: 4250898566.9488516, final_cost: 6617.265127146894, measurement_residuals: 5002, residual_rms_sigma: 171.5304, loss: none, rk4_substeps: 1, step_stiffness: 24.313132753284478}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 234, bandwidth_s: 0.936, score_rho: 0.8214, sigma_over_white: {J_load: 59.289, g_load: 50.041, k_s: 50.775, k_d: 13.758, J_motor: 84.705, b_motor: 61.879, tau_c_motor: 66.026, q_load_offset: 33.192, tau_load_bias: 107.717}}
    noise_sigma: {q_load: 0.00045290389369053385, q_motor: 0.06698379238815133, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.4727, 0.9878, 0.6974, -0.2914, 0.138, -0.084, 0, 0.9938, 0.0489]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.4727, 0, 1, 0.4255, 0.1841, -0.2215, 0.4871, -0.6712, 0, 0.4465, -0.5364]
      - [0.9878, 0, 0.4255, 1, 0.7544, -0.2463, 0.0822, -0.0448, 0, 0.994, 0.071]
      - [0.6974, 0, 0.1841, 0.7544, 1, 0.0855, -0.0955, 0.1343, 0, 0.7112, 0.1945]
      - [-0.2914, 0, -0.2215, -0.2463, 0.0855, 1, -0.4911, 0.5452, 0, -0.2846, 0.5723]
      - [0.138, 0, 0.4871, 0.0822, -0.0955, -0.4911, 1, -0.6299, 0, 0.1061, -0.5936]
      - [-0.084, 0, -0.6712, -0.0448, 0.1343, 0.5452, -0.6299, 1, 0, -0.0653, 0.9371]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9938, 0, 0.4465, 0.994, 0.7112, -0.2846, 0.1061, -0.0653, 0, 1, 0.0673]
      - [0.0489, 0, -0.5364, 0.071, 0.1945, 0.5723, -0.5936, 0.9371, 0, 0.0673, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0019545721687809045, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0020139873422365877, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2053.3963099213515, sigma: 538.1410499431943, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1486528.1681593142, posterior_sigma_log: 1.613009583730006, posterior_over_prior_sigma: 1.0022192041509101}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 3414.9424636959957, posterior_sigma_log: 4.42696097937939, posterior_over_prior_sigma: 2.275007909038637}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0020139873422365877, posterior_over_prior_sigma: 0.20139873422365875}
    not_identifiable: []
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
        J_load: [884.0508048820344, 11.759642441785942, 11.702588171433344, 4.389234744191908, 11.929553594017335, 10.964375521651744, 11.484350091420035, 12.752735844115573, 6.609642172406211, 4.3058611209676]
        g_load: [3308.729418332534, 1595.050768818483, 2128.1710829750837, 1942.1421162058723, 1789.5490693601334, 1884.4043776048115, 1889.7081576816317, 2129.0968537593394, 2294.4792729607634, 2308.532949512804]
        k_s: [2228380.2701989706, 2215375.62209579, 923029.2503183733, 1172220.4400926363, 921791.7743727876, 1058486.613189433, 921656.6881732171, 962051.0391312925, 1154707.6775456795, 1857965.228749081]
        k_d: [23997.44460399743, 226.70640092726464, 792.1421451639316, 1274.4632859256235, 761.4504871134909, 401.32810191100066, 771.2858123909936, 388.18621423435746, 1849.6374691090916, 2217.147562264362]
        J_motor: [0.02776891158452735, 0.03659937081239454, 0.038852573693728194, 0.03940170428804797, 0.037113130714120264, 0.036980147804429, 0.038903681423490544, 0.040099726829993354, 0.039524765716611, 0.03978145017957027]
        b_motor: [0.030853129450178998, 0.014134220720299807, 0.029580579103072498, 0.020730765642215147, 0.02331224844263368, 0.018919836477027555, 0.019879300359024972, 0.017693959123855105, 0.018546549644725602, 0.01939101773827848]
        tau_c_motor: [1.7807354037962357, 3.311927888250325, 2.411230068787539, 2.6086231782280067, 2.4120817893071096, 2.692008193173425, 2.3700739677639913, 2.466942556304957, 2.876689484212307, 2.7501230641074073]
        q_load_offset: [-0.0009437820705513631, -0.0008499569638336133, -0.001908577315698297, -0.0016718988966399684, -0.001971690793036548, -0.001800243325128042, -0.0020148573298014514, -0.0018261863302430393, -0.001582309519373096, -0.0010183143017456792]
        tau_load_bias: [-2505.539684076295, -1970.0425919758052, -2054.347928241696, -2118.0076364842957, -2053.9191503160896, -2113.5759409619077, -2053.391416456176, -2048.545650797428, -2162.0936186717613, -2156.0494530774786]
      intervals_95:
        J_load: [0.0006046498244518196, 218149.0179988609]
        g_load: [473.8850971281584, 7767.012795379929]
        k_s: [39040.44135899065, 21754929.075548947]
        k_d: [0.1315141359650473, 4524628.823783166]
        J_motor: [0.018270318020811336, 0.08283907883081114]
        b_motor: [0.003999954351102641, 0.14272347301368807]
        tau_c_motor: [0.7598332463839788, 7.392703136050758]
        q_load_offset: [-0.005901987359564615, 0.0019928430220028056]
        tau_load_bias: [-3108.152767810013, -998.6398520326902]
      in_p: []
      widened:
        J_load: {interval: [0.0006046498244518196, 218149.0179988609], sigma_factor: 13.448435004373108}
        g_load: {interval: [473.8850971281584, 7767.012795379929], sigma_factor: 16.28870991612928}
        k_s: {interval: [39040.44135899065, 21754929.075548947], sigma_factor: 4.078651192972217}
        k_d: {interval: [0.1315141359650473, 4524628.823783166], sigma_factor: 5.606230490070808}
        J_motor: {interval: [0.018270318020811336, 0.08283907883081114], sigma_factor: 24.323184717727933}
        b_motor: {interval: [0.003999954351102641, 0.14272347301368807], sigma_factor: 13.075267359744482}
        tau_c_motor: {interval: [0.7598332463839788, 7.392703136050758], sigma_factor: 12.329083030895058}
        q_load_offset: {interval: [-0.005901987359564615, 0.0019928430220028056], sigma_factor: 2.5136820530162343}
        tau_load_bias: {interval: [-3108.152767810013, -998.6398520326902], sigma_factor: 18.877458023907035}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.9581, rmse: 0.006566085322580265, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.3428, rmse: 1.7587370538014764, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 44340
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 87}
        - {stage: 'full segments', termination: converged, iterations: 134}
        - {stage: 're-solve 1', termination: converged, iterations: 40}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.000605, 2.18e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [3.9e+04, 2.18e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.132, 4.52e+06] spans more than a factor 100; the log''s blocks do not determine it'
