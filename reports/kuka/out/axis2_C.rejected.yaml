# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 41.55 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv, q_motor 40.54 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
    - 'validation_rejected: the output-error fit''s residual RMS is 345.1687 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 7.12e-06, q_motor 0.000246), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (a start far from the solution, or a prior the data contradict: give initial values or priors); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.1860887692076805  # kg m^2
    b_load: 1.4796916212449829  # N m s/rad
    g_load: 0.3467107075017112  # N m
    k_s: 99879.64014882575  # N m/rad
    k_d: 6.59876120765143  # N m s/rad
    J_motor: 0.02450980416482893  # kg m^2
    b_motor: 0.028980463637220028  # N m s/rad
    tau_c_motor: 2.079983089683575  # N m
  uncertainty:  # 1-sigma
    J_load: 14.934922835760927
    b_load: 8.394638771343546
    g_load: 19.79535599599498
    k_s: 355407.13018275605
    k_d: 25.46756365082655
    J_motor: 0.0012512264876424197
    b_motor: 0.001399892116668647
    tau_c_motor: 0.06969789119256481
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [223.0519201101332, 69.01412911362478, 95.15704491806738, 5307969.561276695, 367.0386961881141, 0.0031380357116113635, 0.0014898355661001755, -0.15238902108133404]
    - [69.01412911362478, 70.46996010134428, -46.67941288678006, 1644379.7092993325, 71.48670358367465, -0.004937964254394042, 0.002126192629894964, -0.16733266268252298]
    - [95.15704491806738, -46.67941288678006, 391.8561190081744, 2257077.9787698677, 232.70816527512787, 0.018965870073333155, -0.007252423137715779, 0.23745093478429236]
    - [5307969.561276695, 1644379.7092993325, 2257077.9787698677, 126314228184.7425, 8731530.252239123, 74.18663458939699, 35.77175629846841, -3646.64795081612]
    - [367.0386961881141, 71.48670358367465, 232.70816527512787, 8731530.252239123, 648.5967983089017, 0.010907465520355628, -0.0001983593002202163, -0.07658423131399732]
    - [0.0031380357116113635, -0.004937964254394042, 0.018965870073333155, 74.18663458939699, 0.010907465520355628, 1.5655677233779863e-06, -2.8640684980912043e-07, 2.4995644385869822e-05]
    - [0.0014898355661001755, 0.002126192629894964, -0.007252423137715779, 35.77175629846841, -0.0001983593002202163, -2.8640684980912043e-07, 1.9596979383110246e-06, -7.254750990778892e-05]
    - [-0.15238902108133404, -0.16733266268252298, 0.23745093478429236, -3646.64795081612, -0.07658423131399732, 2.4995644385869822e-05, -7.254750990778892e-05, 0.004857796036690603]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 470, initial_cost: 894809068.2574095, final_cost: 7859.642223917526, measurement_residuals: 5002, residual_rms_sigma: 345.1687, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 44, bandwidth_s: 0.176, score_rho: 0.8538, sigma_over_white: {J_load: 3.24, b_load: 0.961, g_load: 1.405, k_s: 3.239, k_d: 2.317, J_motor: 7.639, b_motor: 2.264, tau_c_motor: 2.317, q_load_offset: 3.238, tau_load_bias: 4.191}}
    noise_sigma: {q_load: 0.000543559034000141, q_motor: 0.12160605724586573, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.5505, 0.3219, 1, 0.965, 0.1679, 0.0713, -0.1464, 0, 1, -0.1671]
      - [0.5505, 1, -0.2809, 0.5512, 0.3344, -0.4701, 0.1809, -0.286, 0, 0.5523, 0.3994]
      - [0.3219, -0.2809, 1, 0.3208, 0.4616, 0.7657, -0.2617, 0.1721, 0, 0.3195, -0.6362]
      - [1, 0.5512, 0.3208, 1, 0.9647, 0.1668, 0.0719, -0.1472, 0, 1, -0.1661]
      - [0.965, 0.3344, 0.4616, 0.9647, 1, 0.3423, -0.0056, -0.0431, 0, 0.9643, -0.3221]
      - [0.1679, -0.4701, 0.7657, 0.1668, 0.3423, 1, -0.1635, 0.2866, 0, 0.1651, -0.7942]
      - [0.0713, 0.1809, -0.2617, 0.0719, -0.0056, -0.1635, 1, -0.7435, 0, 0.0722, 0.1365]
      - [-0.1464, -0.286, 0.1721, -0.1472, -0.0431, 0.2866, -0.7435, 1, 0, -0.1479, -0.2625]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [1, 0.5523, 0.3195, 1, 0.9643, 0.1651, 0.0722, -0.1479, 0, 1, -0.1638]
      - [-0.1671, 0.3994, -0.6362, -0.1661, -0.3221, -0.7942, 0.1365, -0.2625, 0, -0.1638, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.023359927991141106, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.08381844503731652, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2353.582380596816, sigma: 19.48985648352721, estimated: true}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 41.5454, rmse: 0.009779579812815119, white: false, lags_outside: 20}, q_motor: {fit_percent: 40.5424, rmse: 2.611076780926222, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 141423
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 334, initial_cost: 894809068.2574095, final_cost: 676600948.8768933, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 39, initial_cost: 48494298643.04024, final_cost: 1432021695.0303998, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 97, initial_cost: 8626.83108842912, final_cost: 7859.642223917526, weights: residuals}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
