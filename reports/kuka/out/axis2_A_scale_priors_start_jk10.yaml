# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 22.644782864671665  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 989.7787942428554  # N m
    k_s: 338880.41213315586  # N m/rad
    k_d: 82.34850154789802  # N m s/rad
    J_motor: 0.035050851189896925  # kg m^2
    b_motor: 0.03013331190721613  # N m s/rad
    tau_c_motor: 1.8581791700865382  # N m
  uncertainty:  # 1-sigma
    J_load: 71.97785837679172
    g_load: 1584.1672188295595
    k_s: 974616.0362519937
    k_d: 444.3383808584581
    J_motor: 0.004402933605276085
    b_motor: 0.02631317461345232
    tau_c_motor: 1.5018886477181543
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 341, initial_cost: 4035608162.537423, final_cost: 6157.2874985105245, measurement_residuals: 5002, residual_rms_sigma: 177.3923, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 219, bandwidth_s: 0.876, score_rho: 0.94, sigma_over_white: {J_load: 69.44, g_load: 49.813, k_s: 63.689, k_d: 30.102, J_motor: 26.364, b_motor: 59.163, tau_c_motor: 48.039, q_load_offset: 28.113, tau_load_bias: 100.01}}
    noise_sigma: {q_load: 0.0007641456852532197, q_motor: 0.07231809395477067, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.6528, 0.9999, 0.9112, 0.0476, 0.0668, -0.0469, 0, 0.9963, -0.432]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.6528, 0, 1, 0.653, 0.578, 0.3717, 0.3078, -0.3104, 0, 0.6141, -0.9129]
      - [0.9999, 0, 0.653, 1, 0.9061, 0.0451, 0.0742, -0.051, 0, 0.997, -0.4292]
      - [0.9112, 0, 0.578, 0.9061, 1, 0.1481, -0.1291, 0.0397, 0, 0.8869, -0.4398]
      - [0.0476, 0, 0.3717, 0.0451, 0.1481, 1, 0.0134, -0.0733, 0, -0.0016, -0.2605]
      - [0.0668, 0, 0.3078, 0.0742, -0.1291, 0.0134, 1, -0.8124, 0, 0.0807, -0.2771]
      - [-0.0469, 0, -0.3104, -0.051, 0.0397, -0.0733, -0.8124, 1, 0, -0.0523, 0.322]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9963, 0, 0.6141, 0.997, 0.8869, -0.0016, 0.0807, -0.0523, 0, 1, -0.3791]
      - [-0.432, 0, -0.9129, -0.4292, -0.4398, -0.2605, -0.2771, 0.322, 0, -0.3791, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0049624535227785985, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.006192476318104137, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1828.4759907266196, sigma: 723.3982700428514, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 974616.0362519937, posterior_sigma_log: 2.8759881107233753, posterior_over_prior_sigma: 1.7869518845705301}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 444.3383808584581, posterior_sigma_log: 5.395828369748885, posterior_over_prior_sigma: 2.7729072549256264}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.006192476318104137, posterior_over_prior_sigma: 0.6192476318104138}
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
        J_load: [26.410148452305265, 21.293823887238656, 20.904443527291164, 107.1308222232515, 27.808172884690425, 21.553485867869178, 23.204506565763566, 22.393139672790117, 21.136095141129037, 258.44420991475954]
        g_load: [1374.920391829723, 1063.2354392835969, 1267.8462367416719, 2402.7189457612444, 1361.2036763507006, 857.3043379523683, 1450.305553296855, 1160.5182427142024, 1043.3318966598063, 2528.2753455296674]
        k_s: [339304.34679638804, 339012.59855325526, 338890.52416796744, 1635005.784365739, 386440.6264845507, 338916.68948792, 341183.11030648986, 338995.32105903636, 338857.6725163481, 2764189.4357040515]
        k_d: [65.60143145034516, 25.865389791074982, 89.86196794507119, 1002.0688442622358, 261.328452679971, 113.75438191620744, 195.9668774366372, 77.96788536306603, 95.8816965368679, 3673.631055236856]
        J_motor: [0.034214769445538286, 0.03541916171710607, 0.03649352272784236, 0.0378461932200518, 0.03354603969487738, 0.03447047310071823, 0.03622236389844467, 0.0357881317880323, 0.035514232488869694, 0.036213051170507334]
        b_motor: [0.02937473469276449, 0.026709013278493267, 0.03599274411459544, 0.019472838686653574, 0.021528289218489267, 0.026585910448713224, 0.02481882071589302, 0.024774934485832092, 0.029610496191883415, 0.01940751086817771]
        tau_c_motor: [1.8969549938287844, 2.236978248665118, 1.8930819668893553, 2.808966857776093, 2.6597312792418837, 1.860997568722638, 2.3269673615368847, 1.886508978029605, 1.8636995255702722, 2.7703446409515973]
        q_load_offset: [-0.005174782984977039, -0.004918099806047544, -0.004870183024830062, -0.0012547656165944315, -0.00466904769619656, -0.005089720856949083, -0.005312599291084129, -0.004873494690518765, -0.00495140894496519, -0.00072570500209606]
        tau_load_bias: [-2000.7818050905255, -1843.022306079479, -1839.939551384306, -2250.1348028823913, -2013.024211340874, -1838.0281880102536, -2003.6561593734139, -1834.0210132820278, -1851.413990762871, -2232.545298206374]
      intervals_95:
        J_load: [0.04459858816412775, 11497.812197574902]
        g_load: [42.967734758136686, 22799.946682023427]
        k_s: [1207.691373741081, 95090464.52140883]
        k_d: [0.002102005595821505, 3226097.8375435323]
        J_motor: [0.027401378645396466, 0.04483577943413813]
        b_motor: [0.005441797347622895, 0.16685966574889394]
        tau_c_motor: [0.3811397755114726, 9.059221970496132]
        q_load_offset: [-0.01709970710626271, 0.007174800060705512]
        tau_load_bias: [-3246.3366000106084, -410.6153814426307]
      in_p: []
      widened:
        J_load: {interval: [0.04459858816412775, 11497.812197574902], sigma_factor: 7.095107276826956}
        g_load: {interval: [42.967734758136686, 22799.946682023427], sigma_factor: 9.136443069724043}
        k_s: {interval: [1207.691373741081, 95090464.52140883], sigma_factor: 6.526070137501736}
        k_d: {interval: [0.002102005595821505, 3226097.8375435323], sigma_factor: 7.756591260659745}
        J_motor: {interval: [0.027401378645396466, 0.04483577943413813], sigma_factor: 7.059542181001255}
        b_motor: {interval: [0.005441797347622895, 0.16685966574889394], sigma_factor: 14.085251439677876}
        tau_c_motor: {interval: [0.3811397755114726, 9.059221970496132], sigma_factor: 8.883269643211614}
        q_load_offset: {interval: [-0.01709970710626271, 0.007174800060705512], sigma_factor: 2.8365984956299743}
        tau_load_bias: {interval: [-3246.3366000106084, -410.6153814426307], sigma_factor: 12.833102295863512}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 71.3141, rmse: 0.007232717437452875, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.4704, rmse: 1.9482460044127259, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 101932
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 280}
        - {stage: 'full segments', termination: converged, iterations: 39}
        - {stage: 're-solve 1', termination: converged, iterations: 22}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.0446, 1.15e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [43, 2.28e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [1.21e+03, 9.51e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.0021, 3.23e+06] spans more than a factor 100; the log''s blocks do not determine it'
