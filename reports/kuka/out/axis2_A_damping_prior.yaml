# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 18.66405582354439  # kg m^2
    b_load: 8.818022790890916  # N m s/rad
    g_load: 116.62276086278061  # N m
    k_s: 338100.39695386356  # N m/rad
    k_d: 108.32393868161516  # N m s/rad
    J_motor: 0.027616581560714157  # kg m^2
    b_motor: 0.031679931820514144  # N m s/rad
    tau_c_motor: 1.6995675405570108  # N m
  uncertainty:  # 1-sigma
    J_load: 32.33037292414305
    b_load: 22.63828777369973
    g_load: 185.2525641041922
    k_s: 582160.5390679943
    k_d: 189.1684512449946
    J_motor: 0.000758962337508483
    b_motor: 0.002000203582994449
    tau_c_motor: 0.16784895651420373
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [1045.2530134141618, 491.75874347967175, 5884.479633307293, 18819895.275010433, 5839.115447960773, 0.013501710884736295, -0.005799471477520526, -0.03509775455816011]
    - [491.75874347967175, 512.4920733248426, 2724.2259662379656, 8862796.809395336, 2409.477521507046, 0.006942489108669952, -0.004763958150715344, 0.4324707336499899]
    - [5884.479633307293, 2724.2259662379656, 34318.512507177846, 105853674.0512898, 32549.205529562783, 0.07622204590095617, -0.008617053376555706, -2.405188584174202]
    - [18819895.275010433, 8862796.809395336, 105853674.0512898, 338910893247.9378, 105443420.6210285, 245.09172949196818, -111.00187517087937, -65.73640368335526]
    - [5839.115447960773, 2409.477521507046, 32549.205529562783, 105443420.6210285, 35784.7029464299, 0.08558380822022349, -0.07460978988767165, 2.9816610221646003]
    - [0.013501710884736295, 0.006942489108669952, 0.07622204590095617, 245.09172949196818, 0.08558380822022349, 5.760238297563405e-07, 4.7661204966735145e-08, -1.492689572187814e-05]
    - [-0.005799471477520526, -0.004763958150715344, -0.008617053376555706, -111.00187517087937, -0.07460978988767165, 4.7661204966735145e-08, 4.000814373423832e-06, -0.0003081995871741139]
    - [-0.03509775455816011, 0.4324707336499899, -2.405188584174202, -65.73640368335526, 2.9816610221646003, -1.492689572187814e-05, -0.0003081995871741139, 0.028173272202907055]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_damping_prior.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_damping_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_damping_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5200, iterations: 1286, initial_cost: 505595117.0655132, final_cost: 5627.660594249364, measurement_residuals: 5002, residual_rms_sigma: 221.3653, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 65, bandwidth_s: 0.26, score_rho: 0.9147, sigma_over_white: {J_load: 5.018, b_load: 1.177, g_load: 6.171, k_s: 5.043, k_d: 3.663, J_motor: 6.02, b_motor: 3.949, tau_c_motor: 5.643, q_load_offset: 5.035, tau_load_bias: 6.571}}
    noise_sigma: {q_load: 0.0005587060468607073, q_motor: 0.09507497694582402, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.6719, 0.9825, 0.9999, 0.9547, 0.5502, -0.0897, -0.0065, 0, 0.9999, -0.814]
      - [0.6719, 1, 0.6496, 0.6725, 0.5626, 0.4041, -0.1052, 0.1138, 0, 0.6724, -0.5354]
      - [0.9825, 0.6496, 1, 0.9815, 0.9288, 0.5421, -0.0233, -0.0774, 0, 0.9806, -0.8777]
      - [0.9999, 0.6725, 0.9815, 1, 0.9575, 0.5547, -0.0953, -0.0007, 0, 1, -0.8106]
      - [0.9547, 0.5626, 0.9288, 0.9575, 1, 0.5961, -0.1972, 0.0939, 0, 0.958, -0.7291]
      - [0.5502, 0.4041, 0.5421, 0.5547, 0.5961, 1, 0.0314, -0.1172, 0, 0.5576, -0.1951]
      - [-0.0897, -0.1052, -0.0233, -0.0953, -0.1972, 0.0314, 1, -0.918, 0, -0.0952, 0.0188]
      - [-0.0065, 0.1138, -0.0774, -0.0007, 0.0939, -0.1172, -0.918, 1, 0, -0.0005, 0.0788]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9999, 0.6724, 0.9806, 1, 0.958, 0.5576, -0.0952, -0.0005, 0, 1, -0.8066]
      - [-0.814, -0.5354, -0.8777, -0.8106, -0.7291, -0.1951, 0.0188, 0.0788, 0, -0.8066, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005209661318405986, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.008791264990741699, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1750.7373832987805, sigma: 45.555519134616674, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 582160.5390679943, posterior_over_prior_sigma: 0.2531132778556497}
      k_d: {mean: 2000, sigma: 2000, posterior_sigma: 189.1684512449946, posterior_over_prior_sigma: 0.0945842256224973}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 64.8634, rmse: 0.008859186793471654, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.2013, rmse: 2.361856381931711, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 154285
      non_finite_evaluations: 2
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 153, initial_cost: 505595117.0655132, final_cost: 91874179.41080633, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 25209474881.5146, final_cost: 531790445.85919964, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 133, initial_cost: 10594.827584065617, final_cost: 5627.660594249364, weights: residuals}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
