# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 26.643845060340144  # kg m^2
    b_load: 6.968819258825839e-64  # N m s/rad
    g_load: 425.210479022161  # N m
    k_s: 364717.5283762368  # N m/rad
    k_d: 87.55770618584934  # N m s/rad
    J_motor: 0.0466290632830708  # kg m^2
    b_motor: 0.0316487268299511  # N m s/rad
    tau_c_motor: 1.9342970670683275  # N m
  uncertainty:  # 1-sigma
    J_load: 27.149446203574893
    g_load: 1030.0170835995702
    k_s: 367593.4113626547
    k_d: 879.7549158216933
    J_motor: 0.007132611691608481
    b_motor: 0.012074814014885998
    tau_c_motor: 0.30334301478715847
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.6765625156556133, b_load: 0.2235162609319683, g_load: -7.2780523885575, k_s: 18070.72905568065, k_d: -2.0461023188172067, J_motor: 0.040921996786258644, b_motor: 0.0340916375703502, tau_c_motor: 1.7145277801043086, tau_sensor_offset: 0, q_load_offset: -0.10728917852229834, tau_load_bias: -1938.2288741342231}, sigma: {J_load: 0.6548382357408009, b_load: 2.9882177512342083, g_load: 5.121398928353395, k_s: 8387.34477136905, k_d: 103.78259764736787, J_motor: 0.00021314234504044724, b_motor: 0.0004503939202071418, tau_c_motor: 0.022005281028375387, tau_sensor_offset: 0, q_load_offset: 0.00024323902761011436, tau_load_bias: 4.413349561182997}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1298, initial_cost: 477247224.42195415, final_cost: 6536.372762374925, measurement_residuals: 5002, residual_rms_sigma: 127.0187, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 224, bandwidth_s: 0.896, score_rho: 0.9544, sigma_over_white: {J_load: 12.034, g_load: 33.337, k_s: 12.028, k_d: 31.338, J_motor: 35.651, b_motor: 41.444, tau_c_motor: 25.254, q_load_offset: 12.025, tau_load_bias: 34.601}}
    noise_sigma: {q_load: 0.00031749207790529745, q_motor: 0.04060775439313936, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.701, 0.9999, 0.929, 0.4432, -0.2372, 0.465, 0, 0.9999, 0.6194]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.701, 0, 1, 0.6989, 0.7591, 0.9195, -0.7205, 0.8647, 0, 0.7081, 0.9546]
      - [0.9999, 0, 0.6989, 1, 0.9255, 0.44, -0.2347, 0.4645, 0, 0.9999, 0.6181]
      - [0.929, 0, 0.7591, 0.9255, 1, 0.5655, -0.3569, 0.5134, 0, 0.928, 0.6718]
      - [0.4432, 0, 0.9195, 0.44, 0.5655, 1, -0.8012, 0.8827, 0, 0.451, 0.8846]
      - [-0.2372, 0, -0.7205, -0.2347, -0.3569, -0.8012, 1, -0.8585, 0, -0.2476, -0.7973]
      - [0.465, 0, 0.8647, 0.4645, 0.5134, 0.8827, -0.8585, 1, 0, 0.4739, 0.8697]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9999, 0, 0.7081, 0.9999, 0.928, 0.451, -0.2476, 0.4739, 0, 1, 0.629]
      - [0.6194, 0, 0.9546, 0.6181, 0.6718, 0.8846, -0.7973, 0.8697, 0, 0.629, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.005323379142845734, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0052978180346701775, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1899.8374340523028, sigma: 101.21691558052028, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 367593.4113626547, posterior_sigma_log: 1.0078852338115518, posterior_over_prior_sigma: 0.6262343057938996}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 879.7549158216933, posterior_sigma_log: 10.047715434142736, posterior_over_prior_sigma: 5.163504306208912}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0052978180346701775, posterior_over_prior_sigma: 0.5297818034670178}
    not_identifiable: []
    jackknife:
      blocks: 10
      t_quantile: 2.262157162798246
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [21.673265861308323, 27.766201149284008, 23.896504319955085, 26.848755327553757, 27.7751666671549, 27.62976762773724, 25.103198978166457, 24.99554237452272, 23.16837457039642, 53.91705768563628]
        g_load: [281.9952835715374, 400.54640720820777, 626.8282152641107, 403.6288226027822, -111.19113899728234, 526.2605621560125, 1137.326492742913, 415.74088741643254, 418.3584424757027, 557.5741912522882]
        k_s: [364861.8112626732, 368529.29010187235, 364732.42977898783, 371598.09452381363, 363999.4772267443, 366171.681330486, 395284.2303773981, 364888.56952174834, 364792.3665177086, 850864.8698725752]
        k_d: [6496.635587308374, 122.98007641240139, 175.30014444584288, 56.28006832455866, 80.12532711119299, 1593.0356260512817, 7683.2621700878935, 123.92431824614935, 62.454000883352016, 35880.736386398]
        J_motor: [0.04480024170761408, 0.04635176433468507, 0.046337662405756624, 0.049089558137130035, 0.0457612874369801, 0.04556531862882861, 0.05222866418178398, 0.04652241640546409, 0.04561818397468468, 0.04809989258686474]
        b_motor: [0.03199945916869701, 0.030425871694639034, 0.03246403307637315, 0.03393043330333872, 0.023302062590154965, 0.028922134042532032, 0.02877213440673569, 0.03156749071845394, 0.03179662569132823, 0.033517490283728656]
        tau_c_motor: [1.8670617392759064, 2.0466501152058814, 1.9418076859802602, 2.089145647920171, 2.021449672694657, 1.9892422716602594, 1.8895026492551135, 1.9336856824554882, 1.9322537620233373, 1.7806335426053552]
        q_load_offset: [-0.0053456291031747675, -0.005261040223795501, -0.005380955190576779, -0.005429340071795906, -0.005285661624064897, -0.005385716549763453, -0.005035093679221908, -0.005326667501888969, -0.005324251818405527, -0.0022888449872614327]
        tau_load_bias: [-1915.2024174705657, -1897.9176179265928, -1899.0686174721613, -1972.21982701518, -1910.4060080436764, -1946.486324873574, -1908.8713240802306, -1899.9293287918085, -1898.9081244049362, -1873.4652686682375]
      intervals_95:
        J_load: [5.173206110538063, 137.22524570465563]
        g_load: [-1593.6230048329967, 2444.043962877319]
        k_s: [58693.77118223144, 2266320.1362862904]
        k_d: [2.4519202064041023e-07, 31266726757.681545]
        J_motor: [0.03455017956036281, 0.06293077403137494]
        b_motor: [0.014982859472742038, 0.06685251982634755]
        tau_c_motor: [1.422434943282247, 2.630352383663795]
        q_load_offset: [-0.011873554759337181, 0.0012267964736457125]
        tau_load_bias: [-2098.2225885901225, -1701.452279514483]
      in_p: []
      widened:
        g_load: {interval: [-1593.6230048329967, 2444.043962877319], sigma_factor: 3.6763048337969746}
        k_d: {interval: [2.4519202064041023e-07, 31266726757.681545], sigma_factor: 7.6536993707072565}
        J_motor: {interval: [0.03455017956036281, 0.06293077403137494], sigma_factor: 3.5685342329252085}
        b_motor: {interval: [0.014982859472742038, 0.06685251982634755], sigma_factor: 7.973099192634033}
        tau_c_motor: {interval: [1.422434943282247, 2.630352383663795], sigma_factor: 2.698735892859408}
        tau_load_bias: {interval: [-2098.2225885901225, -1701.452279514483], sigma_factor: 3.0430534474938367}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 76.3128, rmse: 0.003725513762453274, white: false, lags_outside: 20}, q_motor: {fit_percent: 75.9512, rmse: 1.000351528461533, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 134162
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 70}
        - {stage: 'full segments', termination: converged, iterations: 943}
        - {stage: 're-solve 1', termination: converged, iterations: 285}
      equation_error_condition_number: 19.759208331162863
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on the sign of g_load: its jackknife interval [-1.59e+03, 2.44e+03] holds 0; the log''s blocks do not determine whether the link''s gravity pulls it towards q = 0 or away'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [2.45e-07, 3.13e+10] spans more than a factor 100; the log''s blocks do not determine it'
