# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 3335.12874317315  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 974.6205838209381  # N m
    k_s: 3914877.9537826353  # N m/rad
    k_d: 111052.9982458309  # N m s/rad
    J_motor: 0.004002364517200241  # kg m^2
    b_motor: 0.03268790472203792  # N m s/rad
    tau_c_motor: 1.852192217457824  # N m
  uncertainty:  # 1-sigma
    J_load: 1203.9292428986212
    g_load: 2511.3474959718305
    k_s: 6313920.822930154
    k_d: 142531.4816707618
    J_motor: 0.006362892322348587
    b_motor: 0.02030171039110999
    tau_c_motor: 0.8261476649619633
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_C.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 863, initial_cost: 4176199726.1059275, final_cost: 5277.880516873002, measurement_residuals: 5002, residual_rms_sigma: 122.2903, loss: none, rk4_substeps: 1, step_stiffness: 27.38761741426276}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 194, bandwidth_s: 0.776, score_rho: 0.9785, sigma_over_white: {J_load: 50.099, g_load: 59.52, k_s: 64.563, k_d: 24.844, J_motor: 35.827, b_motor: 47.943, tau_c_motor: 38.235, q_load_offset: 42.927, tau_load_bias: 50.669}}
    noise_sigma: {q_load: 0.00024719446107496527, q_motor: 0.033801659232989764, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.9211, -0.0538, -0.1295, -0.0819, -0.2828, 0.3962, 0, 0.1163, 0.7451]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9211, 0, 1, 0.143, 0.1384, 0.1906, -0.2171, 0.2789, 0, 0.2863, 0.8869]
      - [-0.0538, 0, 0.143, 1, 0.3948, 0.2997, 0.2001, -0.0423, 0, 0.9624, 0.1926]
      - [-0.1295, 0, 0.1384, 0.3948, 1, 0.8921, 0.3935, -0.49, 0, 0.3427, 0.2086]
      - [-0.0819, 0, 0.1906, 0.2997, 0.8921, 1, 0.3003, -0.379, 0, 0.275, 0.2213]
      - [-0.2828, 0, -0.2171, 0.2001, 0.3935, 0.3003, 1, -0.7619, 0, 0.167, -0.1668]
      - [0.3962, 0, 0.2789, -0.0423, -0.49, -0.379, -0.7619, 1, 0, 0.0499, 0.1667]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.1163, 0, 0.2863, 0.9624, 0.3427, 0.275, 0.167, 0.0499, 0, 1, 0.2623]
      - [0.7451, 0, 0.8869, 0.1926, 0.2086, 0.2213, -0.1668, 0.1667, 0, 0.2623, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00054467564090185, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0005749316274961074, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1870.4048622538487, sigma: 217.44582036999296, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 6313920.822930154, posterior_sigma_log: 1.612801445528976, posterior_over_prior_sigma: 1.0020898806153937}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 142531.4816707618, posterior_sigma_log: 1.2834546020562994, posterior_over_prior_sigma: 0.6595651925035603}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0005749316274961074, posterior_over_prior_sigma: 0.057493162749610735}
    not_identifiable: []
    jackknife:
      blocks: 5
      t_quantile: 2.776445105197695
      fits:
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
        - 'converged'
      estimates:
        J_load: [2564.8864122860814, 3430.7654411858716, 3305.0500955598095, 3709.5816993565404, 3347.3832575412603]
        g_load: [0, 1966.6088522766386, 0, 1993.685434873625, 1055.0847866486574]
        k_s: [5257127.966419055, 6551550.79627636, 8382581.541837998, 4334058.1473561935, 8920462.247838065]
        k_d: [173660.89544897305, 242939.39250039076, 90014.5667474914, 161021.95436882973, 93044.1007868849]
        J_motor: [0.006275276664100121, 0.011760006738450868, 0.0041757972803725535, 0.006123939439889326, 0.003388036585687515]
        b_motor: [0.03559900814288072, 0.03720287566656206, 0.020664444482655548, 0.03226411808354646, 0.03527375229407758]
        tau_c_motor: [1.623059254080104, 2.319831722831444, 2.0241886375226676, 1.533024011386225, 1.6588178332639947]
        q_load_offset: [-0.0004324384822521854, -0.0003470946700825488, -0.00027798333942714425, -0.0004750012518474213, -0.0002648636126045712]
        tau_load_bias: [-2000.261461091825, -1857.639038024739, -1844.865281508428, -1782.7371786511762, -1806.447627061211]
      intervals_95:
        J_load: [1643.7528963331367, 6766.88312358442]
        g_load: [0, 5896.861675925726]
        k_s: [165910.51897476584, 92376719.01529258]
        k_d: [8974.942512017487, 1374133.416773967]
        J_motor: [0.00017744581613411445, 0.09027500381545395]
        b_motor: [0.009676438674594185, 0.11042276513593881]
        tau_c_motor: [0.7727002452321726, 4.439776008328478]
        q_load_offset: [-0.0016715416307942206, 0.0005821903489905204]
        tau_load_bias: [-2296.598670179035, -1444.2110543286624]
      in_p: ['g_load']
      widened:
        J_load: {interval: [1643.7528963331367, 6766.88312358442], sigma_factor: 3.767056812256038}
        g_load: {interval: [0, 5896.861675925726], sigma_factor: 4.378083557559796}
        k_s: {interval: [165910.51897476584, 92376719.01529258], sigma_factor: 7.069055712162277}
        k_d: {interval: [8974.942512017487, 1374133.416773967], sigma_factor: 4.1603044299622445}
        J_motor: {interval: [0.00017744581613411445, 0.09027500381545395], sigma_factor: 7.322336936014188}
        b_motor: {interval: [0.009676438674594185, 0.11042276513593881], sigma_factor: 8.701992174580756}
        tau_c_motor: {interval: [0.7727002452321726, 4.439776008328478], sigma_factor: 4.446665723114526}
        q_load_offset: {interval: [-0.0016715416307942206, 0.0005821903489905204], sigma_factor: 4.551032180720463}
        tau_load_bias: {interval: [-2296.598670179035, -1444.2110543286624], sigma_factor: 3.478773489216863}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 73.9983, rmse: 0.0040895244994505475, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.9613, rmse: 1.0831272635766556, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 88294
      non_finite_evaluations: 0
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 40}
        - {stage: 'full segments', termination: converged, iterations: 637}
        - {stage: 're-solve 1', termination: converged, iterations: 186}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0, 5.9e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [1.66e+05, 9.24e+07] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [8.97e+03, 1.37e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on J_motor: its jackknife interval [0.000177, 0.0903] spans more than a factor 100; the log''s blocks do not determine it'
