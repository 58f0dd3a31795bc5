# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 24.34 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv, q_motor 21.82 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 75.7684571922264  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 0  # N m
    k_s: 1262573.9903185288  # N m/rad
    k_d: 50765.87818898406  # N m s/rad
    J_motor: 0.07167904551638578  # kg m^2
    b_motor: 0.007998862430651458  # N m s/rad
    tau_c_motor: 3.1067333164729996  # N m
  uncertainty:  # 1-sigma
    J_load: 86.65672213443254
    k_s: 1531632.4892198122
    k_d: 59491.83486297903
    J_motor: 0.003924183767567764
    b_motor: 0.004923581285120345
    tau_c_motor: 0.24576006042540807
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 2275, initial_cost: 2496713262.9704046, final_cost: 6724.382324270381, measurement_residuals: 5002, residual_rms_sigma: 264.4783, loss: none, rk4_substeps: 1, step_stiffness: 17.002255107722572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 113, bandwidth_s: 0.452, score_rho: 0.8824, sigma_over_white: {J_load: 1.747, k_s: 1.781, k_d: 1.835, J_motor: 3.304, b_motor: 6.599, tau_c_motor: 6.563, q_load_offset: 1.791, tau_load_bias: 7.503}}
    noise_sigma: {q_load: 0.0003212096851769819, q_motor: 0.07697190655359105, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655014003662e-06, q_motor: 0.00023643922605824408}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.9334, 0.9948, 0.0096, -0.2068, 0.2324, 0, 0.9314, 0.0389]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9334, 0, 0, 1, 0.9114, 0.0453, -0.2307, 0.3518, 0, 0.9998, 0.0814]
      - [0.9948, 0, 0, 0.9114, 1, 0.0055, -0.2291, 0.2546, 0, 0.9097, 0.0579]
      - [0.0096, 0, 0, 0.0453, 0.0055, 1, 0.1399, -0.1552, 0, 0.046, -0.0216]
      - [-0.2068, 0, 0, -0.2307, -0.2291, 0.1399, 1, -0.4721, 0, -0.237, -0.3296]
      - [0.2324, 0, 0, 0.3518, 0.2546, -0.1552, -0.4721, 1, 0, 0.366, 0.7964]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9314, 0, 0, 0.9998, 0.9097, 0.046, -0.237, 0.366, 0, 1, 0.0984]
      - [0.0389, 0, 0, 0.0814, 0.0579, -0.0216, -0.3296, 0.7964, 0, 0.0984, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 8.170361272513093e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0028399433400395514, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2939.2598115886367, sigma: 62.31079061607556, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 1531632.4892198122, posterior_sigma_log: 1.2131031535295638, posterior_over_prior_sigma: 0.7537433685123502}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 59491.83486297903, posterior_sigma_log: 1.1718862548090117, posterior_over_prior_sigma: 0.6022304037922463}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0028399433400395514, posterior_over_prior_sigma: 0.28399433400395513}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0.76 of its prior''s (posterior variance 0.568 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 24.341, rmse: 0.00930869767777702, white: false, lags_outside: 20}, q_motor: {fit_percent: 21.8236, rmse: 2.3479780440616054, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 482665
      non_finite_evaluations: 9
      covariance: schur_complement
      at_zero: [b_load, g_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000, initial_cost: 2496713262.9704046, final_cost: 104087890.34340686, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 43274521021.47971, final_cost: 628155043.5247841, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 275, initial_cost: 6817.909964639891, final_cost: 6724.382324270381, weights: residuals}
      equation_error_condition_number: 56.33901949956586
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_s is not identifiable from this log: the data''s information on it is 0.76 of its prior''s (posterior variance 0.568 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
