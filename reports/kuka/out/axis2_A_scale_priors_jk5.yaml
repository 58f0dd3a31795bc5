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
    J_load: 112.34673520163767
    b_load: 126.02150446238556
    g_load: 1165.1525186834754
    k_s: 620909.9470942075
    k_d: 1041.485035913995
    J_motor: 0.015192238836002044
    b_motor: 0.024235821160602522
    tau_c_motor: 1.3849718892317118
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [12621.788910466894, 10134.944952749547, 125467.97675266983, 69756698.5970741, 105751.12159180343, 0.8834180672667074, -0.5543107473082132, 1.5623643324342424]
    - [10134.944952749547, 15881.419586963068, 105265.97629431775, 56052811.420557044, 57251.88994186909, 0.8231193951738657, -0.7645408537730239, 4.495164340833782]
    - [125467.97675266983, 105265.97629431775, 1357580.3917944464, 693400985.3708255, 1012410.4084789642, 10.279411934461335, -3.8776588473059994, -119.932710588806]
    - [69756698.5970741, 56052811.420557044, 693400985.3708255, 385529162400.5316, 584606404.2217443, 4888.7715819175, -3071.137721534235, 8972.074963951058]
    - [105751.12159180343, 57251.88994186909, 1012410.4084789642, 584606404.2217443, 1084691.0800327756, 7.812867885757904, -4.900230069734036, 91.5927077792596]
    - [0.8834180672667074, 0.8231193951738657, 10.279411934461335, 4888.7715819175, 7.812867885757904, 0.00023080412085012874, -2.6567826691179425e-05, -0.0015910308547206803]
    - [-0.5543107473082132, -0.7645408537730239, -3.8776588473059994, -3071.137721534235, -4.900230069734036, -2.6567826691179425e-05, 0.0005873750273287091, -0.029002277197035017]
    - [1.5623643324342424, 4.495164340833782, -119.932710588806, 8972.074963951058, 91.5927077792596, -0.0015910308547206803, -0.029002277197035017, 1.9181471339620566]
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 72, bandwidth_s: 0.288, score_rho: 0.9081, sigma_over_white: {J_load: 38.405, b_load: 7.36, g_load: 44.102, k_s: 13.478, k_d: 44.439, J_motor: 128.129, b_motor: 52.137, tau_c_motor: 48.757, q_load_offset: 7.382, tau_load_bias: 109.933}}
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
    sensor_offsets_sigma: {q_load: 0.005071788524916356, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1750.5939463827742, sigma: 680.4130342770072, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 620909.9470942075, posterior_sigma_log: 1.8365294486832164, posterior_over_prior_sigma: 1.1410999048143864}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 1041.485035913995, posterior_sigma_log: 9.353148267242291, posterior_over_prior_sigma: 4.80656739047432}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.005071788524916356, posterior_over_prior_sigma: 0.5071788524916355}
    not_identifiable: []
    jackknife:
      blocks: 5
      t_quantile: 2.776445105197695
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [622.114620798908, 22.11590294159701, 20.81648514929331, 41.033532149059205, 225.1524294069154]
        b_load: [5.462966095206485e-65, 97.25074155773511, 0.0008417449000376644, 3.383803983609724e-28, 5.146352812893004e-21]
        g_load: [2260.2496868201288, 1051.1975331510955, 551.3993273419596, 1226.4369204318855, 1606.827561732148]
        k_s: [402511.2313922695, 343598.79806992994, 343327.5715876398, 338809.9227897523, 1425257.5180814776]
        k_d: [2781.6312414306003, 89.67543224462858, 274.6618504951161, 828.2690231996013, 58554.60034343406]
        J_motor: [0.030212525076318855, 0.03657132881109662, 0.026294139969507857, 0.03755467338596542, 0.03515548103873368]
        b_motor: [0.027951674080575178, 0.02980365811120352, 0.019559245568498255, 0.02355278795927788, 0.025558026490788702]
        tau_c_motor: [2.1176902955430412, 2.3007088996758216, 2.635606427037169, 1.9387568786349663, 2.1942615443989513]
        q_load_offset: [-0.004376032111471187, -0.004903522977859338, -0.005484503594227992, -0.00503353069331612, -0.0012350730972139135]
        tau_load_bias: [-2185.186287125402, -1792.8932290741993, -1951.092895341463, -1861.6404896826673, -1963.2088519108447]
      intervals_95:
        J_load: [0.0006724720694479648, 671665.0223757478]
        b_load: [0, 288.0255399638328]
        g_load: [0.027051782825642398, 2311903.8678090163]
        k_s: [9241.560141638753, 12368474.766038708]
        k_d: [1.2165632158543263e-06, 10191913991.04881]
        J_motor: [0.010340766779357843, 0.08097515610066322]
        b_motor: [0.006950047178212652, 0.14240141552321786]
        tau_c_motor: [0.3448299452870775, 8.39036702774768]
        q_load_offset: [-0.015081325153792634, 0.004800085863879481]
        tau_load_bias: [-3084.2034935657066, -416.9843991998416]
      in_p: ['b_load']
      widened:
        J_load: {interval: [0.0006724720694479648, 671665.0223757478], sigma_factor: 6.585603390019707}
        b_load: {interval: [0, 293.44837104791605], sigma_factor: 3.0601403369176396}
        g_load: {interval: [0.027051782825642398, 2311903.8678090163], sigma_factor: 6.618095715423052}
        k_s: {interval: [9241.560141638753, 12368474.766038708], sigma_factor: 2.309495527590978}
        k_d: {interval: [1.2165632158543263e-06, 10191913991.04881], sigma_factor: 9.609508391182924}
        J_motor: {interval: [0.010340766779357843, 0.08097515610066322], sigma_factor: 17.689039187918542}
        b_motor: {interval: [0.006950047178212652, 0.14240141552321786], sigma_factor: 12.196601833757205}
        tau_c_motor: {interval: [0.3448299452870775, 8.39036702774768], sigma_factor: 8.38165643657133}
        q_load_offset: {interval: [-0.015081325153792634, 0.004800085863879481], sigma_factor: 1.270546977710628}
        tau_load_bias: {interval: [-3084.2034935657066, -416.9843991998416], sigma_factor: 14.61082749955436}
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
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.000672, 6.72e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 288] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0.0271, 2.31e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [9.24e+03, 1.24e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [1.22e-06, 1.02e+10] spans more than a factor 100; the log''s blocks do not determine it'
