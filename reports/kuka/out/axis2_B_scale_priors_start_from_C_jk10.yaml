# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3335.12874317315  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 974.6205838209381  # N m
    k_s: 3914877.9537826353  # N m/rad
    k_d: 111052.9982458309  # N m s/rad
    J_motor: 0.004002364517200241  # kg m^2
    b_motor: 0.03268790472203792  # N m s/rad
    tau_c_motor: 1.852192217457824  # N m
  uncertainty:  # 1-sigma
    J_load: 1305.0815616639688
    g_load: 2239.2514469298508
    k_s: 7137454.349863791
    k_d: 155183.0892906919
    J_motor: 0.006113785233310372
    b_motor: 0.016309685108999487
    tau_c_motor: 0.5944300815163409
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 863, initial_cost: 4176199726.1059275, final_cost: 5277.880516873002, measurement_residuals: 5002, residual_rms_sigma: 122.2903, loss: none, rk4_substeps: 1, step_stiffness: 27.38761741426276}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 194, bandwidth_s: 0.776, score_rho: 0.9785, sigma_over_white: {J_load: 54.308, g_load: 53.071, k_s: 72.984, k_d: 27.049, J_motor: 34.425, b_motor: 38.515, tau_c_motor: 27.511, q_load_offset: 47.937, tau_load_bias: 47.516}}
    noise_sigma: {q_load: 0.00024719446107496527, q_motor: 0.033801659232989764, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.9211, -0.0538, -0.1295, -0.0819, -0.2828, 0.3962, 0, 0.1163, 0.7451]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9211, 0, 1, 0.143, 0.1384, 0.1906, -0.2171, 0.2789, 0, 0.2863, 0.8869]
      - [-0.0538, 0, 0.143, 1, 0.3948, 0.2997, 0.2001, -0.0423, 0, 0.9624, 0.1926]
      - [-0.1295, 0, 0.1384, 0.3948, 1, 0.8921, 0.3935, -0.49, 0, 0.3427, 0.2086]
      - [-0.0819, 0, 0.1906, 0.2997, 0.8921, 1, 0.3003, -0.379, 0, 0.275, 0.2213]
      - [-0.2828, 0, -0.2171, 0.2001, 0.3935, 0.3003, 1, -0.7619, 0, 0.167, -0.1668]
      - [0.3962, 0, 0.2789, -0.0423, -0.49, -0.379, -0.7619, 1, 0, 0.0499, 0.1667]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1163, 0, 0.2863, 0.9624, 0.3427, 0.275, 0.167, 0.0499, 0, 1, 0.2623]
      - [0.7451, 0, 0.8869, 0.1926, 0.2086, 0.2213, -0.1668, 0.1667, 0, 0.2623, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00054467564090185, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0006420244469349957, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1870.4048622538487, sigma: 203.91557924769538, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 7137454.349863791, posterior_sigma_log: 1.8231613945889262, posterior_over_prior_sigma: 1.1327938657985213}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 155183.0892906919, posterior_sigma_log: 1.3973786547137885, posterior_over_prior_sigma: 0.7181105743202881}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0006420244469349957, posterior_over_prior_sigma: 0.06420244469349956}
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
        J_load: [2500.309562562172, 3077.9777970273876, 3280.6156644474213, 3744.8649527168823, 3137.6563513829874, 3298.970359748392, 3773.577885121742, 3205.4344638000575, 3474.9510303869474, 3496.357561151448]
        g_load: [1.8278431283402953e-21, 778.4031726665419, 1344.2621155566492, 1393.0629358140616, 179.9935417134209, 1962.465717660477, 2038.220283879339, 1181.5480704402355, 1230.7284519660452, 1162.7715384165183]
        k_s: [9981792.427924996, 10117993.67651844, 3655095.368118666, 4780471.773528174, 5010453.846280532, 5592290.191444686, 7712603.788350798, 5266851.959442407, 5745172.755259456, 3020462.81241918]
        k_d: [130467.49414638836, 91797.72545182105, 96543.59661548157, 114513.49983760927, 161331.3060132983, 278163.55882134987, 171916.74629220137, 198376.97313297333, 92585.05960433243, 117063.41413623841]
        J_motor: [0.0077346655851635, 0.00473377629096864, 0.0057041190016031435, 0.005654020424094478, 0.005417645527203761, 0.008745496467902554, 0.005966713126057652, 0.006542476188195537, 0.0030657923918290413, 0.0031045629935128167]
        b_motor: [0.03504218466249309, 0.031094750880044132, 0.03037543460153169, 0.038026788022471815, 0.02389169037155478, 0.02651761847865343, 0.028988927084854704, 0.03395432086348058, 0.036799809589931724, 0.0323390306946612]
        tau_c_motor: [1.6594655187148806, 2.0183115974462145, 2.1605340248647313, 2.0018173851740215, 1.9851562627484531, 1.834347621639757, 1.7875806634247309, 1.7304395825606573, 1.5769304247089881, 1.86481363121211]
        q_load_offset: [-0.0002614642001479061, -0.0002392802548640792, -0.0005706685576728622, -0.00044451686894105843, -0.0004460267908252982, -0.00041898470716821457, -0.000292789140294243, -0.00040942789776705636, -0.00037294576898330115, -0.000695919505664186]
        tau_load_bias: [-1990.8675872734564, -1872.0812007129139, -1800.2241359540262, -1937.2130919853669, -1866.2117775173906, -1853.2286937270267, -1840.4542912846089, -1819.4488347606423, -1790.3791030945395, -1846.517042477551]
      intervals_95:
        J_load: [1548.886730164812, 7181.3409702051895]
        g_load: [0, 5363.553419803446]
        k_s: [109852.99913402498, 139516167.1855191]
        k_d: [7178.894384797454, 1717920.303369455]
        J_motor: [0.0002004682064095147, 0.07990754252482421]
        b_motor: [0.012293366679679323, 0.08691672045244005]
        tau_c_motor: [0.9874205270632027, 3.4743211391550757]
        q_load_offset: [-0.0018030435568944419, 0.0007136922750907419]
        tau_load_bias: [-2270.0793975793317, -1470.7303269283657]
      in_p: ['g_load']
      widened:
        J_load: {interval: [1548.886730164812, 7181.3409702051895], sigma_factor: 4.0835592427170475}
        g_load: {interval: [0, 5363.553419803446], sigma_factor: 3.903732938898523}
        k_s: {interval: [109852.99913402498, 139516167.1855191], sigma_factor: 7.991082539230673}
        k_d: {interval: [7178.894384797454, 1717920.303369455], sigma_factor: 4.5295880339096275}
        J_motor: {interval: [0.0002004682064095147, 0.07990754252482421], sigma_factor: 7.035667612272712}
        b_motor: {interval: [0.012293366679679323, 0.08691672045244005], sigma_factor: 6.990876603704228}
        tau_c_motor: {interval: [0.9874205270632027, 3.4743211391550757], sigma_factor: 3.199466609142548}
        q_load_offset: {interval: [-0.0018030435568944419, 0.0007136922750907419], sigma_factor: 5.082124167591051}
        tau_load_bias: {interval: [-2270.0793975793317, -1470.7303269283657], sigma_factor: 3.262312009116342}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 73.9983, rmse: 0.0040895244994505475, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.9613, rmse: 1.0831272635766556, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 88294
      non_finite_evaluations: 0
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 40}
        - {stage: 'full segments', termination: converged, iterations: 637}
        - {stage: 're-solve 1', termination: converged, iterations: 186}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0, 5.36e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [1.1e+05, 1.4e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [7.18e+03, 1.72e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [0.0002, 0.0799] spans more than a factor 100; the log''s blocks do not determine it'
