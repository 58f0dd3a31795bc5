# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 41.54 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv, q_motor 40.55 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
    - 'validation_rejected: the output-error fit''s residual RMS is 351.511 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 7.12e-06, q_motor 0.000246), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (1 of the solves stopped short: ''short segments'' no_convergence after 1000 iterations; give initial values or priors, or more max_iterations); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.218802977043542  # kg m^2
    b_load: 1.49116229515631  # N m s/rad
    g_load: 0.39227537371513976  # N m
    k_s: 99879.62284067828  # N m/rad
    k_d: 6.728239676011373  # N m s/rad
    J_motor: 0.0245100679982391  # kg m^2
    b_motor: 0.028999557106050317  # N m s/rad
    tau_c_motor: 2.079978183543781  # N m
  uncertainty:  # 1-sigma
    J_load: 3.9892611020864552
    b_load: 7.58174271860553
    g_load: 21.213086256969042
    k_s: 94476.92801863102
    k_d: 7.699207059086167
    J_motor: 0.0012363562313211162
    b_motor: 0.0018361795706510803
    tau_c_motor: 0.10726715093187818
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [15.91420414062004, 12.549104289120862, -4.269406348385162, 376887.3097463924, 19.019986796334276, -0.0007861305442494191, 0.005830182153867562, -0.40003705493278996]
    - [12.549104289120862, 57.48282265112797, -45.6890044116334, 298287.7268923073, -18.85207143420233, -0.004039260706632474, 0.0034416328251219634, -0.33595171609250063]
    - [-4.269406348385162, -45.6890044116334, 449.9950285456088, -107362.01585195688, 44.42962602811885, 0.02008568491291151, -0.005592981973063177, 0.17492976662058568]
    - [376887.3097463924, 298287.7268923073, -107362.01585195688, 8925889927.837587, 448794.1728243209, -18.990746549259025, 138.10312561006833, -9476.066225669352]
    - [19.019986796334276, -18.85207143420233, 44.42962602811885, 448794.1728243209, 59.277789338682275, 0.0031306296473038076, 0.008177757185819026, -0.46889531117266386]
    - [-0.0007861305442494191, -0.004039260706632474, 0.02008568491291151, -18.990746549259025, 0.0031306296473038076, 1.5285767307265535e-06, -2.6291857835098446e-07, 2.331346005464471e-05]
    - [0.005830182153867562, 0.0034416328251219634, -0.005592981973063177, 138.10312561006833, 0.008177757185819026, -2.6291857835098446e-07, 3.3715554156763852e-06, -0.00016977868388701534]
    - [-0.40003705493278996, -0.33595171609250063, 0.17492976662058568, -9476.066225669352, -0.46889531117266386, 2.331346005464471e-05, -0.00016977868388701534, 0.011506241669042332]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 1200, initial_cost: 894809070.1715006, final_cost: 7379.47206159923, measurement_residuals: 5002, residual_rms_sigma: 351.511, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 44, bandwidth_s: 0.176, score_rho: 0.8598, sigma_over_white: {J_load: 4.136, b_load: 0.857, g_load: 1.46, k_s: 4.147, k_d: 0.871, J_motor: 8.071, b_motor: 3.017, tau_c_motor: 3.649, q_load_offset: 4.151, tau_load_bias: 3.91}}
    noise_sigma: {q_load: 0.0005824948635943072, q_motor: 0.11928233091670291, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.4149, -0.0505, 1, 0.6193, -0.1594, 0.7959, -0.9348, 0, 0.9999, 0.3818]
      - [0.4149, 1, -0.2841, 0.4164, -0.323, -0.4309, 0.2472, -0.4131, 0, 0.4175, 0.3024]
      - [-0.0505, -0.2841, 1, -0.0536, 0.272, 0.7658, -0.1436, 0.0769, 0, -0.0576, -0.5455]
      - [1, 0.4164, -0.0536, 1, 0.617, -0.1626, 0.7961, -0.9351, 0, 1, 0.3839]
      - [0.6193, -0.323, 0.272, 0.617, 1, 0.3289, 0.5785, -0.5678, 0, 0.6146, -0.061]
      - [-0.1594, -0.4309, 0.7658, -0.1626, 0.3289, 1, -0.1158, 0.1758, 0, -0.168, -0.7435]
      - [0.7959, 0.2472, -0.1436, 0.7961, 0.5785, -0.1158, 1, -0.862, 0, 0.7945, 0.1102]
      - [-0.9348, -0.4131, 0.0769, -0.9351, -0.5678, 0.1758, -0.862, 1, 0, -0.9335, -0.1746]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9999, 0.4175, -0.0576, 1, 0.6146, -0.168, 0.7945, -0.9335, 0, 1, 0.3908]
      - [0.3818, 0.3024, -0.5455, 0.3839, -0.061, -0.7435, 0.1102, -0.1746, 0, 0.3908, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.023383052684654168, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.022359249154179126, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2353.581492198603, sigma: 18.373347227989914, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 94476.92801863102, posterior_over_prior_sigma: 0.04107692522549175}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 41.5436, rmse: 0.009779876371660902, white: false, lags_outside: 20}, q_motor: {fit_percent: 40.5508, rmse: 2.610707851601141, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 406119
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000, initial_cost: 894809070.1715006, final_cost: 648227356.0594335, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 119, initial_cost: 48357292817.45473, final_cost: 1245052514.188742, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 81, initial_cost: 9289.229975535873, final_cost: 7379.47206159923, weights: residuals}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
