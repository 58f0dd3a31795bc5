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
    J_load: 150.29711931389267
    g_load: 2212.1975339207415
    k_s: 1425731.2167936356
    k_d: 693.6175888347632
    J_motor: 0.017715917324936093
    b_motor: 0.038008645945758444
    tau_c_motor: 1.787222501742635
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 219, bandwidth_s: 0.876, score_rho: 0.94, sigma_over_white: {J_load: 144.998, g_load: 69.561, k_s: 93.168, k_d: 46.989, J_motor: 106.082, b_motor: 85.459, tau_c_motor: 57.166, q_load_offset: 32.37, tau_load_bias: 145.727}}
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
    sensor_offsets_sigma: {q_load: 0.007130117244100238, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1828.4759907266196, sigma: 1054.0756607307617, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1425731.2167936356, posterior_sigma_log: 4.207180957491945, posterior_over_prior_sigma: 2.614068504903703}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 693.6175888347632, posterior_sigma_log: 8.422953372519114, posterior_over_prior_sigma: 4.328541775995274}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.007130117244100238, posterior_over_prior_sigma: 0.7130117244100238}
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
        J_load: [1037.211361838518, 20.86487777935152, 27.696845286858473, 36.000128373241054, 782.9296416395242]
        g_load: [3590.3189301265697, 1403.9554968699597, 832.2108953153241, 1829.3795610384939, 2585.5262609860133]
        k_s: [759874.6910859407, 340852.851288942, 408689.7132549454, 568353.0940630602, 8096863.109428627]
        k_d: [877.8529545496798, 58.65215115044044, 294.5611895656527, 19.909344396546302, 30134.838565705977]
        J_motor: [0.026856129521765068, 0.03777409669367039, 0.02877667327732254, 0.03876272403240888, 0.029181433395408986]
        b_motor: [0.034238660680088136, 0.030247966181146186, 0.01748849607213878, 0.017465485835994218, 0.01625111773767308]
        tau_c_motor: [1.5270117419995652, 2.3217732836853746, 2.776003893886416, 2.461321608741728, 3.0574238027837928]
        q_load_offset: [-0.002439867359150746, -0.005133402826420037, -0.00457428112178864, -0.0031137975923517963, -0.0003032320119443127]
        tau_load_bias: [-2511.0331362676447, -1914.131395555746, -1976.0558879655212, -1994.23993342584, -2240.3633258649656]
      intervals_95:
        J_load: [5.0734197518605834e-05, 10107308.601857219]
        g_load: [12.388869504725076, 79075.98519454908]
        k_s: [88.88362064866239, 1292025829.837367]
        k_d: [5.57048547008273e-06, 1217358117.8165162]
        J_motor: [0.013015589581957539, 0.09439158797995253]
        b_motor: [0.0025431048714235896, 0.3570503508136024]
        tau_c_motor: [0.2820818164304854, 12.240526070897563]
        q_load_offset: [-0.018937483321215066, 0.009012576275657868]
        tau_load_bias: [-3894.4642857589124, 237.51230430567352]
      in_p: []
      widened:
        J_load: {interval: [5.0734197518605834e-05, 10107308.601857219], sigma_factor: 14.81530860987616}
        g_load: {interval: [12.388869504725076, 79075.98519454908], sigma_factor: 12.758512224854556}
        k_s: {interval: [88.88362064866239, 1292025829.837367], sigma_factor: 9.546756437337375}
        k_d: {interval: [5.57048547008273e-06, 1217358117.8165162], sigma_factor: 12.108132809507214}
        J_motor: {interval: [0.013015589581957539, 0.09439158797995253], sigma_factor: 28.405212715596925}
        b_motor: {interval: [0.0025431048714235896, 0.3570503508136024], sigma_factor: 20.34575238040655}
        tau_c_motor: {interval: [0.2820818164304854, 12.240526070897563], sigma_factor: 10.570943071922361}
        q_load_offset: {interval: [-0.018937483321215066, 0.009012576275657868], sigma_factor: 3.2661053202819774}
        tau_load_bias: {interval: [-3894.4642857589124, 237.51230430567352], sigma_factor: 18.69932697093192}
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
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [5.07e-05, 1.01e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [12.4, 7.91e+04] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [88.9, 1.29e+09] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [5.57e-06, 1.22e+09] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_motor: its jackknife interval [0.00254, 0.357] spans more than a factor 100; the log''s blocks do not determine it'
