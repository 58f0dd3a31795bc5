# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 23.39 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv, q_motor 21.18 % on reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 2373.8410215117756  # kg m^2
    b_load: 4.476854232282919e-12  # N m s/rad
    g_load: 0  # N m
    k_s: 1222061.2729462502  # N m/rad
    k_d: 23432.470835533233  # N m s/rad
    J_motor: 0.03668349897531546  # kg m^2
    b_motor: 0.011984209547927942  # N m s/rad
    tau_c_motor: 2.7155370600862554  # N m
  uncertainty:  # 1-sigma
    J_load: 482.7870908092432
    k_s: 301322.4587781298
    k_d: 3241.7278132044967
    J_motor: 0.005436747815785685
    b_motor: 0.0036659520002052743
    tau_c_motor: 0.22882201414547135
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_damping_prior.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_damping_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_damping_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181199432e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 94.23781611917597, b_load: 3.3626190685357624, g_load: 0, k_s: 1222737.1798974904, k_d: -541.4961482736256, J_motor: 0.02159575222623482, b_motor: 0.015249759243381737, tau_c_motor: 2.29574926278648, tau_sensor_offset: 0, q_load_offset: 6.318100922492312e-05, tau_load_bias: -2844.5774246457463}, sigma: {J_load: 9.280970961763503, b_load: 18.10581343650301, g_load: 0, k_s: 33842.16843770431, k_d: 1460.4094210703597, J_motor: 0.00045944144569738996, b_motor: 0.0006399040421841952, tau_c_motor: 0.03741645263846339, tau_sensor_offset: 0, q_load_offset: 6.608875298989026e-05, tau_load_bias: 7.593102637745694}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5200, iterations: 250, initial_cost: 2523563435.602882, final_cost: 9775.284211664255, measurement_residuals: 5002, residual_rms_sigma: 241.491, loss: none, rk4_substeps: 1, step_stiffness: 17.005164098910857}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 183, bandwidth_s: 0.732, score_rho: 0.958, sigma_over_white: {J_load: 4.444, k_s: 5.332, k_d: 2.334, J_motor: 3.452, b_motor: 5.633, tau_c_motor: 5.778, q_load_offset: 5.384, tau_load_bias: 7.972}}
    noise_sigma: {q_load: 0.0003284139145324094, q_motor: 0.06754713474701508, tau_load: 1}
    data_noise_sigma: {q_load: 1.6843655014003662e-06, q_motor: 0.00023643922605824408}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0, 0.4324, 0.5893, -0.9383, -0.326, 0.4341, 0, 0.404, -0.1006]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.4324, 0, 0, 1, 0.5305, -0.2321, -0.0417, 0.1311, 0, 0.9985, -0.404]
      - [0.5893, 0, 0, 0.5305, 1, -0.4672, -0.3493, 0.4341, 0, 0.5128, -0.1923]
      - [-0.9383, 0, 0, -0.2321, -0.4672, 1, 0.3596, -0.4465, 0, -0.1992, 0.0976]
      - [-0.326, 0, 0, -0.0417, -0.3493, 0.3596, 1, -0.5599, 0, -0.0283, -0.048]
      - [0.4341, 0, 0, 0.1311, 0.4341, -0.4465, -0.5599, 1, 0, 0.1127, 0.2413]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.404, 0, 0, 0.9985, 0.5128, -0.1992, -0.0283, 0.1127, 0, 1, -0.3786]
      - [-0.1006, 0, 0, -0.404, -0.1923, 0.0976, -0.048, 0.2413, 0, -0.3786, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 4.4037464655731465e-05, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0005899614023547094, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2898.700463567408, sigma: 52.12772964588312, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 301322.4587781298, posterior_over_prior_sigma: 0.1310097646861434}
      k_d: {mean: 2000, sigma: 2000, posterior_sigma: 3241.7278132044967, posterior_over_prior_sigma: 1.6208639066022483}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 2.63 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 23.3907, rmse: 0.009425622039044023, white: false, lags_outside: 20}, q_motor: {fit_percent: 21.1794, rmse: 2.3673280890577595, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 33621
      non_finite_evaluations: 15
      covariance: schur_complement
      at_zero: [b_load, g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 51, initial_cost: 2523563435.602882, final_cost: 112825117.75574079, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 151, initial_cost: 43076132534.97471, final_cost: 596410431.2628202, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 48, initial_cost: 9923.93867612803, final_cost: 9775.284211664255, weights: residuals}
      equation_error_condition_number: 56.33901949956586
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 2.63 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00011 rad, 2.73e+03 times the load encoder''s smallest step (4e-08 rad)'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
