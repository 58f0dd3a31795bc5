# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 48.2748397397307  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 3872.667418237288  # N m
    k_s: 428921.897895218  # N m/rad
    k_d: 1152.7768421491098  # N m s/rad
    J_motor: 0.046634939083776784  # kg m^2
    b_motor: 0.030718261992452547  # N m s/rad
    tau_c_motor: 2.138229943342037  # N m
  uncertainty:  # 1-sigma
    J_load: 390.5407815962043
    g_load: 9681.078859822914
    k_s: 1432733.284066144
    k_d: 13625.435225427476
    J_motor: 0.04333009415421279
    b_motor: 0.022598316115290937
    tau_c_motor: 1.1786013338351446
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1033, initial_cost: 1682540396.78464, final_cost: 6874.469969081068, measurement_residuals: 5002, residual_rms_sigma: 217.0685, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9631, sigma_over_white: {J_load: 122.059, g_load: 112.795, k_s: 108.518, k_d: 46.3, J_motor: 112.842, b_motor: 36.275, tau_c_motor: 42.428, q_load_offset: 51.07, tau_load_bias: 24.71}}
    noise_sigma: {q_load: 0.0008887746437038314, q_motor: 0.06627248727141671, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.5044, 0.9751, 0.9128, 0.2183, -0.0962, 0.1147, 0, 0.9732, 0.6608]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5044, 0, 1, 0.5249, 0.7255, 0.9322, -0.5372, 0.8197, 0, 0.5281, -0.0631]
      - [0.9751, 0, 0.5249, 1, 0.8785, 0.246, -0.1644, 0.1785, 0, 0.9973, 0.6176]
      - [0.9128, 0, 0.7255, 0.8785, 1, 0.527, -0.3229, 0.3797, 0, 0.8718, 0.4581]
      - [0.2183, 0, 0.9322, 0.246, 0.527, 1, -0.6321, 0.866, 0, 0.2368, -0.3597]
      - [-0.0962, 0, -0.5372, -0.1644, -0.3229, -0.6321, 1, -0.7865, 0, -0.1511, 0.0848]
      - [0.1147, 0, 0.8197, 0.1785, 0.3797, 0.866, -0.7865, 1, 0, 0.1871, -0.2341]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9732, 0, 0.5281, 0.9973, 0.8718, 0.2368, -0.1511, 0.1871, 0, 1, 0.6455]
      - [0.6608, 0, -0.0631, 0.6176, 0.4581, -0.3597, 0.0848, -0.2341, 0, 0.6455, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005140971207442471, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.008541680967041257, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2272.8469430978776, sigma: 137.97969413810523, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1432733.284066144, posterior_sigma_log: 3.3403127494697147, posterior_over_prior_sigma: 2.075453003600402}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 13625.435225427476, posterior_sigma_log: 11.819664246573273, posterior_over_prior_sigma: 6.074105863681013}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.008541680967041257, posterior_over_prior_sigma: 0.8541680967041257}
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
        J_load: [1246.7526785489158, 1257.100960323, 42.1705440523996, 63.67020694575772, 36.4318427143446, 50.30892382907852, 129.1997429820914, 2963.645828669051, 275.56111406641, 1601.4675464576887]
        g_load: [3362.7072052485846, 7676.262994796991, 3729.129425099063, 3417.391262964155, 3144.8795321864077, 3391.4522189309164, 5772.587797669966, 10559.283212613815, 3275.759675844697, 7585.122040634546]
        k_s: [963250.9781947761, 774120.0961285684, 429214.19960572047, 429725.35393042414, 429593.72732552286, 475207.09605694626, 738955.0989859226, 4456474.015391754, 487546.1228527177, 2085586.8640194694]
        k_d: [15902.327666946094, 24630.06887420672, 1870.51104753305, 21058.540993712242, 1340.6334135191487, 24099.049871920837, 67942.76339710764, 242056.62445691088, 47591.26290913307, 143596.45738421276]
        J_motor: [0.021689316578639182, 0.05105113881718925, 0.04658231392894776, 0.04744901792990541, 0.047584206846442614, 0.04738042798466047, 0.055910106564436235, 0.036520049674482455, 0.04236391741218532, 0.04007344881116742]
        b_motor: [0.038413983720977984, 0.02576414431420311, 0.031428817971498234, 0.03220461518982402, 0.02493487071200285, 0.024159465731300282, 0.024431936440347867, 0.03575205132339881, 0.02027516212012257, 0.02681221004299323]
        tau_c_motor: [1.4950668377962855, 2.4415712254722686, 2.140920511082458, 2.199634669512629, 2.14200886567034, 2.5680314002624223, 2.395210829842321, 1.9883267012339063, 2.6722309147735492, 2.3040838054976054]
        q_load_offset: [-0.002100676021737593, -0.0028646873122840765, -0.005038878495295952, -0.005043318243860211, -0.005259811805270524, -0.004770417712078751, -0.0028704569840265638, -0.00033092397079602566, -0.004622148219231952, -0.0009338567992005797]
        tau_load_bias: [-2183.3920630315074, -2296.361013656288, -2274.8854709946813, -2287.776348205353, -2277.6636590871467, -2290.7093314159024, -2243.2753004852602, -2328.2640985331514, -2314.3809014114213, -2239.9055432245523]
      intervals_95:
        J_load: [6.272214912845317e-06, 371552981.56700134]
        g_load: [-15102.247147015623, 22847.5819834902]
        k_s: [615.2428920060116, 299026607.0269992]
        k_d: [1.0014837835264513e-07, 13269255774825.732]
        J_motor: [0.007547738231972057, 0.288141622895067]
        b_motor: [0.007264184979865804, 0.12989917278433438]
        tau_c_motor: [0.725871786553617, 6.298670612770503]
        q_load_offset: [-0.021882665902843334, 0.011600723487958393]
        tau_load_bias: [-2543.2871436085643, -2002.4067425871908]
      in_p: []
      widened:
        J_load: {interval: [6.272214912845317e-06, 371552981.56700134], sigma_factor: 12.007280502848353}
        g_load: {interval: [-15102.247147015623, 22847.5819834902], sigma_factor: 10.53919530295602}
        k_s: {interval: [615.2428920060116, 299026607.0269992], sigma_factor: 5.0330434455244095}
        k_d: {interval: [1.0014837835264513e-07, 13269255774825.732], sigma_factor: 11.698911293223627}
        J_motor: {interval: [0.007547738231972057, 0.288141622895067], sigma_factor: 8.438538727350975}
        b_motor: {interval: [0.007264184979865804, 0.12989917278433438], sigma_factor: 12.796999135978691}
        tau_c_motor: {interval: [0.725871786553617, 6.298670612770503], sigma_factor: 10.988727675461924}
        q_load_offset: {interval: [-0.021882665902843334, 0.011600723487958393], sigma_factor: 2.3489921823180797}
        tau_load_bias: {interval: [-2543.2871436085643, -2002.4067425871908], sigma_factor: 5.233873907783814}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 63.4712, rmse: 0.00611135480431352, white: false, lags_outside: 20}, q_motor: {fit_percent: 62.3186, rmse: 1.6547760971217906, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 305874
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 764}
        - {stage: 'full segments', termination: converged, iterations: 52}
        - {stage: 're-solve 1', termination: converged, iterations: 217}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [6.27e-06, 3.72e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on the sign of g_load: its jackknife interval [-1.51e+04, 2.28e+04] holds 0; the log''s blocks do not determine whether the link''s gravity pulls it towards q = 0 or away'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [615, 2.99e+08] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [1e-07, 1.33e+13] spans more than a factor 100; the log''s blocks do not determine it'
