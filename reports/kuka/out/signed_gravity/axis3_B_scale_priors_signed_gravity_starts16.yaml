# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 139.95768495571525  # kg m^2
    b_load: 2.511413506775101e-17  # N m s/rad
    g_load: -340.4612711393467  # N m
    k_s: 1805965.5787945257  # N m/rad
    k_d: 1501.615487721586  # N m s/rad
    J_motor: 0.06937735799117524  # kg m^2
    b_motor: 0.012780547426678059  # N m s/rad
    tau_c_motor: 2.529264422020222  # N m
  uncertainty:  # 1-sigma
    J_load: 350.32167131053706
    g_load: 307.6189808777025
    k_s: 4919212.429271088
    k_d: 4763.107815211486
    J_motor: 0.006265884610947287
    b_motor: 0.24664686282589363
    tau_c_motor: 0.38769702493514147
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (39.53125000000435 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 2.277468356812124e-05, tau_motor: 0.0003060253466232285}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.0019831786953240695, applied: false, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 149.58607833614317, b_load: 0, g_load: -1141.290164050235, k_s: 2113100.2986816554, k_d: -124.52209343913091, J_motor: 0.03494745599126824, b_motor: 0.01588519058668694, tau_c_motor: 2.0083505877188794, tau_sensor_offset: 0, q_load_offset: 0.0011139316916431482, tau_load_bias: -2901.375206300013}, sigma: {J_load: 10.38039916645851, b_load: 0, g_load: 30.044898450473323, k_s: 43136.71005821584, k_d: 1444.424118309741, J_motor: 0.0005642379677438273, b_motor: 0.0006307326006843692, tau_c_motor: 0.03207295821188468, tau_sensor_offset: 0, q_load_offset: 4.8774614594502567e-05, tau_load_bias: 8.76650618516007}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 526, initial_cost: 66741583041.28363, final_cost: 262542968.7024575, measurement_residuals: 5002, residual_rms_sigma: 203.1742, loss: none, rk4_substeps: 1, step_stiffness: 6.165258710417019}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 117, bandwidth_s: 0.468, score_rho: 0.9436, sigma_over_white: {J_load: 20.785, g_load: 9.087, k_s: 23.446, k_d: 19.969, J_motor: 7.838, b_motor: 417.881, tau_c_motor: 12.531, q_load_offset: 73.711, tau_load_bias: 14.664}}
    noise_sigma: {q_load: 0.0002229886442809858, q_motor: 0.04827299438909645, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194153076e-06, q_motor: 0.0002473106487300571}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, -0.6712, 0.9999, 0.9736, -0.7737, -0.359, 0.3994, 0, 0.9997, -0.3818]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [-0.6712, 0, 1, -0.6705, -0.6932, 0.8251, 0.0918, -0.0848, 0, -0.6621, 0.7758]
      - [0.9999, 0, -0.6705, 1, 0.9759, -0.7688, -0.3646, 0.4062, 0, 0.9998, -0.3855]
      - [0.9736, 0, -0.6932, 0.9759, 1, -0.7169, -0.4387, 0.4688, 0, 0.974, -0.4847]
      - [-0.7737, 0, 0.8251, -0.7688, -0.7169, 1, 0.109, -0.051, 0, -0.7645, 0.474]
      - [-0.359, 0, 0.0918, -0.3646, -0.4387, 0.109, 1, -0.8024, 0, -0.3665, 0.1495]
      - [0.3994, 0, -0.0848, 0.4062, 0.4688, -0.051, -0.8024, 1, 0, 0.4118, -0.0251]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9997, 0, -0.6621, 0.9998, 0.974, -0.7645, -0.3665, 0.4118, 0, 1, -0.3705]
      - [-0.3818, 0, 0.7758, -0.3855, -0.4847, 0.474, 0.1495, -0.0251, 0, -0.3705, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.0008913416901613105, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.012865108630403015, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2770.0095926261124, sigma: 123.44100754136527, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 4919212.429271088, posterior_sigma_log: 2.723868321208337, posterior_over_prior_sigma: 1.692434545106982}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 4763.107815211486, posterior_sigma_log: 3.1719890039484007, posterior_over_prior_sigma: 1.6300798911441599}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.012865108630403015, posterior_over_prior_sigma: 1.2865108630403015}
    not_identifiable:
      - {parameter: k_s, decided_by: prior, reason: 'the data''s information on it is 0.904 of its prior''s (posterior variance 0.525 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00015 rad, 1.43e+05 times the load encoder''s smallest step (1.1e-09 rad)'}
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 6
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 126.06370501408237, degrees_of_freedom: 3.336692139032209, threshold: 8.390764599433034}
      records:
        - {start: 1, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 2, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 3, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 4, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 5, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 262542968.7024594, statistic: 0, in_set: true, same_as_best: true}
        - {start: 7, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 315510885.55446845, statistic: 20.659605029517344, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 279879630.5341647, statistic: 7.757686394940927, in_set: true, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 359068211.65654236, statistic: 39.90494849144579, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 377913656.8822379, statistic: 48.14847233968855, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 15, outcome: plant, objective: 362017160.61153543, statistic: 34.29722897566267, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 396559696.30042654, statistic: 51.70722339222966, in_set: false, same_as_best: false}
      widened:
        J_load: {interval: [1.0359862715682318, 1467.1229777053175], sigma_factor: 2.087903840996872}
        g_load: {interval: [-731.9437982294351, 262.4719313809502], sigma_factor: 1.5401280026516975}
        k_s: {interval: [8671.733948586267, 28441362.136140022], sigma_factor: 2.335184804655802}
        k_d: {interval: [101.37994611257706, 752679.8475411889], sigma_factor: 2.3065403509895748}
        J_motor: {interval: [0.05916168988594674, 0.08281257289666567], sigma_factor: 1.111327659309612}
        b_motor: {interval: [4.777897485117221e-19, 0.023073139318418798], sigma_factor: 64.02981702111855}
        tau_c_motor: {interval: [2.0647257736367135, 3.415644264498325], sigma_factor: 1.4804907550779665}
        q_load_offset: {interval: [-0.024324271225428597, 0.018631336077561355], sigma_factor: 7.308010790795236}
        tau_load_bias: {interval: [-2888.0371742064253, -2528.065217845037], sigma_factor: 2.049896910040831}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 56.3999, rmse: 0.005060558503776999, white: false, lags_outside: 20}, q_motor: {fit_percent: 56.6023, rmse: 1.2771298462880127, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 116986
      non_finite_evaluations: 8
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 241}
        - {stage: 'full segments', termination: converged, iterations: 285}
      equation_error_condition_number: 80.90886173156235
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'k_s is not identifiable from this log: the data''s information on it is 0.904 of its prior''s (posterior variance 0.525 of the prior''s, in log units, above one half): the prior on k_s decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 0.00015 rad, 1.43e+05 times the load encoder''s smallest step (1.1e-09 rad)'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
