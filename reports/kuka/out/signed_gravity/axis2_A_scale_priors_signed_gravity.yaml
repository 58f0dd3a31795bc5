# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 557.07578022793  # kg m^2
    b_load: 28.11065981746478  # N m s/rad
    g_load: 2055.825796686887  # N m
    k_s: 1977126.3931292787  # N m/rad
    k_d: 67804.91505696393  # N m s/rad
    J_motor: 0.03102692426417585  # kg m^2
    b_motor: 0.021672921585574996  # N m s/rad
    tau_c_motor: 2.5370783989218237  # N m
  uncertainty:  # 1-sigma
    J_load: 11.432970047260842
    b_load: 187.63021237934106
    g_load: 98.37522286481395
    k_s: 448316.7469908946
    k_d: 20755.163701268393
    J_motor: 0.0003528382304981577
    b_motor: 0.0035581246803707647
    tau_c_motor: 0.15683280180700063
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [130.71280410156356, 123.98588617408423, 403.1179329490813, 1000935.1526308873, 60906.61940663026, 0.00017336675953128877, -0.0015773556136655853, -0.0779262514953101]
    - [123.98588617408423, 35205.09659751663, -1617.8873118135045, 27589456.45679204, 1268532.7305051524, 0.0116578390389117, -0.5665829849768315, 1.6478768552212693]
    - [403.1179329490813, -1617.8873118135045, 9677.684473701815, -1424429.069592152, -728544.7627013426, 0.011582318524670586, 0.09229954384851372, -6.544901681031875]
    - [1000935.1526308873, 27589456.45679204, -1424429.069592152, 200987905632.4978, 7233013884.087388, 40.23666581164799, -718.5459930192616, 25265.965176382797]
    - [60906.61940663026, 1268532.7305051524, -728544.7627013426, 7233013884.087388, 430776820.26644915, 1.0998484944183144, -40.68006771871087, 1833.423224950554]
    - [0.00017336675953128877, 0.0116578390389117, 0.011582318524670586, 40.23666581164799, 1.0998484944183144, 1.2449481690107105e-07, -3.2282451435496355e-07, 1.2250302543714088e-05]
    - [-0.0015773556136655853, -0.5665829849768315, 0.09229954384851372, -718.5459930192616, -40.68006771871087, -3.2282451435496355e-07, 1.2660251241063556e-05, -0.00030404307098245927]
    - [-0.0779262514953101, 1.6478768552212693, -6.544901681031875, 25265.965176382797, 1833.423224950554, 1.2250302543714088e-05, -0.00030404307098245927, 0.02459652772263394]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1280, initial_cost: 505595117.5189242, final_cost: 20062.70553348139, measurement_residuals: 5002, residual_rms_sigma: 178.0551, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 71, bandwidth_s: 0.284, score_rho: 0.8988, sigma_over_white: {J_load: 1.823, b_load: 1.99, g_load: 3.144, k_s: 4.663, k_d: 5.322, J_motor: 2.114, b_motor: 2.595, tau_c_motor: 5.482, q_load_offset: 4.681, tau_load_bias: 4.685}}
    noise_sigma: {q_load: 0.0004932383001221039, q_motor: 0.06695647323472204, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.0578, 0.3584, 0.1953, 0.2567, 0.043, -0.0388, -0.0435, 0, 0.1645, -0.2722]
      - [0.0578, 1, -0.0877, 0.328, 0.3257, 0.1761, -0.8487, 0.056, 0, 0.3055, 0.0697]
      - [0.3584, -0.0877, 1, -0.0323, -0.3568, 0.3337, 0.2637, -0.4242, 0, -0.0831, -0.8929]
      - [0.1953, 0.328, -0.0323, 1, 0.7773, 0.2544, -0.4505, 0.3593, 0, 0.9884, 0.2057]
      - [0.2567, 0.3257, -0.3568, 0.7773, 1, 0.1502, -0.5509, 0.5632, 0, 0.7858, 0.478]
      - [0.043, 0.1761, 0.3337, 0.2544, 0.1502, 1, -0.2571, 0.2214, 0, 0.2174, -0.2047]
      - [-0.0388, -0.8487, 0.2637, -0.4505, -0.5509, -0.2571, 1, -0.5449, 0, -0.4302, -0.2695]
      - [-0.0435, 0.056, -0.4242, 0.3593, 0.5632, 0.2214, -0.5449, 1, 0, 0.363, 0.4653]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1645, 0.3055, -0.0831, 0.9884, 0.7858, 0.2174, -0.4302, 0.363, 0, 1, 0.2902]
      - [-0.2722, 0.0697, -0.8929, 0.2057, 0.478, -0.2047, -0.2695, 0.4653, 0, 0.2902, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0009952856627593971, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00020770366438706053, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2095.02365595191, sigma: 32.31215695786676, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 448316.7469908946, posterior_sigma_log: 0.22675168797950515, posterior_over_prior_sigma: 0.14088874521202735}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 20755.163701268393, posterior_sigma_log: 0.3061011680913053, posterior_over_prior_sigma: 0.1573048828795662}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00020770366438706053, posterior_over_prior_sigma: 0.020770366438706053}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 74.3057, rmse: 0.006478450642110707, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.8128, rmse: 1.727726505180363, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 156806
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: []
      solves:
        - {stage: 'short segments', termination: converged, iterations: 164}
        - {stage: 'full segments', termination: converged, iterations: 335}
        - {stage: 're-solve 1', termination: converged, iterations: 781}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
