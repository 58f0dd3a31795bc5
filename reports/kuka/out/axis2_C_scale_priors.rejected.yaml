# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 41.59 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv, q_motor 40.58 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
    - 'validation_rejected: the output-error fit''s residual RMS is 340.7609 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 7.12e-06, q_motor 0.000246), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (a start far from the solution, or a prior the data contradict: give initial values or priors); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.190621289038058  # kg m^2
    b_load: 2.16253156590654  # N m s/rad
    g_load: 0.4176915169925557  # N m
    k_s: 99879.63098282657  # N m/rad
    k_d: 6.699178642365677  # N m s/rad
    J_motor: 0.02451077889757387  # kg m^2
    b_motor: 0.02908114592455993  # N m s/rad
    tau_c_motor: 2.0799828091073604  # N m
  uncertainty:  # 1-sigma
    J_load: 1.7854102915306493
    b_load: 12.056124516833306
    g_load: 51.710318003075905
    k_s: 42402.969363742486
    k_d: 10.972096651064245
    J_motor: 0.0009795798696432382
    b_motor: 0.0018685221404948571
    tau_c_motor: 0.11063293906452125
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [3.1876899091035584, 5.501298222129715, 7.170081062992532, 75693.52923773108, 1.3665781040378138, 0.00012138244024164166, -0.0006083527522629147, 0.03711068399615272]
    - [5.501298222129715, 145.35013836538909, -11.809833884399223, 130913.26573299116, -114.85189188590283, -0.0003471670757655203, -0.003707388403979248, 0.12163659258494715]
    - [7.170081062992532, -11.809833884399223, 2673.9569879792357, 151081.7702146042, 24.73653258822967, 0.035301184209855396, -0.006393515975715883, 0.041102863852658995]
    - [75693.52923773108, 130913.26573299116, 151081.7702146042, 1798011810.862484, 31826.408000827283, 2.513070944070319, -14.20028006039875, 866.416125404456]
    - [1.3665781040378138, -114.85189188590283, 24.73653258822967, 31826.408000827283, 120.38690492029521, 0.0004881297956869378, 0.0015959556551317171, -0.007562114868644993]
    - [0.00012138244024164166, -0.0003471670757655203, 0.035301184209855396, 2.513070944070319, 0.0004881297956869378, 9.595767210102637e-07, -2.5300660371010263e-07, 1.7420466130061442e-05]
    - [-0.0006083527522629147, -0.003707388403979248, -0.006393515975715883, -14.20028006039875, 0.0015959556551317171, -2.5300660371010263e-07, 3.4913749895194823e-06, -0.00018310010265368374]
    - [0.03711068399615272, 0.12163659258494715, 0.041102863852658995, 866.416125404456, -0.007562114868644993, 1.7420466130061442e-05, -0.00018310010265368374, 0.01223964720605407]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1429, initial_cost: 894809076.9724219, final_cost: 2225.0965147659467, measurement_residuals: 5002, residual_rms_sigma: 340.7609, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 43, bandwidth_s: 0.172, score_rho: 0.8628, sigma_over_white: {J_load: 1.046, b_load: 0.895, g_load: 1.158, k_s: 1.045, k_d: 0.921, J_motor: 3.367, b_motor: 1.677, tau_c_motor: 1.997, q_load_offset: 1.044, tau_load_bias: 1.854}}
    noise_sigma: {q_load: 0.0023304151297666442, q_motor: 0.19380793663943496, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.2556, 0.0777, 0.9998, 0.0698, 0.0694, -0.1824, 0.1879, 0, 0.9996, -0.0635]
      - [0.2556, 1, -0.0189, 0.2561, -0.8682, -0.0294, -0.1646, 0.0912, 0, 0.2564, 0.0038]
      - [0.0777, -0.0189, 1, 0.0689, 0.0436, 0.6969, -0.0662, 0.0072, 0, 0.0628, -0.4346]
      - [0.9998, 0.2561, 0.0689, 1, 0.0684, 0.0605, -0.1792, 0.1847, 0, 0.9999, -0.0562]
      - [0.0698, -0.8682, 0.0436, 0.0684, 1, 0.0454, 0.0778, -0.0062, 0, 0.0679, -0.0363]
      - [0.0694, -0.0294, 0.6969, 0.0605, 0.0454, 1, -0.1382, 0.1607, 0, 0.0509, -0.6485]
      - [-0.1824, -0.1646, -0.0662, -0.1792, 0.0778, -0.1382, 1, -0.8857, 0, -0.1771, 0.1517]
      - [0.1879, 0.0912, 0.0072, 0.1847, -0.0062, 0.1607, -0.8857, 1, 0, 0.1821, -0.1813]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9996, 0.2564, 0.0628, 0.9999, 0.0679, 0.0509, -0.1771, 0.1821, 0, 1, -0.041]
      - [-0.0635, 0.0038, -0.4346, -0.0562, -0.0363, -0.6485, 0.1517, -0.1813, 0, -0.041, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.02335513107851354, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.009997069718897187, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2353.5824125629874, sigma: 15.6959213633926, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 42402.969363742486, posterior_sigma_log: 0.4245407091164895, posterior_over_prior_sigma: 0.2637819737167852}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 10.972096651064245, posterior_sigma_log: 1.63782714819345, posterior_over_prior_sigma: 0.8416766565447901}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.009997069718897187, posterior_over_prior_sigma: 0.9997069718897187}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0.412 of its prior''s (posterior variance 0.708 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 7.4e-05 rad, 3.04e+04 times the load encoder''s smallest step (2.4e-09 rad)'}
      - {parameter: q_load_offset, decided_by: prior, reason: 'the data''s information on it is 0.000586 of its prior''s (posterior variance 0.999 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 41.5875, rmse: 0.009772538666163223, white: false, lags_outside: 20}, q_motor: {fit_percent: 40.5815, rmse: 2.6093606285800526, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 364583
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 832, initial_cost: 894809076.9724219, final_cost: 278805236.8514493, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 549, initial_cost: 46637330187.17905, final_cost: 2162713941.7145987, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 48, initial_cost: 5082.315130699747, final_cost: 2225.0965147659467, weights: residuals}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0.412 of its prior''s (posterior variance 0.708 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 7.4e-05 rad, 3.04e+04 times the load encoder''s smallest step (2.4e-09 rad)'
      - 'q_load_offset is not identifiable from this log: the data''s information on it is 0.000586 of its prior''s (posterior variance 0.999 of the prior''s, above one half): the prior on q_load_offset decides it, not the log'
