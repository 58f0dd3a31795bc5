# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1854.9016866158024  # kg m^2
    b_load: 243.9614252971387  # N m s/rad
    g_load: 2635.718363529736  # N m
    k_s: 9310649.03162228  # N m/rad
    k_d: 461024.72564510326  # N m s/rad
    J_motor: 0.03812921944945539  # kg m^2
    b_motor: 0.02834518377188502  # N m s/rad
    tau_c_motor: 1.925043533002855  # N m
  uncertainty:  # 1-sigma
    J_load: 124.0170065590104
    b_load: 701.5753724769904
    g_load: 326.7196432956822
    k_s: 6627129.7134845
    k_d: 66529.30120233756
    J_motor: 0.0010297779891235276
    b_motor: 0.010048466228510982
    tau_c_motor: 0.10031874340354742
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [15380.21791585763, 2561.560094135788, 37707.3440442034, 154223221.55262607, 4136218.0062138904, 0.10431450546742532, -0.08646155004753427, 4.363942785978355]
    - [2561.560094135788, 492208.00326622784, -9947.478651145244, 623331949.590898, 303451.61920803325, 0.051295517657164676, -6.910907551153517, -2.474131149294911]
    - [37707.3440442034, -9947.478651145244, 106745.7253152578, 305680623.86090165, 11376309.656570528, 0.3007661790340759, -0.09433104076804615, 15.049251601357954]
    - [154223221.55262607, 623331949.590898, 305680623.86090165, 43918848239349.14, 129798930546.13466, 371.2519923708021, -7913.5041914938665, -115344.7499833173]
    - [4136218.0062138904, 303451.61920803325, 11376309.656570528, 129798930546.13466, 4426147918.471354, 37.02532229518847, -61.921367620407615, 4077.5892205530395]
    - [0.10431450546742532, 0.051295517657164676, 0.3007661790340759, 371.2519923708021, 37.02532229518847, 1.0604427068832963e-06, -1.4329288731212558e-06, 5.82779113133449e-05]
    - [-0.08646155004753427, -6.910907551153517, -0.09433104076804615, -7913.5041914938665, -61.921367620407615, -1.4329288731212558e-06, 0.00010097167354552573, -8.744410023364228e-05]
    - [4.363942785978355, -2.474131149294911, 15.049251601357954, -115344.7499833173, 4077.5892205530395, 5.82779113133449e-05, -8.744410023364228e-05, 0.010063850278066788]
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1737, initial_cost: 1057073870.5559493, final_cost: 13692.168966805255, measurement_residuals: 5002, residual_rms_sigma: 126.0884, loss: none, rk4_substeps: 1, step_stiffness: 27.38761741426276}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 90, bandwidth_s: 0.36, score_rho: 0.9616, sigma_over_white: {J_load: 4.895, b_load: 2.454, g_load: 7.067, k_s: 4.095, k_d: 2.701, J_motor: 3.454, b_motor: 2.511, tau_c_motor: 6.423, q_load_offset: 4.182, tau_load_bias: 6.397}}
    noise_sigma: {q_load: 0.0002191343153634145, q_motor: 0.03896183173394703, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0294, 0.9306, 0.1876, 0.5013, 0.8168, -0.0694, 0.3508, 0, 0.1735, 0.3981]
      - [0.0294, 1, -0.0434, 0.1341, 0.0065, 0.071, -0.9803, -0.0352, 0, 0.1393, 0.0938]
      - [0.9306, -0.0434, 1, 0.1412, 0.5234, 0.8939, -0.0287, 0.4592, 0, 0.1336, 0.6262]
      - [0.1876, 0.1341, 0.1412, 1, 0.2944, 0.0544, -0.1188, -0.1735, 0, 0.9969, 0.0887]
      - [0.5013, 0.0065, 0.5234, 0.2944, 1, 0.5404, -0.0926, 0.611, 0, 0.2859, 0.4427]
      - [0.8168, 0.071, 0.8939, 0.0544, 0.5404, 1, -0.1385, 0.5641, 0, 0.0569, 0.6384]
      - [-0.0694, -0.9803, -0.0287, -0.1188, -0.0926, -0.1385, 1, -0.0867, 0, -0.126, -0.1762]
      - [0.3508, -0.0352, 0.4592, -0.1735, 0.611, 0.5641, -0.0867, 1, 0, -0.1766, 0.5881]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1735, 0.1393, 0.1336, 0.9969, 0.2859, 0.0569, -0.126, -0.1766, 0, 1, 0.0978]
      - [0.3981, 0.0938, 0.6262, 0.0887, 0.4427, 0.6384, -0.1762, 0.5881, 0, 0.0978, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0002658399094564046, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00015323242026109602, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1841.6707902459539, sigma: 22.742363698459325, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 6627129.7134845, posterior_sigma_log: 0.7117795645584327, posterior_over_prior_sigma: 0.4422535091657828}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 66529.30120233756, posterior_sigma_log: 0.14430744708810217, posterior_over_prior_sigma: 0.07415935785018621}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00015323242026109602, posterior_over_prior_sigma: 0.015323242026109601}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 71.0723, rmse: 0.004549729565402777, white: false, lags_outside: 20}, q_motor: {fit_percent: 70.7185, rmse: 1.218015529470279, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 274116
      non_finite_evaluations: 8
      covariance: ceres_sparse_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 413, initial_cost: 1057073870.5559493, final_cost: 4512613.543422199, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 16020094390.272837, final_cost: 79761116.2609485, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 324, initial_cost: 20439.098838159425, final_cost: 13692.168966805255, weights: residuals}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
