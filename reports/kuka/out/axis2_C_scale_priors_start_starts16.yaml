# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 2193.8500794742463  # kg m^2
    b_load: 248.01539078937117  # N m s/rad
    g_load: 6584.197290180777  # N m
    k_s: 434570.33527221304  # N m/rad
    k_d: 3051.495209746277  # N m s/rad
    J_motor: 0.02500241935034327  # kg m^2
    b_motor: 0.03898110887688657  # N m s/rad
    tau_c_motor: 1.5274695804261524  # N m
  uncertainty:  # 1-sigma
    J_load: 541.4953865001337
    b_load: 598.5198998274129
    g_load: 1763.7487370596482
    k_s: 122760.18500628693
    k_d: 827.6598546076922
    J_motor: 0.003381626563466119
    b_motor: 0.005480580892957638
    tau_c_motor: 0.09506027288301924
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [293217.2536009291, 20955.493871449722, 908178.3616157353, 63765361.46866842, 345581.13878341095, 0.5319745678674951, -0.035034763280620086, 4.800411923535108]
    - [20955.493871449722, 358226.0704894164, 37463.95392073113, 4688979.795142941, -110085.86551701157, -0.24952568729858132, -3.1733464856133056, 6.903941100115192]
    - [908178.3616157353, 37463.95392073113, 3110809.607479504, 214061056.60528916, 1263221.981816722, 3.1962164937547115, 0.36385782359079055, 31.081021563013362]
    - [63765361.46866842, 4688979.795142941, 214061056.60528916, 15070063022.777796, 87223036.47257464, 199.51809576781568, 12.1332148562733, 1841.354031033723]
    - [345581.13878341095, -110085.86551701157, 1263221.981816722, 87223036.47257464, 685020.8349292261, 1.9386869256038617, 1.3625387854938928, 2.3214418494571274]
    - [0.5319745678674951, -0.24952568729858132, 3.1962164937547115, 199.51809576781568, 1.9386869256038617, 1.1435398214739673e-05, 3.935481759625288e-06, 7.560341232338916e-06]
    - [-0.035034763280620086, -3.1733464856133056, 0.36385782359079055, 12.1332148562733, 1.3625387854938928, 3.935481759625288e-06, 3.0036766924252337e-05, -0.00011247191358333809]
    - [4.800411923535108, 6.903941100115192, 31.081021563013362, 1841.354031033723, 2.3214418494571274, 7.560341232338916e-06, -0.00011247191358333809, 0.009036455480594084]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 429, initial_cost: 35055006542.84917, final_cost: 5949.192756082133, measurement_residuals: 5002, residual_rms_sigma: 119.4932, loss: none, rk4_substeps: 1, step_stiffness: 40.28236487258707}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9696, sigma_over_white: {J_load: 14.512, b_load: 9.911, g_load: 15.032, k_s: 24.89, k_d: 5.552, J_motor: 10.043, b_motor: 6.656, tau_c_motor: 3.689, q_load_offset: 20.309, tau_load_bias: 5.672}}
    noise_sigma: {q_load: 0.0009389481436742887, q_motor: 0.0179165234389026, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0647, 0.9509, 0.9593, 0.7711, 0.2905, -0.0118, 0.0933, 0, 0.9438, 0.3872]
      - [0.0647, 1, 0.0355, 0.0638, -0.2222, -0.1233, -0.9674, 0.1213, 0, 0.1228, -0.3477]
      - [0.9509, 0.0355, 1, 0.9887, 0.8653, 0.5359, 0.0376, 0.1854, 0, 0.975, 0.2678]
      - [0.9593, 0.0638, 0.9887, 1, 0.8585, 0.4806, 0.018, 0.1578, 0, 0.9907, 0.2599]
      - [0.7711, -0.2222, 0.8653, 0.8585, 1, 0.6927, 0.3004, 0.0295, 0, 0.8174, 0.3352]
      - [0.2905, -0.1233, 0.5359, 0.4806, 0.6927, 1, 0.2123, 0.0235, 0, 0.4376, 0.1157]
      - [-0.0118, -0.9674, 0.0376, 0.018, 0.3004, 0.2123, 1, -0.2159, 0, -0.0463, 0.2944]
      - [0.0933, 0.1213, 0.1854, 0.1578, 0.0295, 0.0235, -0.2159, 1, 0, 0.2053, -0.2201]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9438, 0.1228, 0.975, 0.9907, 0.8174, 0.4376, -0.0463, 0.2053, 0, 1, 0.1871]
      - [0.3872, -0.3477, 0.2678, 0.2599, 0.3352, 0.1157, 0.2944, -0.2201, 0, 0.1871, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00526753426821793, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.001335864660693296, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2255.9117280303453, sigma: 35.875237889098585, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 122760.18500628693, posterior_sigma_log: 0.2824863435038438, posterior_over_prior_sigma: 0.1755186337549448}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 827.6598546076922, posterior_sigma_log: 0.27123092048914266, posterior_over_prior_sigma: 0.13938512043879206}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.001335864660693296, posterior_over_prior_sigma: 0.1335864660693296}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 3
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 596.7738753665508, degrees_of_freedom: 1.9856614770044378, threshold: 5.9636637877733385}
      records:
        - {start: 1, outcome: plant, objective: 310532465.6927229, statistic: 164.77695321530834, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 63824287.98069974, statistic: 0, in_set: true, same_as_best: true}
        - {start: 4, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 798921550.0049196, statistic: 435.9555671255576, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 78194710.3294504, statistic: 25.382997192356946, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 512461099.8341282, statistic: 268.38936282186137, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 269374375.4226887, statistic: 148.97783663928277, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 371097959.6922797, statistic: 197.53333669270452, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 298584129.21378773, statistic: 164.2952322598854, in_set: false, same_as_best: false}
      widened: {}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 62.4889, rmse: 0.006275684849503637, white: false, lags_outside: 20}, q_motor: {fit_percent: 61.4263, rmse: 1.6939614226368984, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 66601
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 112}
        - {stage: 'full segments', termination: converged, iterations: 61}
        - {stage: 're-solve 1', termination: converged, iterations: 256}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
