# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 24.135458239794115  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 781.327286431753  # N m
    k_s: 338122.6242328798  # N m/rad
    k_d: 213.09307501298832  # N m s/rad
    J_motor: 0.03400452601166811  # kg m^2
    b_motor: 0.031910817560105  # N m s/rad
    tau_c_motor: 1.7032403795355573  # N m
  uncertainty:  # 1-sigma
    J_load: 99.68267274301411
    g_load: 1556.6507182880987
    k_s: 1246648.6527760446
    k_d: 1378.86389754808
    J_motor: 0.008346739200349743
    b_motor: 0.029922013620440245
    tau_c_motor: 1.51510793618445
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 377, initial_cost: 4193163814.2616067, final_cost: 6738.532961277999, measurement_residuals: 5002, residual_rms_sigma: 191.7321, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 243, bandwidth_s: 0.972, score_rho: 0.9478, sigma_over_white: {J_load: 81.693, g_load: 49.771, k_s: 74.974, k_d: 42.256, J_motor: 52.428, b_motor: 66.283, tau_c_motor: 47.221, q_load_offset: 22.792, tau_load_bias: 101.103}}
    noise_sigma: {q_load: 0.0004985324049409116, q_motor: 0.07576781117237656, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.7742, 0.9995, 0.9241, 0.2862, -0.1545, 0.1591, 0, 0.9967, -0.6217]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.7742, 0, 1, 0.7758, 0.643, 0.5245, -0.097, 0.0919, 0, 0.7423, -0.9348]
      - [0.9995, 0, 0.7758, 1, 0.9146, 0.2819, -0.149, 0.158, 0, 0.9979, -0.6195]
      - [0.9241, 0, 0.643, 0.9146, 1, 0.3718, -0.261, 0.2107, 0, 0.9052, -0.5175]
      - [0.2862, 0, 0.5245, 0.2819, 0.3718, 1, -0.1779, 0.1341, 0, 0.2469, -0.3793]
      - [-0.1545, 0, -0.097, -0.149, -0.261, -0.1779, 1, -0.8513, 0, -0.134, 0.0922]
      - [0.1591, 0, 0.0919, 0.158, 0.2107, 0.1341, -0.8513, 1, 0, 0.1476, -0.0547]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9967, 0, 0.7423, 0.9979, 0.9052, 0.2469, -0.134, 0.1476, 0, 1, -0.5756]
      - [-0.6217, 0, -0.9348, -0.6195, -0.5175, -0.3793, 0.0922, -0.0547, 0, -0.5756, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004869163315590945, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.005352045005986677, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1754.555092209287, sigma: 721.0794855523797, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1246648.6527760446, posterior_sigma_log: 3.686972013790545, posterior_over_prior_sigma: 2.2908445149116687}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 1378.86389754808, posterior_sigma_log: 6.470711905884489, posterior_over_prior_sigma: 3.325288122386249}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.005352045005986677, posterior_over_prior_sigma: 0.5352045005986676}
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
        J_load: [28.116220842080285, 24.746592101331718, 21.6118458350209, 79.94512746101287, 22.789672620230228, 21.583624569821428, 24.279406363516756, 25.21913956306004, 22.12398698190845, 855.7151230453297]
        g_load: [1546.3853478395517, 815.0901550677731, 1065.7170328471543, 1770.9962069714495, 619.7094147988141, 962.4411375609094, 1330.7301667610723, 1747.6980374770135, 968.807263788938, 2125.9366639677733]
        k_s: [337193.8822817226, 338082.53951341385, 337747.1633081474, 579618.0537379644, 339329.8206929857, 337959.6508633342, 350705.0369440417, 342308.35680667224, 337940.35696179105, 9386898.045901569]
        k_d: [451.3389937146783, 321.05899338420255, 147.26981131918768, 715.9323793692358, 370.6745896041418, 131.55232410046725, 227.17902144606518, 16.005337134740806, 146.35575524380695, 32268.965633954722]
        J_motor: [0.034804925099875005, 0.03527041066238066, 0.03611927798496604, 0.03819344921069238, 0.03210776809630458, 0.03479051404075339, 0.03560442967556585, 0.0385693757992253, 0.034404247099866926, 0.030877013198240086]
        b_motor: [0.030797973913362652, 0.031532099016571176, 0.03568381136758885, 0.020704100079838084, 0.027555845756750554, 0.028033296526842336, 0.024717485910496804, 0.019389117069749016, 0.030239929611590142, 0.020935849513030767]
        tau_c_motor: [1.794344191200617, 1.7184895019202804, 1.7536659095803018, 2.615446535173031, 2.139136831536687, 1.8279650972579453, 2.307611634625606, 2.302070261121565, 1.817742302285519, 2.7464742873742667]
        q_load_offset: [-0.00521094049011729, -0.004839432856579192, -0.004774806480334131, -0.0032324948388576646, -0.004986537084879378, -0.005138695851154562, -0.005119160565943876, -0.0048093641040305645, -0.004896268735995936, -0.00029378419147148136]
        tau_load_bias: [-2037.9749916487615, -1760.481564827056, -1766.48490124555, -2083.8108217694553, -1773.3683944034385, -1871.5983490745823, -1966.6588238456861, -1937.467467939857, -1811.7271538216714, -2140.5870657710125]
      intervals_95:
        J_load: [0.007362319365639022, 79121.85216571143]
        g_load: [15.737636977381625, 38790.59666963892]
        k_s: [245.84438518753703, 465037706.39674205]
        k_d: [0.0006615888328672441, 68635769.47285455]
        J_motor: [0.021018283699185052, 0.05501437728348138]
        b_motor: [0.005078925590137875, 0.20049521484063756]
        tau_c_motor: [0.2979068350072655, 9.738037028957988]
        q_load_offset: [-0.015359171527324833, 0.005620844896142943]
        tau_load_bias: [-3167.870883891952, -341.2393005266222]
      in_p: []
      widened:
        J_load: {interval: [0.007362319365639022, 79121.85216571143], sigma_factor: 7.419246829466577}
        g_load: {interval: [15.737636977381625, 38790.59666963892], sigma_factor: 6.681588972890723}
        k_s: {interval: [245.84438518753703, 465037706.39674205], sigma_factor: 6.803952028960898}
        k_d: {interval: [0.0006615888328672441, 68635769.47285455], sigma_factor: 8.626711218211465}
        J_motor: {interval: [0.021018283699185052, 0.05501437728348138], sigma_factor: 10.57432987957337}
        b_motor: {interval: [0.005078925590137875, 0.20049521484063756], sigma_factor: 11.932433499819936}
        tau_c_motor: {interval: [0.2979068350072655, 9.738037028957988], sigma_factor: 6.539500777980417}
        q_load_offset: {interval: [-0.015359171527324833, 0.005620844896142943], sigma_factor: 2.079189585568802}
        tau_load_bias: {interval: [-3167.870883891952, -341.2393005266222], sigma_factor: 9.75231846938017}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 69.6709, rmse: 0.007647043295472513, white: false, lags_outside: 20}, q_motor: {fit_percent: 68.8253, rmse: 2.0567832263475205, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 104488
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 262}
        - {stage: 'full segments', termination: converged, iterations: 90}
        - {stage: 're-solve 1', termination: converged, iterations: 25}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.00736, 7.91e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [15.7, 3.88e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [246, 4.65e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.000662, 6.86e+07] spans more than a factor 100; the log''s blocks do not determine it'
