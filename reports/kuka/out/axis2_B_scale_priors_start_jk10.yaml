# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 5.42673466826193  # kg m^2
    b_load: 8.073714223022179e-206  # N m s/rad
    g_load: 1163.7724750081377  # N m
    k_s: 403067.0633881272  # N m/rad
    k_d: 7.421283938361156  # N m s/rad
    J_motor: 0.05183822357670905  # kg m^2
    b_motor: 0.033582015399225604  # N m s/rad
    tau_c_motor: 1.7766301426557953  # N m
  uncertainty:  # 1-sigma
    J_load: 14.952051187705743
    g_load: 2426.4299468628346
    k_s: 939330.8003989534
    k_d: 96.20497626669193
    J_motor: 0.01684063104854225
    b_motor: 0.017697902999273766
    tau_c_motor: 0.6763686541918147
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1226, initial_cost: 3695157472.4067183, final_cost: 7627.562275053009, measurement_residuals: 5002, residual_rms_sigma: 125.6599, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 131, bandwidth_s: 0.524, score_rho: 0.7629, sigma_over_white: {J_load: 67.123, g_load: 67.063, k_s: 57.276, k_d: 14.107, J_motor: 63.373, b_motor: 55.795, tau_c_motor: 56.674, q_load_offset: 24.156, tau_load_bias: 88.365}}
    noise_sigma: {q_load: 0.0005131657739125801, q_motor: 0.04010666097851993, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3792, 1, 0.1685, 0.2341, 0.0802, 0.1333, 0, 0.9994, 0.3697]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3792, 0, 1, 0.3783, 0.1411, 0.9429, -0.4847, 0.6976, 0, 0.3978, 0.8932]
      - [1, 0, 0.3783, 1, 0.1702, 0.2333, 0.0809, 0.1325, 0, 0.9994, 0.3688]
      - [0.1685, 0, 0.1411, 0.1702, 1, 0.1287, -0.0765, 0.1272, 0, 0.1713, 0.1164]
      - [0.2341, 0, 0.9429, 0.2333, 0.1287, 1, -0.4487, 0.6505, 0, 0.2523, 0.802]
      - [0.0802, 0, -0.4847, 0.0809, -0.0765, -0.4487, 1, -0.7755, 0, 0.0577, -0.5872]
      - [0.1333, 0, 0.6976, 0.1325, 0.1272, 0.6505, -0.7755, 1, 0, 0.1504, 0.7818]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9994, 0, 0.3978, 0.9994, 0.1713, 0.2523, 0.0577, 0.1504, 0, 1, 0.3894]
      - [0.3697, 0, 0.8932, 0.3688, 0.1164, 0.802, -0.5872, 0.7818, 0, 0.3894, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004763478293223236, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.004606760059033802, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1840.5444998797893, sigma: 261.31884664728665, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 939330.8003989534, posterior_sigma_log: 2.330457846153605, posterior_over_prior_sigma: 1.4479948733337842}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 96.20497626669193, posterior_sigma_log: 12.963387072336825, posterior_over_prior_sigma: 6.66186312797135}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.004606760059033802, posterior_over_prior_sigma: 0.46067600590338015}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 2.67 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'}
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
        J_load: [5.9246575947368125, 5.661385030727159, 5.477549520922736, 6.226218169562748, 1.3312511382297028, 6.714825425282382, 5.548734684661335, 5.551508931281765, 5.606806801048344, 42.97124172852296]
        g_load: [3.5840249442262302e-25, 463.035770894739, 676.1863941891354, 609.0709596038648, 4.297459763411342e-108, 1802.544723313036, 436.21884816657916, 731.7796810772529, 1179.9738094059173, 1367.3406080097066]
        k_s: [405636.6715976291, 416898.6627806206, 401464.29690874275, 463918.28976854536, 400207.79858731374, 457582.2942067368, 413135.45606228214, 403017.94726559427, 425355.59208818525, 3354107.5919132014]
        k_d: [11.925980201918238, 1743.1769773735955, 1992.2350642040528, 133.90187149047068, 174.63687851589202, 1.3640033862640786, 7.421363562675133, 35.888443969538464, 0.2506003638901886, 5509.430747821084]
        J_motor: [0.042103165291516136, 0.046637806702409336, 0.046027231720039426, 0.051303454364588746, 0.048163320374308025, 0.053199717996501174, 0.04671378377664637, 0.04985405950707131, 0.05041732675902705, 0.05245028165706197]
        b_motor: [0.03610699374982901, 0.032406977120777045, 0.03204944544215523, 0.034227353481927444, 0.02284263556241252, 0.027112113638670828, 0.030914959385061874, 0.029798011163006104, 0.036431060659343414, 0.03435549194363392]
        tau_c_motor: [1.5842512794524881, 1.9401034367145853, 2.00230035507078, 2.172111417174283, 2.019652184042587, 1.871613571674019, 1.959075106042135, 1.7896040350028313, 1.5660262977259818, 1.732328369234425]
        q_load_offset: [-0.004974466221880862, -0.004649876529796165, -0.004814215812662135, -0.00442802209931609, -0.004781403627737136, -0.0042067491450151415, -0.004718278973524776, -0.004770664772066037, -0.004489989648566898, -0.0006231852778657206]
        tau_load_bias: [-1996.3420094934236, -1890.7295156104165, -1862.5966788408052, -1986.5476592622153, -1895.1595360442477, -1870.2719505878372, -1901.5789865451077, -1847.179578937884, -1818.103161598754, -1825.5302397057862]
      intervals_95:
        J_load: [0.024502821073329413, 1201.879941561944]
        g_load: [0, 5919.575170859293]
        k_s: [4184.576817841803, 38824250.25527884]
        k_d: [6.852060711849357e-11, 803779441103.5299]
        J_motor: [0.027423068480526207, 0.09799054491283941]
        b_motor: [0.011953930189805702, 0.09434150445646496]
        tau_c_motor: [0.8424341829512006, 3.7467789504168207]
        q_load_offset: [-0.013792728008929486, 0.0042657714224830145]
        tau_load_bias: [-2352.729439308472, -1328.3595604511065]
      in_p: ['g_load']
      widened:
        J_load: {interval: [0.024502821073329413, 1201.879941561944], sigma_factor: 4.945307053617771}
        g_load: {interval: [0, 5919.575170859293], sigma_factor: 10.789844423359936}
        k_s: {interval: [4184.576817841803, 38824250.25527884], sigma_factor: 4.176495583011925}
        k_d: {interval: [6.852060711849357e-11, 803779441103.5299], sigma_factor: 4.07708005560414}
        J_motor: {interval: [0.027423068480526207, 0.09799054491283941], sigma_factor: 9.696277109449468}
        b_motor: {interval: [0.011953930189805702, 0.09434150445646496], sigma_factor: 13.639753840276532}
        tau_c_motor: {interval: [0.8424341829512006, 3.7467789504168207], sigma_factor: 8.290273007197746}
        q_load_offset: {interval: [-0.013792728008929486, 0.0042657714224830145], sigma_factor: 1.7989642116390947}
        tau_load_bias: {interval: [-2352.729439308472, -1328.3595604511065], sigma_factor: 10.368092610057845}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 75.5586, rmse: 0.0038441223353844465, white: false, lags_outside: 20}, q_motor: {fit_percent: 75.352, rmse: 1.025279694917096, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 191682
      non_finite_evaluations: 4
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 293}
        - {stage: 'full segments', termination: converged, iterations: 515}
        - {stage: 're-solve 1', termination: converged, iterations: 418}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 2.67 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.0245, 1.2e+03] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0, 5.92e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [4.18e+03, 3.88e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [6.85e-11, 8.04e+11] spans more than a factor 100; the log''s blocks do not determine it'
