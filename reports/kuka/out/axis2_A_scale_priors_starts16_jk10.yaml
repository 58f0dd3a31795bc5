# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3112.0085701899375  # kg m^2
    b_load: 1.0652878712628127e-21  # N m s/rad
    g_load: 2860.6953359612544  # N m
    k_s: 4315432.469689877  # N m/rad
    k_d: 98702.41068516027  # N m s/rad
    J_motor: 0.002082746595391388  # kg m^2
    b_motor: 0.051888119430338796  # N m s/rad
    tau_c_motor: 2.9074785225136106e-45  # N m
  uncertainty:  # 1-sigma
    J_load: 789.4892292171774
    b_load: 789.7305755689828
    g_load: 1811.6167697096407
    k_s: 1528927.8442326644
    k_d: 68531.32970937599
    J_motor: 0.001608455545353581
    b_motor: 0.011924835232117507
    tau_c_motor: 0.5301549012385555
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [623293.2430499329, 23741.800890312777, 606687.8214866414, -626408556.1836804, -24697496.440512788, -0.5619651849751168, 0.8965636148568629, -82.93625305456146]
    - [23741.800890312777, 623674.3819885168, 333078.23307430284, 446101132.5725768, -32809039.779264744, -0.7769917074398128, -7.5392076373145605, -40.655787387020155]
    - [606687.8214866414, 333078.23307430284, 3281955.320293194, 207923012.7695075, -35985729.09556102, -0.8375860518314953, -3.570217922720882, -12.626337501572763]
    - [-626408556.1836804, 446101132.5725768, 207923012.7695075, 2337620352869.9424, -34722174725.29337, -862.2701916330259, -4807.640363067892, -124304.48169955236]
    - [-24697496.440512788, -32809039.779264744, -35985729.09556102, -34722174725.29337, 4696543151.735201, 110.194473524995, 303.0529495864728, 14003.827621399427]
    - [-0.5619651849751168, -0.7769917074398128, -0.8375860518314953, -862.2701916330259, 110.194473524995, 2.587129241378686e-06, 7.206632268638363e-06, 0.0003292693257530286]
    - [0.8965636148568629, -7.5392076373145605, -3.570217922720882, -4807.640363067892, 303.0529495864728, 7.206632268638363e-06, 0.00014220169531315103, -0.002811980248477047]
    - [-82.93625305456146, -40.655787387020155, -12.626337501572763, -124304.48169955236, 14003.827621399427, 0.0003292693257530286, -0.002811980248477047, 0.2810642193072625]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 633, initial_cost: 6788824003.787547, final_cost: 3819.4719794336074, measurement_residuals: 5002, residual_rms_sigma: 162.0791, loss: none, rk4_substeps: 1, step_stiffness: 0.9340704484033199}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 119, bandwidth_s: 0.476, score_rho: 0.9519, sigma_over_white: {J_load: 25.873, b_load: 2.91, g_load: 30.51, k_s: 5.888, k_d: 5.702, J_motor: 5.699, b_motor: 3.078, tau_c_motor: 9.418, q_load_offset: 4.519, tau_load_bias: 36.218}}
    noise_sigma: {q_load: 0.0007172652845633499, q_motor: 0.047187134658838045, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0381, 0.4242, -0.5189, -0.4565, -0.4425, 0.0952, -0.1982, 0, -0.6177, -0.1731]
      - [0.0381, 1, 0.2328, 0.3695, -0.6062, -0.6117, -0.8006, -0.0971, 0, 0.2926, -0.2618]
      - [0.4242, 0.2328, 1, 0.0751, -0.2899, -0.2874, -0.1653, -0.0131, 0, -0.0961, -0.8385]
      - [-0.5189, 0.3695, 0.0751, 1, -0.3314, -0.3506, -0.2637, -0.1534, 0, 0.9465, -0.2873]
      - [-0.4565, -0.6062, -0.2899, -0.3314, 1, 0.9997, 0.3708, 0.3854, 0, -0.2144, 0.3384]
      - [-0.4425, -0.6117, -0.2874, -0.3506, 0.9997, 1, 0.3757, 0.3861, 0, -0.233, 0.3392]
      - [0.0952, -0.8006, -0.1653, -0.2637, 0.3708, 0.3757, 1, -0.4448, 0, -0.2058, 0.2203]
      - [-0.1982, -0.0971, -0.0131, -0.1534, 0.3854, 0.3861, -0.4448, 1, 0, -0.1245, 0.0589]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.6177, 0.2926, -0.0961, 0.9465, -0.2144, -0.233, -0.2058, -0.1245, 0, 1, -0.2065]
      - [-0.1731, -0.2618, -0.8385, -0.2873, 0.3384, 0.3392, 0.2203, 0.0589, 0, -0.2065, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0005012171041073137, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00012720988611669275, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2235.96908340282, sigma: 461.51980288544667, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1528927.8442326644, posterior_sigma_log: 0.35429307606394755, posterior_over_prior_sigma: 0.22013466523111644}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 68531.32970937599, posterior_sigma_log: 0.6943227549727876, posterior_over_prior_sigma: 0.35681131285011414}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00012720988611669275, posterior_over_prior_sigma: 0.012720988611669275}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 14
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 184.04848442035788, degrees_of_freedom: 3.5214763222845886, threshold: 8.700978027577532}
      records:
        - {start: 1, outcome: plant, objective: 376199781.61755186, statistic: 122.40565652545162, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 343054013.9467708, statistic: 141.30443380658352, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 480742101.5492804, statistic: 171.9354942302583, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 515137286.426395, statistic: 219.2116850788363, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 493182803.9552916, statistic: 171.58800307065184, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 78032234.11843093, statistic: 54.34663350596613, in_set: false, same_as_best: false}
        - {start: 7, outcome: plant, objective: 328996205.0801902, statistic: 138.29533624155238, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 263112138.08895114, statistic: 85.27598038936135, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 464768801.1347745, statistic: 164.99991935234428, in_set: false, same_as_best: false}
        - {start: 10, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 432376156.535564, statistic: 148.4792049666535, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 292521885.1443936, statistic: 95.27933236087009, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 68982692.04603675, statistic: 0, in_set: true, same_as_best: true}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
      widened: {}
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
        J_load: [2791.0794211822235, 3085.1835922584055, 3120.969395797906, 3167.638694711865, 3653.215161818889, 3220.203096450366, 3169.7549763817915, 3036.465973115868, 2769.382468911124, 3099.9571253593626]
        b_load: [1.0650326669664994e-21, 1.0649327094780925e-21, 1.0650961299741491e-21, 1.0650281037352187e-21, 1.0648350403777396e-21, 1.0649592794142028e-21, 1.065010702871425e-21, 1.0647879825560058e-21, 1.0649941732395447e-21, 1.0649741243591886e-21]
        g_load: [3406.468293431719, 3059.156560226941, 3087.7831039009716, 2537.840869838906, 3857.224657207486, 2985.342777028074, 2697.245415365047, 2602.6824450847453, 1884.1776355262743, 2971.1927835906795]
        k_s: [5838113.674602433, 4363579.27893163, 4442613.874776384, 4127081.6910264785, 4216996.241091723, 4035939.416886367, 4058321.213969557, 4482371.41403584, 4371788.348301447, 4299801.165825664]
        k_d: [142366.25609631502, 115936.03292834779, 117129.79054287705, 109493.02262184139, 114049.04054427311, 111592.12895507188, 108044.84788028474, 119687.68426809249, 110481.07299115972, 112845.25525565658]
        J_motor: [0.003092131937751601, 0.0024885123538065414, 0.0025248105164036323, 0.002342668092007794, 0.0024223913681045445, 0.0023897783475710544, 0.002310955680945046, 0.0025637357297110894, 0.0023786885868000685, 0.0024185323830961097]
        b_motor: [0.05178247092860701, 0.052590455542411325, 0.06073217923204332, 0.05157272940402042, 0.04906815796244354, 0.052552811007511815, 0.05136784850628421, 0.04581329852773647, 0.051211499633007494, 0.05192613973577154]
        tau_c_motor: [2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45, 2.9074785225136106e-45]
        q_load_offset: [-0.00040370293699386887, -0.0005048579932240291, -0.00047427368398004376, -0.00048504152276452917, -0.0005168581823047731, -0.0005307026258330424, -0.0004920803532793775, -0.00047379956459198103, -0.0004738580289335359, -0.00048418003917950644]
        tau_load_bias: [-2504.1130036154696, -2299.16379444408, -2176.8111249089043, -2237.123703833156, -2347.611399081143, -2263.3330628858034, -2246.9019887893764, -2091.638704055416, -1985.1798005544129, -2270.7771948127274]
      intervals_95:
        J_load: [1892.7552706256627, 5116.666423406297]
        b_load: [1.0630187594215577e-21, 1.0675618267331219e-21]
        g_load: [826.8259345015672, 9897.582385491758]
        k_s: [2154983.6039550467, 8641809.323409658]
        k_d: [29762.53735377164, 327329.81597845757]
        J_motor: [0.0005601724024735119, 0.007743747034770309]
        b_motor: [0.0330706486284933, 0.08141288573630759]
        tau_c_motor: [2.9074785225136106e-45, 2.9074785225136106e-45]
        q_load_offset: [-0.0007505484808960315, -0.00025188572731859584]
        tau_load_bias: [-3140.547897058296, -1331.3902697473445]
      in_p: []
      widened:
        J_load: {interval: [1892.7552706256627, 5116.666423406297], sigma_factor: 3.801652788588313}
        g_load: {interval: [826.8259345015672, 9897.582385491758], sigma_factor: 3.6954196956039014}
        k_s: {interval: [2154983.6039550467, 8641809.323409658], sigma_factor: 1.2846867571173475}
        b_motor: {interval: [0.0330706486284933, 0.08141288573630759], sigma_factor: 1.1639656719972094}
        q_load_offset: {interval: [-0.0007505484808960315, -0.00025188572731859584], sigma_factor: 1.1059526521434027}
        tau_load_bias: {interval: [-3140.547897058296, -1331.3902697473445], sigma_factor: 2.9819666177845496}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 62.1562, rmse: 0.009541761563466668, white: false, lags_outside: 20}, q_motor: {fit_percent: 61.4037, rmse: 2.546426265364821, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 160019
      non_finite_evaluations: 3
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 344}
        - {stage: 'full segments', termination: converged, iterations: 201}
        - {stage: 're-solve 1', termination: converged, iterations: 88}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
