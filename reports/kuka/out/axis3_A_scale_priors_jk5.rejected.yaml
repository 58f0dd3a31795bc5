# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 451.0281851107423  # kg m^2
    b_load: 5.365166661907819e-13  # N m s/rad
    g_load: 0  # N m
    k_s: 1250521.3709806867  # N m/rad
    k_d: 14589.086315545883  # N m s/rad
    J_motor: 0.06501205696894881  # kg m^2
    b_motor: 0.0077449508402002735  # N m s/rad
    tau_c_motor: 3.1004694286824597  # N m
  uncertainty:  # 1-sigma
    J_load: 223.06723496122282
    k_s: 616250.0269896047
    k_d: 8482.42932774984
    J_motor: 0.003897379962635756
    b_motor: 0.0034080252945209617
    tau_c_motor: 0.1896985255504087
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181199432e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 94.23781611917597, b_load: 3.3626190685357624, g_load: 0, k_s: 1222737.1798974904, k_d: -541.4961482736256, J_motor: 0.02159575222623482, b_motor: 0.015249759243381737, tau_c_motor: 2.29574926278648, tau_sensor_offset: 0, q_load_offset: 6.318100922492312e-05, tau_load_bias: -2844.5774246457463}, sigma: {J_load: 9.280970961763503, b_load: 18.10581343650301, g_load: 0, k_s: 33842.16843770431, k_d: 1460.4094210703597, J_motor: 0.00045944144569738996, b_motor: 0.0006399040421841952, tau_c_motor: 0.03741645263846339, tau_sensor_offset: 0, q_load_offset: 6.608875298989026e-05, tau_load_bias: 7.593102637745694}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 4431, initial_cost: 2496713262.9704046, final_cost: 8192.88897952456, measurement_residuals: 5002, residual_rms_sigma: 307.7575, loss: none, rk4_substeps: 1, step_stiffness: 17.002255107722572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 71, bandwidth_s: 0.284, score_rho: 0.8637, sigma_over_white: {J_load: 3.953, k_s: 3.939, k_d: 4.136, J_motor: 2.603, b_motor: 3.494, tau_c_motor: 3.296, q_load_offset: 3.951, tau_load_bias: 4.134}}
    noise_sigma: {q_load: 0.00043735576311040603, q_motor: 0.09563806930663356, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655014003662e-06, q_motor: 0.00023643922605824408}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.9898, 0.9271, -0.7624, 0.1706, -0.2543, 0, 0.9893, 0.1194]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9898, 0, 0, 1, 0.9325, -0.7619, 0.1763, -0.2578, 0, 0.9995, 0.1226]
      - [0.9271, 0, 0, 0.9325, 1, -0.6953, 0.1064, -0.155, 0, 0.9315, 0.067]
      - [-0.7624, 0, 0, -0.7619, -0.6953, 1, -0.0232, 0.0868, 0, -0.7603, -0.0994]
      - [0.1706, 0, 0, 0.1763, 0.1064, -0.0232, 1, -0.5716, 0, 0.1653, -0.2358]
      - [-0.2543, 0, 0, -0.2578, -0.155, 0.0868, -0.5716, 1, 0, -0.2378, 0.5078]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9893, 0, 0, 0.9995, 0.9315, -0.7603, 0.1653, -0.2378, 0, 1, 0.1519]
      - [0.1194, 0, 0, 0.1226, 0.067, -0.0994, -0.2358, 0.5078, 0, 0.1519, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 6.616265200375957e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0011621471625224455, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2921.2896989253395, sigma: 40.34193606710314, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 616250.0269896047, posterior_sigma_log: 0.4927944785992163, posterior_over_prior_sigma: 0.3061904251117821}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 8482.42932774984, posterior_sigma_log: 0.5814229311064605, posterior_over_prior_sigma: 0.2987922805113718}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0011621471625224455, posterior_over_prior_sigma: 0.11621471625224454}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 24.2211, rmse: 0.009323447710322202, white: false, lags_outside: 20}, q_motor: {fit_percent: 21.7467, rmse: 2.350288976975187, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 890860
      non_finite_evaluations: 10
      covariance: schur_complement
      at_zero: [b_load, g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 1812}
        - {stage: 'full segments', termination: converged, iterations: 1472}
        - {stage: 're-solve 1', termination: converged, iterations: 1147}
      equation_error_condition_number: 56.33901949956586
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife was not run: the fit itself has a fault'
