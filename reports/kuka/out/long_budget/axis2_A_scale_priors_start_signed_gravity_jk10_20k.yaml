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
    J_load: 250.79561196454145
    b_load: 1252.513682488138
    g_load: 1053.2897424228604
    k_s: 1526478.5881256151
    k_d: 7884.8537042407115
    J_motor: 0.008010142815753461
    b_motor: 0.011418945524241003
    tau_c_motor: 0.5493260077946353
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [62898.438980668834, -7425.225005123599, 87808.88781968388, 376139472.43464553, 1373773.4335470062, -1.1689200061105611, 0.6046315926612704, -45.08655765779196]
    - [-7425.225005123599, 1568790.5248199964, -50138.257811111835, 9902090.639320703, -1602846.9570428354, 0.693819256835295, -11.795865717079767, -89.37214975732896]
    - [87808.88781968388, -50138.257811111835, 1109419.281493216, 453713177.4602675, -891661.6739928757, 0.9718978826080821, 4.783298713451337, -452.0015218275671]
    - [376139472.43464553, 9902090.639320703, 453713177.4602675, 2330136880005.9717, 9250701671.029026, -6423.567803251963, 2566.9589145203854, -252374.5653789494]
    - [1373773.4335470062, -1602846.9570428354, -891661.6739928757, 9250701671.029026, 62170917.93727847, -16.792019366601025, 1.067540473085697, 567.6660849110413]
    - [-1.1689200061105611, 0.693819256835295, 0.9718978826080821, -6423.567803251963, -16.792019366601025, 6.41623879287668e-05, -1.6012849408746233e-05, 0.00035143638380393243]
    - [0.6046315926612704, -11.795865717079767, 4.783298713451337, 2566.9589145203854, 1.067540473085697, -1.6012849408746233e-05, 0.00013039231688558367, -0.0018653078256759296]
    - [-45.08655765779196, -89.37214975732896, -452.0015218275671, -252374.5653789494, 567.6660849110413, 0.00035143638380393243, -0.0018653078256759296, 0.30175906283959164]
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9573, sigma_over_white: {J_load: 95.878, b_load: 48.274, g_load: 32.79, k_s: 136.561, k_d: 40.58, J_motor: 47.424, b_motor: 21.103, tau_c_motor: 19.872, q_load_offset: 37.603, tau_load_bias: 37.175}}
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
    sensor_offsets_sigma: {q_load: 0.0049892035844434825, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2015.7252811478022, sigma: 274.3319483693617, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1526478.5881256151, posterior_sigma_log: 3.985611832021423, posterior_over_prior_sigma: 2.4763998668290457}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 7884.8537042407115, posterior_sigma_log: 7.877677847153923, posterior_over_prior_sigma: 4.048325587375308}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0049892035844434825, posterior_over_prior_sigma: 0.49892035844434823}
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
        J_load: [159.12593420338897, 63.869333842296626, 43.767277692578226, 50.33255717576657, 628.3683203891018, 558.8251842670345, 133.30807011711914, 215.22670662484734, 44.62208571705015, 295.9091794257255]
        b_load: [21.658972846701527, 14.993292169002038, 374.04060080335506, 5.470720314197947, 0, 266.68427027963145, 0.004199381843194716, 1108.8789300691521, 28.1496627619216, 119.96692829363492]
        g_load: [1932.8326045642686, 1544.2001632720537, 1680.9861224745848, 1781.5348985222, 1807.9103354670904, 1869.422379930779, 1516.5447394386467, 1796.0921294665218, 1704.6048225175678, 2326.3818967337056]
        k_s: [395841.72283887875, 383020.3335838302, 383089.8190810382, 391282.15819647664, 385731.1292439675, 531995.285881507, 388050.4498282119, 384148.3207771218, 383309.1230741179, 14370994.971751174]
        k_d: [4990.7084945534025, 1220.1811069425232, 4646.53796437395, 24045.15082994984, 4732.9179247221455, 11171.489277855033, 2672.314760383639, 1371.852722155884, 4635.758887155549, 149027.5163560374]
        J_motor: [0.03427122403196517, 0.035329819239778994, 0.03626445497870793, 0.03715438325035901, 0.031131633428684635, 0.03282447058935435, 0.03587878617587497, 0.035818011467305365, 0.036291035978906275, 0.034580920879698]
        b_motor: [0.025719952976110558, 0.022108742246336605, 0.02148820654338798, 0.021575035037352634, 0.021885603172082244, 0.01566277511764158, 0.022047319662725454, 0.016861933806044255, 0.02119804817822085, 0.017862012942217318]
        tau_c_motor: [2.1852531196453735, 2.6031237997810055, 2.5847042768773787, 2.5508864570438954, 2.609215909502784, 2.7035638199472767, 2.5421504053656028, 2.5935035121440198, 2.549402152542762, 2.814887999434559]
        q_load_offset: [-0.0045371722576406995, -0.004549768201650412, -0.004574274634063716, -0.004842276795970683, -0.004671475479254186, -0.003426658354346113, -0.004715634741800517, -0.004387106387881843, -0.00449712655444481, -0.00022262968210382198]
        tau_load_bias: [-2147.2679448230824, -2006.7308536653004, -1996.4257795250778, -2133.3415320287913, -2032.8062594220046, -2041.1051882056233, -2040.1228673142843, -2010.59447166499, -2024.9181112725876, -2187.6007429457836]
      intervals_95:
        J_load: [0.0047717835234744295, 584040.7140898114]
        b_load: [0, 2497.8157947377154]
        g_load: [-482.0624230231124, 3646.833367274501]
        k_s: [155.08665718503366, 945838525.7307359]
        k_d: [0.0001971426842486002, 5081713551.642035]
        J_motor: [0.02354039958822757, 0.05592912303500317]
        b_motor: [0.007667842930804549, 0.06087654382163131]
        tau_c_motor: [1.6952033958575852, 3.911850395199504]
        q_load_offset: [-0.014386366462679599, 0.005171311588338856]
        tau_load_bias: [-2553.4158999517513, -1478.0346623438534]
      in_p: ['b_load']
      widened:
        J_load: {interval: [0.0047717835234744295, 584040.7140898114], sigma_factor: 11.774849078650227}
        b_load: {interval: [0, 205952.38171874118], sigma_factor: 6.752454596121466}
        g_load: {interval: [-482.0624230231124, 3646.833367274501], sigma_factor: 7.7519616341305575}
        k_s: {interval: [155.08665718503366, 945838525.7307359], sigma_factor: 10.161546078115602}
        k_d: {interval: [0.0001971426842486002, 5081713551.642035], sigma_factor: 10.044485329418526}
        J_motor: {interval: [0.02354039958822757, 0.05592912303500317], sigma_factor: 11.963787784830574}
        b_motor: {interval: [0.007667842930804549, 0.06087654382163131], sigma_factor: 4.41208915718431}
        tau_c_motor: {interval: [1.6952033958575852, 3.911850395199504], sigma_factor: 4.467389151367251}
        q_load_offset: {interval: [-0.014386366462679599, 0.005171311588338856], sigma_factor: 2.658535315141421}
        tau_load_bias: {interval: [-2553.4158999517513, -1478.0346623438534], sigma_factor: 5.657242019228824}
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
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.00477, 5.84e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 2.5e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on the sign of g_load: its jackknife interval [-482, 3.65e+03] holds 0; the log''s blocks do not determine whether the link''s gravity pulls it towards q = 0 or away'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [155, 9.46e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.000197, 5.08e+09] spans more than a factor 100; the log''s blocks do not determine it'
