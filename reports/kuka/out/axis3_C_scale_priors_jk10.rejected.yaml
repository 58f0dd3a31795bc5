# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 78.51179284496001  # kg m^2
    b_load: 6.328802908415496e-32  # N m s/rad
    g_load: 0  # N m
    k_s: 975899.7634029966  # N m/rad
    k_d: 38024.58117636798  # N m s/rad
    J_motor: 0.02783422811353755  # kg m^2
    b_motor: 0.0005167414690804333  # N m s/rad
    tau_c_motor: 2.709471491122071  # N m
  uncertainty:  # 1-sigma
    J_load: 111.37500269083576
    b_load: 44.24092997368041
    k_s: 913680.5166281743
    k_d: 35927.914525662585
    J_motor: 0.001902365513147494
    b_motor: 0.002710697304407549
    tau_c_motor: 0.13723008389664318
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 72.12558187350866, b_load: 14.420402788776997, g_load: 0, k_s: 988669.3956763484, k_d: 21.79104448659791, J_motor: 0.020525136015284665, b_motor: 0.01298625129861942, tau_c_motor: 1.9153369935680413, tau_sensor_offset: 0, q_load_offset: -0.0003455647941023566, tau_load_bias: -2861.266922378062}, sigma: {J_load: 5.144559393910953, b_load: 12.429977378400395, g_load: 0, k_s: 36363.353311286344, k_d: 815.0243124415514, J_motor: 0.0001948265650893255, b_motor: 0.0005585917205484943, tau_c_motor: 0.024789303274290762, tau_sensor_offset: 0, q_load_offset: 9.378311702893355e-05, tau_load_bias: 4.586635051628674}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 5982, initial_cost: 7561186799.79262, final_cost: 7610.668925808061, measurement_residuals: 5002, residual_rms_sigma: 346.2715, loss: none, rk4_substeps: 1, step_stiffness: 14.922400345910779}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 130, bandwidth_s: 0.52, score_rho: 0.875, sigma_over_white: {J_load: 5.127, b_load: 0.892, k_s: 3.206, k_d: 4.975, J_motor: 4.91, b_motor: 3.169, tau_c_motor: 10.012, q_load_offset: 3.222, tau_load_bias: 4.827}}
    noise_sigma: {q_load: 0.0003130287568391687, q_motor: 0.07532221648987528, tau_load: 1}
    data_noise_sigma: {q_load: 8.588040516141045e-07, q_motor: 0.00023069091078782163}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.2844, 0, 0.9351, 0.9804, -0.9136, -0.5607, 0.606, 0, 0.9356, 0.664]
      - [0.2844, 1, 0, 0.3644, 0.2831, -0.3349, -0.3164, 0.2727, 0, 0.3651, 0.2489]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9351, 0.3644, 0, 1, 0.9544, -0.9119, -0.508, 0.5216, 0, 1, 0.7114]
      - [0.9804, 0.2831, 0, 0.9544, 1, -0.9458, -0.5421, 0.5861, 0, 0.9549, 0.7738]
      - [-0.9136, -0.3349, 0, -0.9119, -0.9458, 1, 0.4134, -0.4325, 0, -0.9119, -0.7144]
      - [-0.5607, -0.3164, 0, -0.508, -0.5421, 0.4134, 1, -0.8737, 0, -0.5104, -0.6183]
      - [0.606, 0.2727, 0, 0.5216, 0.5861, -0.4325, -0.8737, 1, 0, 0.5245, 0.7017]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9356, 0.3651, 0, 1, 0.9549, -0.9119, -0.5104, 0.5245, 0, 1, 0.713]
      - [0.664, 0.2489, 0, 0.7114, 0.7738, -0.7144, -0.6183, 0.7017, 0, 0.713, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0003977842764911245, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0027780111020366907, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2881.5801910451273, sigma: 6.481438571267072, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 913680.5166281743, posterior_sigma_log: 0.9362442239376495, posterior_over_prior_sigma: 0.5817212436121141}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 35927.914525662585, posterior_sigma_log: 0.9448602302552523, posterior_over_prior_sigma: 0.48556210609927514}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0027780111020366907, posterior_over_prior_sigma: 0.27780111020366904}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 64.296, rmse: 0.006504880324526012, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.7567, rmse: 1.6383496813219758, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 2166584
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 5000}
        - {stage: 'full segments', termination: converged, iterations: 491}
        - {stage: 're-solve 1', termination: converged, iterations: 491}
      equation_error_condition_number: 116.65580070697906
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife was not run: the fit itself has a fault'
