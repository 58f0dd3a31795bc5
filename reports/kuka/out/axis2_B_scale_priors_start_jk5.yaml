# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 26.08816880461268  # kg m^2
    b_load: 6.968819249533781e-64  # N m s/rad
    g_load: 583.0652243494292  # N m
    k_s: 360510.8438801767  # N m/rad
    k_d: 122.1374874694277  # N m s/rad
    J_motor: 0.04688342382473291  # kg m^2
    b_motor: 0.03180599630466891  # N m s/rad
    tau_c_motor: 1.9157305977840067  # N m
  uncertainty:  # 1-sigma
    J_load: 18.67160684437779
    g_load: 1073.2750263800497
    k_s: 257071.36279537107
    k_d: 471.7895020518957
    J_motor: 0.01120497485412986
    b_motor: 0.02409552142208373
    tau_c_motor: 0.6245065547534857
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1036, initial_cost: 477247224.42195404, final_cost: 11137.748482536848, measurement_residuals: 5002, residual_rms_sigma: 171.37, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 183, bandwidth_s: 0.732, score_rho: 0.9269, sigma_over_white: {J_load: 11.153, g_load: 33.512, k_s: 11.242, k_d: 26.297, J_motor: 50.312, b_motor: 70.201, tau_c_motor: 41.207, q_load_offset: 11.243, tau_load_bias: 50.259}}
    noise_sigma: {q_load: 0.0004166921460195388, q_motor: 0.04545621292396654, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.5646, 1, 0.6289, 0.487, -0.2744, 0.5066, 0, 0.9996, 0.5551]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5646, 0, 1, 0.567, 0.3637, 0.9629, -0.6545, 0.6905, 0, 0.5823, 0.8792]
      - [1, 0, 0.567, 1, 0.629, 0.4895, -0.2772, 0.5103, 0, 0.9996, 0.5572]
      - [0.6289, 0, 0.3637, 0.629, 1, 0.3303, -0.2019, 0.329, 0, 0.6325, 0.408]
      - [0.487, 0, 0.9629, 0.4895, 0.3303, 1, -0.6593, 0.6919, 0, 0.5027, 0.7741]
      - [-0.2744, 0, -0.6545, -0.2772, -0.2019, -0.6593, 1, -0.7499, 0, -0.2908, -0.6132]
      - [0.5066, 0, 0.6905, 0.5103, 0.329, 0.6919, -0.7499, 1, 0, 0.515, 0.5852]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9996, 0, 0.5823, 0.9996, 0.6325, 0.5027, -0.2908, 0.515, 0, 1, 0.577]
      - [0.5551, 0, 0.8792, 0.5572, 0.408, 0.7741, -0.6132, 0.5852, 0, 0.577, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005394605225620168, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0037961437264414353, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1897.7779681075474, sigma: 169.18503286456084, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 257071.36279537107, posterior_sigma_log: 0.7130752574000634, posterior_over_prior_sigma: 0.44305856839274677}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 471.7895020518957, posterior_sigma_log: 3.8627739265554286, posterior_over_prior_sigma: 1.985073117805928}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0037961437264414353, posterior_over_prior_sigma: 0.37961437264414355}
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
        J_load: [29.060082879382424, 28.013102981825284, 24.124905604177904, 22.083418110695355, 35.525543052615795]
        g_load: [1.139348036994315e-66, 748.4834639237032, 0.0015973626158012626, 515.9691565691371, 659.0886598962072]
        k_s: [361462.63554297923, 368286.1827277003, 348216.7874629751, 362130.23464808933, 580954.0245520048]
        k_d: [379.1932605983136, 145.5437564014318, 92.23978560883745, 98.70424293453216, 7.405410589077637]
        J_motor: [0.039832048687239476, 0.0501511101092808, 0.05010800832997768, 0.046668612387085674, 0.04662697901352282]
        b_motor: [0.034742195717656, 0.03342720944226651, 0.017789985902455018, 0.03146984748875829, 0.0350718594084897]
        tau_c_motor: [1.6907055724930702, 2.302196197918049, 2.0878918012886234, 1.9334212088124751, 1.739379459658897]
        q_load_offset: [-0.0056138136019400695, -0.005504792635904103, -0.005344073358844098, -0.0053859625769610555, -0.0029838581248083705]
        tau_load_bias: [-2009.3160782783607, -1948.8178440153047, -1853.114103780857, -1895.9214208702433, -1869.7324453276497]
      intervals_95:
        J_load: [10.102632052364168, 67.36784513682224]
        g_load: [0, 2686.6842760543263]
        k_s: [109751.99316248804, 1184197.79732637]
        k_d: [0.0629201045366269, 237087.429450484]
        J_motor: [0.02934819394093291, 0.07489576475995108]
        b_motor: [0.007205193291536797, 0.1404017019391917]
        tau_c_motor: [1.011223701185265, 3.629289660620293]
        q_load_offset: [-0.01141355058828521, 0.0006243401370448747]
        tau_load_bias: [-2229.380632522087, -1566.1753036930077]
      in_p: ['g_load']
      widened:
        g_load: {interval: [0, 2686.6842760543263], sigma_factor: 3.593999608053451}
        k_d: {interval: [0.0629201045366269, 237087.429450484], sigma_factor: 4.455684409511804}
        J_motor: {interval: [0.02934819394093291, 0.07489576475995108], sigma_factor: 4.646380333418652}
        b_motor: {interval: [0.007205193291536797, 0.1404017019391917], sigma_factor: 22.573067296125295}
        tau_c_motor: {interval: [1.011223701185265, 3.629289660620293], sigma_factor: 7.971009567773082}
        tau_load_bias: {interval: [-2229.380632522087, -1566.1753036930077], sigma_factor: 5.025836470078836}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 76.4382, rmse: 0.0037057800146800407, white: false, lags_outside: 20}, q_motor: {fit_percent: 76.1464, rmse: 0.9922321590056343, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 142864
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 177}
        - {stage: 'full segments', termination: converged, iterations: 65}
        - {stage: 're-solve 1', termination: converged, iterations: 794}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0, 2.69e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.0629, 2.37e+05] spans more than a factor 100; the log''s blocks do not determine it'
