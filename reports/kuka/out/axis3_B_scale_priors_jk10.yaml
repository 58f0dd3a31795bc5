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
    J_load: 82.28674980432905
    b_load: 21.42767029161562
    g_load: 45.833692246581734
    k_s: 285960.23841880425
    k_d: 86444.9088595514
    J_motor: 0.017098282526208253
    tau_c_motor: 1.3086645514672621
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 101, bandwidth_s: 0.404, score_rho: 0.9289, sigma_over_white: {J_load: 2.361, b_load: 2.063, g_load: 3.252, k_s: 2.628, k_d: 4.002, J_motor: 23.022, tau_c_motor: 54.863, q_load_offset: 2.625, tau_load_bias: 40.102}}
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
    load_bias: {value: -2697.062202229224, sigma: 238.12581608409684, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 285960.23841880425, posterior_sigma_log: 1.0217214036943096, posterior_over_prior_sigma: 0.6348312015025587}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 86444.9088595514, posterior_sigma_log: 1.45072473929244, posterior_over_prior_sigma: 0.7455250387571737}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.009834436734856535, posterior_over_prior_sigma: 0.9834436734856535}
    not_identifiable:
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0.034 of its prior''s (posterior variance 0.967 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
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
        J_load: [96.45088223495272, 93.57747909174607, 129.51559444875505, 123.5091803493256, 106.74592606126782, 90.76907845699095, 78.73004484277483, 91.92690653075569, 51.27917628404137, 122.01609814142843]
        b_load: [7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52, 7.791992959017967e-52]
        g_load: [9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136, 9.131146516427835e-136]
        k_s: [270973.1863035021, 257693.47730619623, 264253.5991323188, 277200.84170283057, 264221.87801048876, 270834.2459597425, 254484.7939766076, 292122.08617375174, 259564.2728305979, 262296.56994152546]
        k_d: [66090.39878237514, 35014.69955214191, 87748.94642217486, 79902.3946444079, 69170.11606523598, 34220.412853552254, 46685.950527568275, 63391.69512118025, 25379.62623281356, 82332.7596871961]
        J_motor: [0.06683758780657513, 0.0683438104855436, 0.07423094516100562, 0.07597918334622678, 0.06782153303798938, 0.0817382636415667, 0.07426792310745696, 0.07859492351355878, 0.07808053857600408, 0.07004153816614579]
        tau_c_motor: [2.999939030820833, 3.1716739942020977, 3.649767686238948, 3.6425534756354208, 3.299327765202237, 3.5142768229931622, 3.0524748781040736, 2.563098361534928, 3.558270497454993, 3.425271481099031]
        q_load_offset: [-0.007216124528117248, -0.007781234743496112, -0.007989045827163269, -0.007554546622489329, -0.007504399894504027, -0.007055032515972524, -0.00821962633920916, -0.007100245783591809, -0.00792062974602559, -0.007612780491224475]
        tau_load_bias: [-2607.5979773194563, -2621.7238439526927, -2765.5546299326684, -2773.0653400759534, -2651.525758592269, -2594.143685684383, -2725.4413395272586, -2790.4921654109203, -2681.3267347087244, -2670.566098080553]
      intervals_95:
        J_load: [15.273591477921308, 537.3544404441734]
        b_load: [7.791992959017967e-52, 7.791992959017967e-52]
        g_load: [9.131146516427835e-136, 9.131146516427835e-136]
        k_s: [185818.87036324482, 421557.1916792405]
        k_d: [3469.545405999929, 1023378.3656709194]
        J_motor: [0.047076950574511854, 0.1164150069207282]
        tau_c_motor: [1.5925919229329002, 7.2255511415957265]
        q_load_offset: [-0.010786833127058883, -0.003660888956312431]
        tau_load_bias: [-3163.788801754055, -2230.3356027043933]
      in_p: []
      widened:
        J_load: {interval: [15.273591477921308, 537.3544404441734], sigma_factor: 1.2312554885239753}
        k_d: {interval: [3469.545405999929, 1023378.3656709194], sigma_factor: 2.0970027692425464}
        J_motor: {interval: [0.047076950574511854, 0.1164150069207282], sigma_factor: 6.607257440394821}
        tau_c_motor: {interval: [1.5925919229329002, 7.2255511415957265], sigma_factor: 7.246475963280002}
        tau_load_bias: {interval: [-3163.788801754055, -2230.3356027043933], sigma_factor: 5.238330047369184}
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
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [3.47e+03, 1.02e+06] spans more than a factor 100; the log''s blocks do not determine it'
