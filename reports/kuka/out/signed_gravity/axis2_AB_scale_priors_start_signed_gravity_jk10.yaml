# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 27.004888131630295  # kg m^2
    b_load: 4.670227259591727e-52  # N m s/rad
    g_load: 863.7627061262849  # N m
    k_s: 342744.50840347365  # N m/rad
    k_d: 244.4259123892999  # N m s/rad
    J_motor: 0.03959241105843995  # kg m^2
    b_motor: 0.02930925897941575  # N m s/rad
    tau_c_motor: 2.0669119587211826  # N m
  uncertainty:  # 1-sigma
    J_load: 139.69407669969536
    g_load: 2224.2760939423
    k_s: 760484.4568001822
    k_d: 1725.8072853295207
    J_motor: 0.03613543372467068
    b_motor: 0.024338725343929227
    tau_c_motor: 1.3629474180307992
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030882505650236345, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.2366444053350395e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030882505650236345, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 10.116254187753738, b_load: 0, g_load: -5.766339139499974, k_s: 229321.66441791452, k_d: 17.097718428182453, J_motor: 0.031151646781407652, b_motor: 0.03252861095468324, tau_c_motor: 1.7002611805885908, tau_sensor_offset: 0, q_load_offset: -0.008106639114819666, tau_load_bias: -1842.2319137235077}, sigma: {J_load: 1.4162706307024038, b_load: 0, g_load: 7.004115921798635, k_s: 14709.805630927247, k_d: 229.12720040435806, J_motor: 0.00016247950214432635, b_motor: 0.00041725002409967487, tau_c_motor: 0.024026854234555996, tau_sensor_offset: 0, q_load_offset: 1.9665909566190224e-05, tau_load_bias: 4.6080784522610685}}
    output_error: {status: converged, segments: 100, segment_duration_s: 0.2, decimation: 1, residuals: 10399, iterations: 283, initial_cost: 799448350.6148472, final_cost: 13412.242052001182, measurement_residuals: 10004, residual_rms_sigma: 175.152, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac_and_logs, kernel: bartlett, bandwidth_samples: 420, bandwidth_s: 1.68, score_rho: 0.9576, sigma_over_white: {J_load: 17.348, g_load: 5.476, k_s: 19.006, k_d: 3.835, J_motor: 5.652, b_motor: 4.072, tau_c_motor: 5.957, q_load_offset: 19.21, tau_load_bias: 6.589}, logs: 2, logs_t_quantile: 12.7062, cluster_correction: cr2, interval: 'the wider of 1.96 sigma_hac and logs_t_quantiles sigma_logs; sigma and the covariance: the HAC ones scaled to that half-width / 1.96 (normal tails, not Student-t ones; the between-log scatter has rank <= logs - 1)', sigma_logs_over_hac: {J_load: 0.617, g_load: 3.633, k_s: 0.652, k_d: 0.511, J_motor: 7.713, b_motor: 3.315, tau_c_motor: 2.165, q_load_offset: 0.585, tau_load_bias: 3.717}, logs_degrees_of_freedom: {J_load: 1, g_load: 1, k_s: 1, k_d: 1, J_motor: 1, b_motor: 1, tau_c_motor: 1, q_load_offset: 1, tau_load_bias: 1}, logs_t_quantiles: {J_load: 12.7062, g_load: 12.7062, k_s: 12.7062, k_d: 12.7062, J_motor: 12.7062, b_motor: 12.7062, tau_c_motor: 12.7062, q_load_offset: 12.7062, tau_load_bias: 12.7062}, logs_information_share: [0.57, 0.43]}
    noise_sigma: {q_load: 0.0005810001705433563, q_motor: 0.062249094682450795, tau_load: 1}
    data_noise_sigma: {q_load: 1.1660661780561654e-05, q_motor: 0.00026706114071670204}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.4324, 0.9996, 0.8344, -0.2573, 0.1425, -0.0898, 0, 0.9985, 0.378]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.4324, 0, 1, 0.434, 0.4447, -0.3105, 0.0458, -0.1114, 0, 0.4676, 0.0278]
      - [0.9996, 0, 0.434, 1, 0.839, -0.2566, 0.1461, -0.0991, 0, 0.9988, 0.3643]
      - [0.8344, 0, 0.4447, 0.839, 1, -0.1389, -0.0443, 0.0266, 0, 0.8353, 0.1963]
      - [-0.2573, 0, -0.3105, -0.2566, -0.1389, 1, -0.0093, 0.0677, 0, -0.2826, 0.2146]
      - [0.1425, 0, 0.0458, 0.1461, -0.0443, -0.0093, 1, -0.7242, 0, 0.139, -0.1105]
      - [-0.0898, 0, -0.1114, -0.0991, 0.0266, 0.0677, -0.7242, 1, 0, -0.0967, 0.3308]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9985, 0, 0.4676, 0.9988, 0.8353, -0.2826, 0.139, -0.0967, 0, 1, 0.3704]
      - [0.378, 0, 0.0278, 0.3643, 0.1963, 0.2146, -0.1105, 0.3308, 0, 0.3704, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005377527310638921, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.010420051520848198, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1875.3422120721248, sigma: 478.24336541866495, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 760484.4568001822, posterior_sigma_log: 2.218808582353569, posterior_over_prior_sigma: 1.37862328531696}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 1725.8072853295207, posterior_sigma_log: 7.060656001892337, posterior_over_prior_sigma: 3.628459415415503}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.010420051520848198, posterior_over_prior_sigma: 1.0420051520848197}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.79 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'}
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.54 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.09 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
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
        J_load: [127.50451726346624, 25.603603648312966, 62.20951313103351, 77.71589332946019, 55.14183990739232, 46.39003778564325, 26.722976154276225, 104.123658003813, 113.97090843242965, 1049.6731428692387]
        g_load: [1142.4412661333672, 774.1731456639827, 981.2975598615184, 915.3195917325811, 1147.7016772248896, 1080.8380221931586, 853.366083667473, 1611.8800586890443, 1024.4433120675003, 1180.261971678868]
        k_s: [366245.52609479957, 342741.0010210845, 351904.9045716911, 424310.56889833714, 671280.5884959014, 471049.67909488326, 342742.44737384457, 402716.54246789723, 600021.0452196897, 2029465.171726897]
        k_d: [450.1558773014716, 252.91628299685186, 11866.538276843134, 935.7869030392052, 329.2857175111113, 531.0813035197583, 253.5119538466573, 1932.632416693997, 1416.4820054184413, 13813.761281062323]
        J_motor: [0.03869064444150389, 0.039722625891080214, 0.03938757130417134, 0.04157098175516721, 0.04016152067908486, 0.03898853624858329, 0.039398782506106525, 0.037214023919993934, 0.03857047861043628, 0.02618184314141245]
        b_motor: [0.02928218763877521, 0.030076844065088915, 0.027235790289192117, 0.025108699189902564, 0.02894893910887248, 0.02707376890007698, 0.028659485959770484, 0.026136434165136675, 0.02658380217067917, 0.030222069504185465]
        tau_c_motor: [2.1099508406760514, 2.0671625227673744, 2.0982288393493205, 2.144813044423537, 1.994694910302771, 2.1787050810737565, 2.066951804053607, 2.216816450032496, 2.218962554553465, 1.9132968389745713]
        q_load_offset: [-0.005024991851048045, -0.005464001280033291, -0.005352944620732889, -0.004420911017343797, -0.00275428914201874, -0.003948701769160894, -0.0053813927241574775, -0.004678068723825614, -0.003074977426449869, -0.0009687911000011173]
        tau_load_bias: [-1893.7513205359066, -1875.243011974053, -1906.3585200382859, -1883.355731590165, -1875.6242268168628, -1900.9868755711013, -1875.2388922486143, -2025.1748516286282, -1872.870942414948, -1886.5704050625884]
      intervals_95:
        J_load: [0.0010670027423333543, 683469.642643177]
        g_load: [-1189.8389521472443, 2917.364364399814]
        k_s: [4428.763718251807, 26525189.76268844]
        k_d: [0.0002387786663031518, 250206718.93481046]
        J_motor: [0.01597039208992025, 0.09815407189719817]
        b_motor: [0.017286579428251913, 0.04969361726464651]
        tau_c_motor: [1.5038074731393325, 2.8408723333354593]
        q_load_offset: [-0.01810977750282567, 0.007354722881547827]
        tau_load_bias: [-2211.9735768510773, -1538.7108472931723]
      in_p: []
      widened:
        J_load: {interval: [0.0010670027423333543, 683469.642643177], sigma_factor: 2.5286155669488837}
        k_s: {interval: [4428.763718251807, 26525189.76268844], sigma_factor: 1.0301807885875707}
        k_d: {interval: [0.0002387786663031518, 250206718.93481046], sigma_factor: 2.924375458098983}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 69.7397, rmse: 0.0076284542572666, white: false, lags_outside: 20}, q_motor: {fit_percent: 68.6049, rmse: 2.0713216814749145, white: false, lags_outside: 20}}}
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 70.7182, rmse: 0.004605499832018272, white: false, lags_outside: 20}, q_motor: {fit_percent: 71.3428, rmse: 1.1920489523925546, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 128848
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 143}
        - {stage: 'full segments', termination: converged, iterations: 84}
        - {stage: 're-solve 1', termination: converged, iterations: 56}
      equation_error_condition_number: 7.6261654182855105
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 1.79 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'
      - 'k_d is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 1.54 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.0001 rad, 1.16e+05 times the load encoder''s smallest step (8.7e-10 rad)'
      - 'q_load_offset is not identifiable from these logs: the data''s information on it is 0 of its prior''s (posterior variance 1.09 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.00107, 6.83e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on the sign of g_load: its jackknife interval [-1.19e+03, 2.92e+03] holds 0; the log''s blocks do not determine whether the link''s gravity pulls it towards q = 0 or away'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [4.43e+03, 2.65e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.000239, 2.5e+08] spans more than a factor 100; the log''s blocks do not determine it'
