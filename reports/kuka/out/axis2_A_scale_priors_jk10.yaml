# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 21.252669657547322  # kg m^2
    b_load: 41.02339121755708  # N m s/rad
    g_load: 250.08222916819204  # N m
    k_s: 338088.7507899191  # N m/rad
    k_d: 111.35128046260186  # N m s/rad
    J_motor: 0.028936917668595144  # kg m^2
    b_motor: 0.03145944303592528  # N m s/rad
    tau_c_motor: 1.7009555558910796  # N m
  uncertainty:  # 1-sigma
    J_load: 145.03397045305314
    b_load: 466.50974610461975
    g_load: 1710.165246214724
    k_s: 1136541.8083461877
    k_d: 751.5650803245549
    J_motor: 0.02168300061012052
    b_motor: 0.03927312400491292
    tau_c_motor: 2.1953096702256145
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [21034.852585377095, 48433.598304569125, 237737.3804433387, 164835973.4442922, 98516.23846523656, 1.6276954887069868, -1.1595788589399405, 3.197027910025845]
    - [48433.598304569125, 217631.34321059685, 571951.7355517586, 379813380.2894813, 152939.42324990017, 4.348870736387253, -4.58621561029726, 26.376457500050062]
    - [237737.3804433387, 571951.7355517586, 2924665.169360668, 1862930064.0389478, 1072322.5988576757, 21.533824593974757, -9.222796064027625, -279.0279955481342]
    - [164835973.4442922, 379813380.2894813, 1862930064.0389478, 1291727282118.8225, 772207341.9240104, 12771.859951411669, -9109.4844911983, 26031.8194917038]
    - [98516.23846523656, 152939.42324990017, 1072322.5988576757, 772207341.9240104, 564850.0699632547, 8.046771004657685, -5.730173076824602, 104.76815339656545]
    - [1.6276954887069868, 4.348870736387253, 21.533824593974757, 12771.859951411669, 8.046771004657685, 0.00047015251545848687, -6.144567820055746e-05, -0.003599407659787016]
    - [-1.1595788589399405, -4.58621561029726, -9.222796064027625, -9109.4844911983, -5.730173076824602, -6.144567820055746e-05, 0.0015423782691052674, -0.07449457395334674]
    - [3.197027910025845, 26.376457500050062, -279.0279955481342, 26031.8194917038, 104.76815339656545, -0.003599407659787016, -0.07449457395334674, 4.819384548186097]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1360, initial_cost: 505595117.5189242, final_cost: 6665.131827498642, measurement_residuals: 5002, residual_rms_sigma: 205.5796, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 72, bandwidth_s: 0.288, score_rho: 0.9081, sigma_over_white: {J_load: 49.58, b_load: 27.246, g_load: 64.732, k_s: 24.671, k_d: 32.068, J_motor: 182.872, b_motor: 84.485, tau_c_motor: 77.285, q_load_offset: 10.087, tau_load_bias: 206.16}}
    noise_sigma: {q_load: 0.00046791496965185994, q_motor: 0.08473474875013931, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.7158, 0.9585, 1, 0.9038, 0.5176, -0.2036, 0.01, 0, 0.9998, -0.7871]
      - [0.7158, 1, 0.7169, 0.7163, 0.4362, 0.4299, -0.2503, 0.0258, 0, 0.7151, -0.593]
      - [0.9585, 0.7169, 1, 0.9585, 0.8343, 0.5807, -0.1373, -0.0743, 0, 0.9553, -0.872]
      - [1, 0.7163, 0.9585, 1, 0.904, 0.5183, -0.2041, 0.0104, 0, 0.9998, -0.7868]
      - [0.9038, 0.4362, 0.8343, 0.904, 1, 0.4938, -0.1941, 0.0635, 0, 0.9047, -0.6668]
      - [0.5176, 0.4299, 0.5807, 0.5183, 0.4938, 1, -0.0722, -0.0756, 0, 0.5226, -0.2355]
      - [-0.2036, -0.2503, -0.1373, -0.2041, -0.1941, -0.0722, 1, -0.864, 0, -0.2021, 0.1305]
      - [0.01, 0.0258, -0.0743, 0.0104, 0.0635, -0.0756, -0.864, 1, 0, 0.0098, 0.0688]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9998, 0.7151, 0.9553, 0.9998, 0.9047, 0.5226, -0.2021, 0.0098, 0, 1, -0.7761]
      - [-0.7871, -0.593, -0.872, -0.7868, -0.6668, -0.2355, 0.1305, 0.0688, 0, -0.7761, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005140619644956577, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.006930147281845207, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1750.5939463827742, sigma: 1275.9956575878857, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1136541.8083461877, posterior_sigma_log: 3.3616670347378985, posterior_over_prior_sigma: 2.0887211670400765}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 751.5650803245549, posterior_sigma_log: 6.749496523095425, posterior_over_prior_sigma: 3.4685550750491347}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.006930147281845207, posterior_over_prior_sigma: 0.6930147281845207}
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
        J_load: [1114.5903839199725, 2126.724102693857, 29.39465346198283, 35.81964366175257, 21.91747637367848, 22.094068335708037, 58.78249907886356, 21.268865563978913, 29.565877807362774, 11.053540124786917]
        b_load: [444.4130848574315, 4.12767187e-314, 90.77781821135511, 42.900763108076525, 0, 12.111435644831891, 1.0586069341149941e-26, 1.8050721772050032e-17, 22.859555036836966, 132.83310227914922]
        g_load: [3666.796029254008, 3635.911129142728, 1742.4265180688597, 1768.6157636504904, 812.7520247697254, 1007.8620366631657, 2290.1032791949474, 1137.2327254662837, 791.9751984013828, 2433.13412323776]
        k_s: [658648.9838864605, 346057.375357607, 345419.6785674631, 555386.6540180322, 342386.76741867606, 350630.16508592066, 906079.1002590302, 338388.67828285915, 337891.43773480656, 5481379.520500401]
        k_d: [567.8710877242627, 1781.196404082279, 577.267542678339, 315.42213687906417, 478.7545038517935, 205.28654577187703, 261.9563235445743, 269.15844731787496, 2486.3332799858977, 2717.826603704489]
        J_motor: [0.03184570937774778, 0.03383987191029289, 0.037479941225892016, 0.038448059730861274, 0.029744714751223124, 0.03372522583431657, 0.03856899511674114, 0.03573818302428335, 0.033454642262755255, 0.0405952815607691]
        b_motor: [0.028170547486785193, 0.01855964264906985, 0.025259556994195107, 0.019896003410595723, 0.027270468211721677, 0.021797968628137338, 0.01862841818112448, 0.02520997650738694, 0.031048623712973688, 0.018669115429141996]
        tau_c_motor: [1.7439169081977246, 2.95224976412368, 2.6674795333067403, 2.6632090784197424, 2.342929783839667, 2.408225100502946, 2.8178815658406364, 1.8497766395754323, 1.712422039197604, 2.6482160762706557]
        q_load_offset: [-0.0028321039400508443, -0.004886364032652327, -0.004912993274975708, -0.0033802478838242766, -0.005212517691319836, -0.005017036310380415, -0.0021678939152181254, -0.004779849224799261, -0.004884571982868693, -0.00040121540289266136]
        tau_load_bias: [-2512.6330799569682, -2162.778232677314, -1965.6907292560966, -2084.19060132993, -1900.790107878785, -1903.7853874354546, -2216.7587908867026, -1792.0286122021298, -1771.7746624605518, -2180.0313750831933]
      intervals_95:
        J_load: [3.299719441565136e-05, 13688314.281610314]
        b_load: [0, 955.3824935826119]
        g_load: [0.00037766719550901337, 165598500.71553165]
        k_s: [465.0739048934833, 245775998.62728712]
        k_d: [0.00020017405553963017, 61941631.88249081]
        J_motor: [0.006662213066414942, 0.12568574373284708]
        b_motor: [0.002723418300162667, 0.3634023301053364]
        tau_c_motor: [0.13554510188131336, 21.34529217920491]
        q_load_offset: [-0.018723708317373182, 0.00844246902746003]
        tau_load_bias: [-4251.545435255028, 750.3575424894791]
      in_p: ['b_load']
      widened:
        J_load: {interval: [3.299719441565136e-05, 13688314.281610314], sigma_factor: 8.501681920434853}
        b_load: {interval: [0, 955.3824935826119], sigma_factor: 11.328108624874051}
        g_load: {interval: [0.00037766719550901337, 165598500.71553165], sigma_factor: 9.71378176432001}
        k_s: {interval: [465.0739048934833, 245775998.62728712], sigma_factor: 4.227405657744165}
        k_d: {interval: [0.00020017405553963017, 61941631.88249081], sigma_factor: 6.93449324460124}
        J_motor: {interval: [0.006662213066414942, 0.12568574373284708], sigma_factor: 25.246538817909876}
        b_motor: {interval: [0.002723418300162667, 0.3634023301053364], sigma_factor: 19.76407785325425}
        tau_c_motor: {interval: [0.13554510188131336, 21.34529217920491], sigma_factor: 13.285707508418138}
        q_load_offset: {interval: [-0.018723708317373182, 0.00844246902746003], sigma_factor: 1.7360892791134592}
        tau_load_bias: {interval: [-4251.545435255028, 750.3575424894791], sigma_factor: 27.400051886141583}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 66.7384, rmse: 0.00838642161926109, white: false, lags_outside: 20}, q_motor: {fit_percent: 66.0427, rmse: 2.2403676659505902, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 439414
      non_finite_evaluations: 1
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 1170}
        - {stage: 'full segments', termination: converged, iterations: 130}
        - {stage: 're-solve 1', termination: converged, iterations: 60}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [3.3e-05, 1.37e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 955] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0.000378, 1.66e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [465, 2.46e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.0002, 6.19e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_motor: its jackknife interval [0.00272, 0.363] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on tau_c_motor: its jackknife interval [0.136, 21.3] spans more than a factor 100; the log''s blocks do not determine it'
