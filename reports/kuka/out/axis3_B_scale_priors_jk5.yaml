# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 90.59432764909346  # kg m^2
    b_load: 7.791992959017967e-52  # N m s/rad
    g_load: 9.131146516427835e-136  # N m
    k_s: 279880.83384065144  # N m/rad
    k_d: 59587.395539772115  # N m s/rad
    J_motor: 0.0740301528226072  # kg m^2
    b_motor: 0  # N m s/rad
    tau_c_motor: 3.3922491634377256  # N m
  uncertainty:  # 1-sigma
    J_load: 217.05415417369218
    b_load: 21.42767029161562
    g_load: 45.833692246581734
    k_s: 285960.23841880425
    k_d: 56671.437392787026
    J_motor: 0.03778349310133663
    tau_c_motor: 2.5340671974609257
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (39.53125000000435 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: -0.025983781895680874}
    channel_delays_sigma: {q_load: 2.277468356812124e-05, tau_motor: 0.00041900017011558096}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.025983781895680874, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 71.30033325155505, b_load: 0, g_load: 0, k_s: 409075.65227833175, k_d: -208.80825989085258, J_motor: 0.04964538586766565, b_motor: 0.015253859209059004, tau_c_motor: 2.1591436848917764, tau_sensor_offset: 0, q_load_offset: -0.004197310345565663, tau_load_bias: -2695.102813797317}, sigma: {J_load: 8.428660239522221, b_load: 0, g_load: 0, k_s: 22983.260663739533, k_d: 1294.3680519036564, J_motor: 0.0005297629387728619, b_motor: 0.000762505019429682, tau_c_motor: 0.03852515961843211, tau_sensor_offset: 0, q_load_offset: 0.00013505894082892268, tau_load_bias: 7.475411973846184}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 2345, initial_cost: 6974264747.006385, final_cost: 5479.002920815071, measurement_residuals: 5002, residual_rms_sigma: 189.9024, loss: none, rk4_substeps: 1, step_stiffness: 6.956044489072661}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 101, bandwidth_s: 0.404, score_rho: 0.9289, sigma_over_white: {J_load: 6.229, b_load: 2.063, g_load: 3.252, k_s: 2.628, k_d: 2.624, J_motor: 50.873, tau_c_motor: 106.235, q_load_offset: 2.625, tau_load_bias: 93.1}}
    noise_sigma: {q_load: 0.00019854784106025511, q_motor: 0.05214349544212206, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.099, -0.3344, 0.9033, 0.9993, -0.3114, 0, 0.2987, 0, 0.9032, -0.1164]
      - [0.099, 1, 0.2576, 0.1249, 0.1033, -0.259, 0, -0.0115, 0, 0.1266, 0.1151]
      - [-0.3344, 0.2576, 1, -0.6007, -0.3142, 0.0176, 0, -0.4838, 0, -0.5951, 0.5651]
      - [0.9033, 0.1249, -0.6007, 1, 0.8998, -0.2567, 0, 0.5174, 0, 0.9999, -0.1827]
      - [0.9993, 0.1033, -0.3142, 0.8998, 1, -0.3146, 0, 0.301, 0, 0.9002, -0.0806]
      - [-0.3114, -0.259, 0.0176, -0.2567, -0.3146, 1, 0, 0.0006, 0, -0.2587, -0.1246]
      - [0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0]
      - [0.2987, -0.0115, -0.4838, 0.5174, 0.301, 0.0006, 0, 1, 0, 0.5217, 0.1226]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9032, 0.1266, -0.5951, 0.9999, 0.9002, -0.2587, 0, 0.5217, 0, 1, -0.1682]
      - [-0.1164, 0.1151, 0.5651, -0.1827, -0.0806, -0.1246, 0, 0.1226, 0, -0.1682, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.007223861041685657, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.009834436734856535, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2697.062202229224, sigma: 552.8229206781089, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 285960.23841880425, posterior_sigma_log: 1.0217214036943096, posterior_over_prior_sigma: 0.6348312015025587}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 56671.437392787026, posterior_sigma_log: 0.9510641785805387, posterior_over_prior_sigma: 0.48875030485978743}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.009834436734856535, posterior_over_prior_sigma: 0.9834436734856535}
    not_identifiable:
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0.034 of its prior''s (posterior variance 0.967 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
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
        J_load: [95.14619516112735, 126.87066341893282, 90.00424862262663, 124.21755543902749, 566.5221723977758]
        b_load: [7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52]
        g_load: [9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136]
        k_s: [199805.88493419372, 266711.84598363185, 256850.589698765, 319867.37199860445, 335348.0882837522]
        k_d: [62333.18061952885, 85790.7828684076, 44007.050301770854, 85777.97693218623, 37931.41367899514]
        J_motor: [0.05746383162247714, 0.07122543762037731, 0.09454177536510774, 0.08482319445599157, 0.06467060592023745]
        tau_c_motor: [2.762351286105572, 4.118471424044708, 3.62047389440168, 2.0560892603023966, 3.7997182146103516]
        q_load_offset: [-0.010058523836633472, -0.00803114632329679, -0.007290221201947268, -0.007039421679958478, -0.0057198551419519]
        tau_load_bias: [-2486.6496576513064, -2818.3966788049383, -2527.3301568963957, -3015.8487718507035, -2727.857540365406]
      intervals_95:
        J_load: [0.8273270568204031, 9920.299517017917]
        b_load: [7.791992959017967e-52, 7.791992959017967e-52]
        g_load: [9.131146516427835e-136, 9.131146516427835e-136]
        k_s: [99392.57061170478, 788120.0845218261]
        k_d: [9238.303615989324, 384340.87629117357]
        J_motor: [0.0272247942729505, 0.20130413005117742]
        tau_c_motor: [0.7845383649691907, 14.667675795938738]
        q_load_offset: [-0.015455438962130457, 0.0010077168787591415]
        tau_load_bias: [-3780.59512675832, -1613.5292777001282]
      in_p: []
      widened:
        J_load: {interval: [0.8273270568204031, 9920.299517017917], sigma_factor: 3.2477782786266745}
        k_d: {interval: [9238.303615989324, 384340.87629117357], sigma_factor: 1.3747502625367067}
        J_motor: {interval: [0.0272247942729505, 0.20130413005117742], sigma_factor: 14.600604799649116}
        tau_c_motor: {interval: [0.7845383649691907, 14.667675795938738], sigma_factor: 14.031905284779384}
        tau_load_bias: {interval: [-3780.59512675832, -1613.5292777001282], sigma_factor: 12.161087629574022}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 57.3216, rmse: 0.004953575153929231, white: false, lags_outside: 20}, q_motor: {fit_percent: 57.499, rmse: 1.250738803003483, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 645582
      non_finite_evaluations: 8
      covariance: schur_complement
      at_zero: [b_motor]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 1572}
        - {stage: 'full segments', termination: converged, iterations: 581}
        - {stage: 're-solve 1', termination: converged, iterations: 192}
      equation_error_condition_number: 45.97385679650377
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'q_load_offset is not identifiable from this log: the data''s information on it is 0.034 of its prior''s (posterior variance 0.967 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
      - 'the fit drove b_motor to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.827, 9.92e+03] spans more than a factor 100; the log''s blocks do not determine it'
