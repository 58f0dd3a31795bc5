# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 73.01632256026676  # kg m^2
    b_load: 87.62757957053907  # N m s/rad
    g_load: 1450.755283579074  # N m
    k_s: 342897.57150149357  # N m/rad
    k_d: 207.51244477464863  # N m s/rad
    J_motor: 0.036255125491074715  # kg m^2
    b_motor: 0.023548428232583463  # N m s/rad
    tau_c_motor: 2.299118113562059  # N m
  uncertainty:  # 1-sigma
    J_load: 290.90041174107705
    b_load: 190.01480978846263
    g_load: 770.9572409188551
    k_s: 141646.1644246416
    k_d: 3372.933246407587
    J_motor: 0.010854019351370786
    b_motor: 0.007258336371135743
    tau_c_motor: 0.5400691849444074
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [84623.04955112813, -489.5165032688677, 116305.09429569634, 41046263.62422684, 611613.3769766438, -1.6885744268942284, 0.1624185797988919, -12.946570292230078]
    - [-489.5165032688677, 36105.62793894563, -8467.553962699338, 45598.51067350556, -333226.7659428834, 0.12884505158543205, -1.102711747943698, -12.301893695391325]
    - [116305.09429569634, -8467.553962699338, 594375.0673252136, 55295817.87463049, 206988.05594645298, -0.10654407289495312, 2.2532474919063774, -269.0436565732642]
    - [41046263.62422684, 45598.51067350556, 55295817.87463049, 20063635896.21261, 311713827.7645261, -796.6336265049664, 53.91939359934676, -5676.354173926438]
    - [611613.3769766438, -333226.7659428834, 206988.05594645298, 311713827.7645261, 11376678.684721623, -10.525979522087175, 6.585257086979173, 489.40538290685544]
    - [-1.6885744268942284, 0.12884505158543205, -0.10654407289495312, -796.6336265049664, -10.525979522087175, 0.00011780973607993149, -8.558431668483348e-06, -9.411562846867573e-05]
    - [0.1624185797988919, -1.102711747943698, 2.2532474919063774, 53.91939359934676, 6.585257086979173, -8.558431668483348e-06, 5.268344687655198e-05, -0.001239823197749399]
    - [-12.946570292230078, -12.301893695391325, -269.0436565732642, -5676.354173926438, 489.40538290685544, -9.411562846867573e-05, -0.001239823197749399, 0.2916747245265165]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 284, initial_cost: 352100816.66338253, final_cost: 6371.728065568223, measurement_residuals: 5002, residual_rms_sigma: 167.9225, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9646, sigma_over_white: {J_load: 107.903, b_load: 7.288, g_load: 24.411, k_s: 12.708, k_d: 36.766, J_motor: 62.084, b_motor: 13.72, tau_c_motor: 21.084, q_load_offset: 13.22, tau_load_bias: 6.34}}
    noise_sigma: {q_load: 0.0008512852625489776, q_motor: 0.06798910450007639, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.0089, 0.5186, 0.9961, 0.6233, -0.5348, 0.0769, -0.0824, 0, 0.9981, -0.1624]
      - [-0.0089, 1, -0.0578, 0.0017, -0.5199, 0.0625, -0.7995, -0.1199, 0, -0.007, 0.0736]
      - [0.5186, -0.0578, 1, 0.5064, 0.0796, -0.0127, 0.4027, -0.6462, 0, 0.5062, -0.8303]
      - [0.9961, 0.0017, 0.5064, 1, 0.6524, -0.5182, 0.0524, -0.0742, 0, 0.9951, -0.1678]
      - [0.6233, -0.5199, 0.0796, 0.6524, 1, -0.2875, 0.269, 0.2687, 0, 0.6223, 0.0907]
      - [-0.5348, 0.0625, -0.0127, -0.5182, -0.2875, 1, -0.1086, -0.0161, 0, -0.5423, -0.0049]
      - [0.0769, -0.7995, 0.4027, 0.0524, 0.269, -0.1086, 1, -0.3163, 0, 0.072, -0.3597]
      - [-0.0824, -0.1199, -0.6462, -0.0742, 0.2687, -0.0161, -0.3163, 1, 0, -0.0863, 0.628]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9981, -0.007, 0.5062, 0.9951, 0.6223, -0.5423, 0.072, -0.0863, 0, 1, -0.1452]
      - [-0.1624, 0.0736, -0.8303, -0.1678, 0.0907, -0.0049, -0.3597, 0.628, 0, -0.1452, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005082837985555859, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0021662446696537317, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1974.7618206070053, sigma: 42.98050059050539, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 141646.1644246416, posterior_sigma_log: 0.41308593643400776, posterior_over_prior_sigma: 0.2566647232817202}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 3372.933246407587, posterior_sigma_log: 16.25412514449664, posterior_over_prior_sigma: 8.352967968427308}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0021662446696537317, posterior_over_prior_sigma: 0.21662446696537316}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0.697 of its prior''s (posterior variance 0.589 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 5.72e+06 times the load encoder''s smallest step (1.8e-11 rad)'}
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
        J_load: [90.39740829766838, 834.7690764597972, 104.5236653453799, 75.97706866738433, 73.44334273403365, 72.61562994144955, 75.40410681758293, 548.7162680911365, 78.6213315966313, 419.0196012143042]
        b_load: [53.98525434097859, 3.999416403779819, 191.46994350213242, 56.44871852582147, 102.07017578671014, 70.35676491462777, 83.55717289992457, 3.44357152781949e-20, 52.41099912683605, 59.4665053402802]
        g_load: [1400.278536005074, 1854.7684231672406, 1602.1935507121984, 1304.3772663172797, 1115.0571195849593, 1367.7502711417308, 1379.7936576687857, 1883.5965267656734, 1433.9635224905232, 1596.9548508082428]
        k_s: [343237.0349477766, 348152.79175195, 344723.5665825417, 343560.9287220158, 342749.7850534566, 343293.4615384443, 343163.15494676185, 352414.77852600423, 343657.4558524157, 403224.69684972713]
        k_d: [3689.0335068367403, 8036.348041997159, 31833.378757221806, 15275.05493743074, 23053.540809861617, 9792.460737529284, 2458.6806223077238, 108006.00050365593, 25990.16540405093, 232446.18738586365]
        J_motor: [0.03427456461415293, 0.031071129482372548, 0.03543725887028749, 0.03577503235788131, 0.03093712112225468, 0.03514148640049941, 0.03605095891710105, 0.032925255140009144, 0.03484918989455144, 0.03279129873173098]
        b_motor: [0.024685782136288713, 0.020622101063469202, 0.025633260482713697, 0.023444516938199, 0.02504258843780861, 0.02280281373606474, 0.024364388522567785, 0.01912139747306258, 0.02452291499947067, 0.022745462750317347]
        tau_c_motor: [2.2741017982072673, 2.7734337431914198, 2.4529149775266905, 2.2985947657752064, 2.2989229093510386, 2.3066863685140935, 2.311397911711329, 2.3432835949194932, 2.313707639396307, 2.4857718001850313]
        q_load_offset: [-0.005034120105301897, -0.004857664406718584, -0.004943338037433709, -0.00524028125280342, -0.0052401613615051315, -0.005148705166180135, -0.005213906239656486, -0.0047333003594196045, -0.0049919475472428, -0.004255474901867711]
        tau_load_bias: [-1977.5900481195617, -1962.1048681778366, -1950.7658951558176, -1971.1558208037002, -1974.2113323376996, -1975.8637966257281, -1974.466530899843, -1967.4896217082692, -1977.8701489469945, -1978.32796794056]
      intervals_95:
        J_load: [0.029657275952434746, 179766.4549089255]
        b_load: [0, 460.0566067559258]
        g_load: [511.96722855514014, 4110.987530925369]
        k_s: [240553.03651713076, 488785.11884113605]
        k_d: [3.028680800687245e-12, 1.4217878201816616e+16]
        J_motor: [0.020161969522563147, 0.0651937363015354]
        b_motor: [0.012870371870250988, 0.043085660446757545]
        tau_c_motor: [1.450801577283408, 3.6434645391046288]
        q_load_offset: [-0.007183972196785457, -0.0029817037743262607]
        tau_load_bias: [-2036.733623535011, -1912.7900176789997]
      in_p: ['b_load']
      widened:
        J_load: {interval: [0.029657275952434746, 179766.4549089255], sigma_factor: 9.95866132651996}
        b_load: {interval: [0, 3661.275316613917], sigma_factor: 1.1386919784367642}
        g_load: {interval: [511.96722855514014, 4110.987530925369], sigma_factor: 5.697989313923458}
        k_d: {interval: [3.028680800687245e-12, 1.4217878201816616e+16], sigma_factor: 10.88101814269771}
        J_motor: {interval: [0.020161969522563147, 0.0651937363015354], sigma_factor: 14.414426792015457}
        b_motor: {interval: [0.012870371870250988, 0.043085660446757545], sigma_factor: 3.026506653282047}
        tau_c_motor: {interval: [1.450801577283408, 3.6434645391046288], sigma_factor: 4.559232654285326}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.5546, rmse: 0.006667817167369376, white: false, lags_outside: 20}, q_motor: {fit_percent: 72.7827, rmse: 1.7956914213575519, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 69524
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 159}
        - {stage: 'full segments', termination: converged, iterations: 33}
        - {stage: 're-solve 1', termination: converged, iterations: 92}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0.697 of its prior''s (posterior variance 0.589 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 5.72e+06 times the load encoder''s smallest step (1.8e-11 rad)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.0297, 1.8e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 460] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [3.03e-12, 1.42e+16] spans more than a factor 100; the log''s blocks do not determine it'
