# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 41.57 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv, q_motor 40.57 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
    - 'validation_rejected: the output-error fit''s residual RMS is 345.0412 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 7.12e-06, q_motor 0.000246), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (a start far from the solution, or a prior the data contradict: give initial values or priors); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 4.1901153029233935  # kg m^2
    b_load: 1.8083013652283153  # N m s/rad
    g_load: 0.36342859110486797  # N m
    k_s: 99879.6483684265  # N m/rad
    k_d: 6.471309014024668  # N m s/rad
    J_motor: 0.02451010742353402  # kg m^2
    b_motor: 0.02905047335400556  # N m s/rad
    tau_c_motor: 2.0799840404966177  # N m
  uncertainty:  # 1-sigma
    J_load: 21.497945719319226
    b_load: 10.857366323804007
    g_load: 20.71018961132703
    k_s: 511182.29219047405
    k_d: 34.49389374159194
    J_motor: 0.0012680882464487485
    b_motor: 0.001663995902244979
    tau_c_motor: 0.09005941075268402
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [462.1616701507959, 191.927940388005, 170.7522062374039, 10989362.31850342, 729.4562545782773, -0.0011038747117091078, -0.01308104167802381, 0.6987711934919034]
    - [191.927940388005, 117.88240348927333, 7.1187361667686595, 4564949.8676381605, 269.18757640537154, -0.005131549101796152, -0.003363159758634279, 0.1405636555201417]
    - [170.7522062374039, 7.1187361667686595, 428.91195373711804, 4054060.4785451386, 339.0342353884146, 0.018228388818579345, -0.01661604294751988, 0.8234286458818599]
    - [10989362.31850342, 4564949.8676381605, 4054060.4785451386, 261307335849.10718, 17342953.93239165, -26.665086452505516, -310.70991657071113, 16594.437831286912]
    - [729.4562545782773, 269.18757640537154, 339.0342353884146, 17342953.93239165, 1189.8287054562354, 0.003502742775361356, -0.02391847460782451, 1.3246280916393063]
    - [-0.0011038747117091078, -0.005131549101796152, 0.018228388818579345, -26.665086452505516, 0.003502742775361356, 1.6080478007814617e-06, -7.989011429386186e-07, 5.8478134314047526e-05]
    - [-0.01308104167802381, -0.003363159758634279, -0.01661604294751988, -310.70991657071113, -0.02391847460782451, -7.989011429386186e-07, 2.7688823626880813e-06, -0.0001242329234452584]
    - [0.6987711934919034, 0.1405636555201417, 0.8234286458818599, 16594.437831286912, 1.3246280916393063, 5.8478134314047526e-05, -0.0001242329234452584, 0.008110697465120659]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_damping_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_damping_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_damping_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5200, iterations: 761, initial_cost: 894809070.6683481, final_cost: 7628.082198810089, measurement_residuals: 5002, residual_rms_sigma: 345.0412, loss: none, rk4_substeps: 1, step_stiffness: 60.042826970651284}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 44, bandwidth_s: 0.176, score_rho: 0.855, sigma_over_white: {J_load: 5.359, b_load: 1.28, g_load: 1.519, k_s: 5.358, k_d: 3.422, J_motor: 8.239, b_motor: 3.346, tau_c_motor: 4.58, q_load_offset: 5.356, tau_load_bias: 5.018}}
    noise_sigma: {q_load: 0.0005296586965279999, q_motor: 0.11707422660126904, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.8223, 0.3835, 1, 0.9837, -0.0405, -0.3657, 0.3609, 0, 1, -0.4278]
      - [0.8223, 1, 0.0317, 0.8225, 0.7188, -0.3727, -0.1862, 0.1438, 0, 0.8228, -0.1661]
      - [0.3835, 0.0317, 1, 0.3829, 0.4746, 0.6941, -0.4822, 0.4415, 0, 0.3824, -0.5844]
      - [1, 0.8225, 0.3829, 1, 0.9836, -0.0411, -0.3653, 0.3605, 0, 1, -0.4273]
      - [0.9837, 0.7188, 0.4746, 0.9836, 1, 0.0801, -0.4167, 0.4264, 0, 0.9835, -0.5054]
      - [-0.0405, -0.3727, 0.6941, -0.0411, 0.0801, 1, -0.3786, 0.5121, 0, -0.042, -0.6134]
      - [-0.3657, -0.1862, -0.4822, -0.3653, -0.4167, -0.3786, 1, -0.829, 0, -0.3645, 0.7519]
      - [0.3609, 0.1438, 0.4415, 0.3605, 0.4264, 0.5121, -0.829, 1, 0, 0.3594, -0.9122]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [1, 0.8228, 0.3824, 1, 0.9835, -0.042, -0.3645, 0.3594, 0, 1, -0.4261]
      - [-0.4278, -0.1661, -0.5844, -0.4273, -0.5054, -0.6134, 0.7519, -0.9122, 0, -0.4261, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.023362838482518702, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.12053000466456056, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2353.582819868852, sigma: 16.86964884510135, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 511182.29219047405, posterior_over_prior_sigma: 0.2222531705175974}
      k_d: {mean: 2000, sigma: 2000, posterior_sigma: 34.49389374159194, posterior_over_prior_sigma: 0.01724694687079597}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 41.5703, rmse: 0.009775425162298151, white: false, lags_outside: 20}, q_motor: {fit_percent: 40.5682, rmse: 2.609943325496779, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 256297
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 640, initial_cost: 894809070.6683481, final_cost: 348902917.6801875, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 79, initial_cost: 47038254005.226494, final_cost: 1370896284.3147864, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 42, initial_cost: 8515.851645613855, final_cost: 7628.082198810089, weights: residuals}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
