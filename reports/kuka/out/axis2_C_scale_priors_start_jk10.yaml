# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 77.66841543548179  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 7214.4533658145065  # N m
    k_s: 732166.7473178621  # N m/rad
    k_d: 150.6704456301942  # N m s/rad
    J_motor: 0.06200000611339521  # kg m^2
    b_motor: 0.029393591632562926  # N m s/rad
    tau_c_motor: 2.086894346433069  # N m
  uncertainty:  # 1-sigma
    J_load: 700.4864210284659
    g_load: 13782.029589590116
    k_s: 3485909.673906761
    k_d: 2385.368122891702
    J_motor: 0.10260972572138555
    b_motor: 0.03898249263021837
    tau_c_motor: 2.5792505449546037
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (53.28125000000587 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0031284505549487615, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.709525273069957e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0031284505549487615, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 4.173769354027174, b_load: 0, g_load: 0.34841715250765853, k_s: 99879.62573361746, k_d: 6.315015284810088, J_motor: 0.024509635419549897, b_motor: 0.028938710198748448, tau_c_motor: 2.0799817746216815, tau_sensor_offset: 0, q_load_offset: -0.02333744790060799, tau_load_bias: -2353.5804136189913}, sigma: {J_load: 1.4330533842457445, b_load: 0, g_load: 12.203948729751392, k_s: 18171.835098851454, k_d: 198.2923914393473, J_motor: 0.0002751754264110164, b_motor: 0.0007243143439703662, tau_c_motor: 0.03214647119399905, tau_sensor_offset: 0, q_load_offset: 7.507501218536812e-05, tau_load_bias: 6.388092159402658}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 1283, initial_cost: 1682540396.7846408, final_cost: 6603.464914853709, measurement_residuals: 5002, residual_rms_sigma: 189.7205, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9464, sigma_over_white: {J_load: 312.889, g_load: 105.862, k_s: 172.259, k_d: 43.245, J_motor: 167.753, b_motor: 50.397, tau_c_motor: 69.582, q_load_offset: 62.907, tau_load_bias: 61.784}}
    noise_sigma: {q_load: 0.0009815298833612245, q_motor: 0.057032023242704254, tau_load: 1}
    data_noise_sigma: {q_load: 7.1238011374282316e-06, q_motor: 0.00024557542035258726}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.2912, 0.9999, 0.8136, 0.0544, 0.219, -0.1712, 0, 0.9913, 0.6429]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.2912, 0, 1, 0.2971, 0.1217, 0.9414, -0.2808, 0.6975, 0, 0.3229, -0.174]
      - [0.9999, 0, 0.2971, 1, 0.8126, 0.061, 0.2159, -0.1649, 0, 0.9913, 0.6392]
      - [0.8136, 0, 0.1217, 0.8126, 1, -0.0879, 0.2339, -0.2146, 0, 0.8056, 0.5789]
      - [0.0544, 0, 0.9414, 0.061, -0.0879, 1, -0.4749, 0.7256, 0, 0.0628, -0.3729]
      - [0.219, 0, -0.2808, 0.2159, 0.2339, -0.4749, 1, -0.4677, 0, 0.2596, -0.0023]
      - [-0.1712, 0, 0.6975, -0.1649, -0.2146, 0.7256, -0.4677, 1, 0, -0.137, -0.3089]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9913, 0, 0.3229, 0.9913, 0.8056, 0.0628, 0.2596, -0.137, 0, 1, 0.6593]
      - [0.6429, 0, -0.174, 0.6392, 0.5789, -0.3729, -0.0023, -0.3089, 0, 0.6593, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0030500329654401044, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.005867620568002781, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2328.3919683174913, sigma: 414.8937960863949, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 3485909.673906761, posterior_sigma_log: 4.761087124861452, posterior_over_prior_sigma: 2.9582297571584006}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2385.368122891702, posterior_sigma_log: 15.831692226797774, posterior_over_prior_sigma: 8.135880392259443}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.005867620568002781, posterior_over_prior_sigma: 0.586762056800278}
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
        J_load: [1302.0441906367632, 93.29530002662122, 43.569840847496025, 1521.3417263098875, 47.592841646373, 44.26005333704559, 5570.565723947506, 102.53444616292764, 7834.271590123837, 1985.2090981901388]
        g_load: [3981.7716816055085, 4399.93607676902, 6530.959130289084, 9017.56422700477, 5690.360293461202, 6284.552879646556, 14686.852475838534, 4659.964877121557, 25434.875049956983, 8505.765786672928]
        k_s: [721993.9868076368, 900504.9781615029, 735504.1670862003, 6301965.73854064, 749772.3386809618, 737937.2175067235, 14349731.00921261, 897964.0993549733, 1038303.8700810691, 7181150.04832015]
        k_d: [19868.361011062578, 47454.92564360593, 28.725938522939252, 22412.908638017227, 356.2744816591498, 242.74345615026925, 85147.77058341766, 50359.08976631134, 21122.9491886608, 22438.78270611958]
        J_motor: [0.02349835374093271, 0.04825751533721571, 0.05933338340758053, 0.05123640093593582, 0.06545961984301636, 0.06118280508981659, 0.023379369449981768, 0.048054458981514635, 0.0494839480947846, 0.040942572916041246]
        b_motor: [0.038162812363124084, 0.02423345065333171, 0.03345162714148808, 0.028152673564800522, 0.015322935392958417, 0.02633075293288529, 0.034719543771177, 0.02010242392535849, 0.06923454821572445, 0.028708335317310662]
        tau_c_motor: [1.5076844758397898, 2.633207979143718, 2.1063340315950008, 2.55960461719749, 2.127168695766971, 2.109178082428164, 1.4270781227240417, 2.7245051733419583, 0.8271246818518393, 2.1060618291696103]
        q_load_offset: [-0.002880636772843015, -0.0023734700692813696, -0.0029372330016736703, -0.0001411021176242868, -0.003151169350780874, -0.003102480781554232, 6.669887836116202e-05, -0.0023261064715836815, -0.0021297536382235884, -0.00010748578597502044]
        tau_load_bias: [-2189.7355456969326, -2283.0205909660517, -2352.610127849281, -2167.3248964616273, -2372.2411495877795, -2317.5558002803623, -2134.118223345061, -2236.1889907459495, -2122.19338541028, -2257.9197319557375]
      intervals_95:
        J_load: [1.6336975234803966e-06, 3692472241.3775406]
        g_load: [170.64463772282332, 305010.0961980063]
        k_s: [64.84713942538534, 8266642917.916709]
        k_d: [5.032914923272605e-12, 4510623273488569]
        J_motor: [0.00241897397801754, 1.5891038072312706]
        b_motor: [0.002184478749316953, 0.3955100178163897]
        tau_c_motor: [0.1851217977902645, 23.525743943500853]
        q_load_offset: [-0.014550569278725554, 0.008450503347845346]
        tau_load_bias: [-3141.5838086468248, -1515.2001279881579]
      in_p: []
      widened:
        J_load: {interval: [1.6336975234803966e-06, 3692472241.3775406], sigma_factor: 14.980680170922085}
        g_load: {interval: [170.64463772282332, 305010.0961980063], sigma_factor: 11.442836198548513}
        k_s: {interval: [64.84713942538534, 8266642917.916709], sigma_factor: 7.912322470806686}
        k_d: {interval: [5.032914923272605e-12, 4510623273488569], sigma_factor: 15.709383653921803}
        J_motor: {interval: [0.00241897397801754, 1.5891038072312706], sigma_factor: 16.454956788838793}
        b_motor: {interval: [0.002184478749316953, 0.3955100178163897], sigma_factor: 16.087199106084746}
        tau_c_motor: {interval: [0.1851217977902645, 23.525743943500853], sigma_factor: 23.773226015672613}
        q_load_offset: {interval: [-0.014550569278725554, 0.008450503347845346], sigma_factor: 2.829436453189453}
        tau_load_bias: {interval: [-3141.5838086468248, -1515.2001279881579], sigma_factor: 11.04521437200157}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 65.2715, rmse: 0.005810159625597143, white: false, lags_outside: 20}, q_motor: {fit_percent: 64.6165, rmse: 1.553863516727518, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 226321
      non_finite_evaluations: 3
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 389}
        - {stage: 'full segments', termination: converged, iterations: 40}
        - {stage: 're-solve 1', termination: converged, iterations: 854}
      equation_error_condition_number: 14.43523646931044
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [1.63e-06, 3.69e+09] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [171, 3.05e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [64.8, 8.27e+09] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [5.03e-12, 4.51e+15] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [0.00242, 1.59] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_motor: its jackknife interval [0.00218, 0.396] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on tau_c_motor: its jackknife interval [0.185, 23.5] spans more than a factor 100; the log''s blocks do not determine it'
