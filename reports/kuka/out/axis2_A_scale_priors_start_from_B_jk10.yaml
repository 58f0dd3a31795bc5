# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 6.658132780622702  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 1502.4964397799367  # N m
    k_s: 499015.002937583  # N m/rad
    k_d: 2855.86172399806  # N m s/rad
    J_motor: 0.034283613689322916  # kg m^2
    b_motor: 0.023204692977261063  # N m s/rad
    tau_c_motor: 2.431145612377322  # N m
  uncertainty:  # 1-sigma
    J_load: 17.990487655947447
    g_load: 821.753025432526
    k_s: 726257.2187203288
    k_d: 9154.936470535793
    J_motor: 0.007407617192090195
    b_motor: 0.009725559822943246
    tau_c_motor: 0.521791154723473
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors_start_from_B.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 123, initial_cost: 586236293.9017369, final_cost: 6468.514919443, measurement_residuals: 5002, residual_rms_sigma: 175.6408, loss: none, rk4_substeps: 1, step_stiffness: 24.313132753284478}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.8879, sigma_over_white: {J_load: 4.923, g_load: 44.491, k_s: 101.272, k_d: 11.417, J_motor: 51.124, b_motor: 30.779, tau_c_motor: 28.641, q_load_offset: 55.958, tau_load_bias: 53.762}}
    noise_sigma: {q_load: 0.0006622650700700418, q_motor: 0.06880433540844332, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.3629, -0.5278, -0.3229, -0.1783, 0.4948, -0.3403, 0, -0.2481, -0.241]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.3629, 0, 1, -0.6386, -0.02, 0.6323, 0.4596, -0.5327, 0, -0.6631, -0.711]
      - [-0.5278, 0, -0.6386, 1, 0.3928, 0.1019, -0.614, 0.8013, 0, 0.9397, 0.9016]
      - [-0.3229, 0, -0.02, 0.3928, 1, 0.426, -0.4874, 0.5379, 0, 0.3379, 0.3632]
      - [-0.1783, 0, 0.6323, 0.1019, 0.426, 1, -0.0824, 0.0826, 0, -0.0434, -0.1049]
      - [0.4948, 0, 0.4596, -0.614, -0.4874, -0.0824, 1, -0.6381, 0, -0.5414, -0.5934]
      - [-0.3403, 0, -0.5327, 0.8013, 0.5379, 0.0826, -0.6381, 1, 0, 0.7553, 0.8991]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [-0.2481, 0, -0.6631, 0.9397, 0.3379, -0.0434, -0.5414, 0.7553, 0, 1, 0.9346]
      - [-0.241, 0, -0.711, 0.9016, 0.3632, -0.1049, -0.5934, 0.8991, 0, 0.9346, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.003610652774499571, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.003056428549950985, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2023.6933313218274, sigma: 165.16743750277072, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 726257.2187203288, posterior_sigma_log: 1.4553815305051445, posterior_over_prior_sigma: 0.9042793880156818}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 9154.936470535793, posterior_sigma_log: 3.205665174054489, posterior_over_prior_sigma: 1.6473860191390401}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.003056428549950985, posterior_over_prior_sigma: 0.30564285499509847}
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
        J_load: [7.4317497712631715, 6.678581001682101, 6.661148033277282, 6.653545025449548, 6.658183785560658, 6.868522399439104, 3.5548315397215466, 10.864797909988129, 9.259537411406388, 67.05215869866633]
        g_load: [1541.0232882977946, 1500.843000515867, 1521.3506956811007, 1477.0808844959904, 1499.4710071059626, 1447.8913726291673, 1591.707111128894, 1849.6441966876462, 1609.910129841571, 2338.599456949651]
        k_s: [508643.5198911097, 499183.70568269584, 499140.7633815424, 499240.48584523523, 499012.14224873006, 501656.24378338223, 678443.76910223, 570527.4954486279, 505253.4541673259, 1805669.8900781113]
        k_d: [3015.9294594696385, 2855.386687383181, 2857.316317964926, 2860.3389398457343, 2856.010637172482, 3037.6638354994047, 2860.010733278785, 5683.061962853721, 4045.625089850126, 48061.96046970865]
        J_motor: [0.034908006693583585, 0.03434680608690835, 0.03448350777595313, 0.034797213071603314, 0.03428354455612627, 0.03525661482869871, 0.03711778948143235, 0.037985857824555234, 0.03623534677395106, 0.03915965445078175]
        b_motor: [0.023666290449727966, 0.023472925715934137, 0.024970397879918026, 0.02297794211521576, 0.023454112618332506, 0.01984877466354119, 0.020759215969342684, 0.01853493612078797, 0.02169306656389503, 0.01861451428795147]
        tau_c_motor: [2.3768556193803567, 2.4318638034272415, 2.4360548776702284, 2.432900836928889, 2.4312029416508567, 2.5585685002245127, 2.696838496553291, 2.4451164785412947, 2.5485671848083826, 2.8225493122513474]
        q_load_offset: [-0.0034681082293781165, -0.0035717730034899395, -0.003617666723463833, -0.0037175066302161143, -0.0036117024194658055, -0.0036355924231400378, -0.002739285110991841, -0.003046226110833115, -0.003467866317756541, -0.0010299750343992736]
        tau_load_bias: [-2025.3762264632712, -2023.67807199532, -2023.6520593183363, -2023.6241016342306, -2023.6926149551523, -2023.2132180462283, -2029.3959081598084, -2023.9641860355275, -2023.8312963941473, -2174.4219446511743]
      intervals_95:
        J_load: [0.03336847837794359, 1328.5212355893636]
        g_load: [514.3531480586001, 4388.9991926212315]
        k_s: [28791.734848204676, 8648870.047937509]
        k_d: [5.333593241542677, 1529165.389492312]
        J_motor: [0.02244735468363714, 0.05236101020203979]
        b_motor: [0.010205008097840466, 0.05276407142517551]
        tau_c_motor: [1.5963061900777007, 3.702591035053125]
        q_load_offset: [-0.009601252732403502, 0.0023799471834043597]
        tau_load_bias: [-2347.4215088272585, -1699.9651538163964]
      in_p: []
      widened:
        J_load: {interval: [0.03336847837794359, 1328.5212355893636], sigma_factor: 1.780568081057892}
        g_load: {interval: [514.3531480586001, 4388.9991926212315], sigma_factor: 6.622889824082472}
        k_s: {interval: [28791.734848204676, 8648870.047937509], sigma_factor: 12.453548136355597}
        k_d: {interval: [5.333593241542677, 1529165.389492312], sigma_factor: 3.3526102874647603}
        J_motor: {interval: [0.02244735468363714, 0.05236101020203979], sigma_factor: 7.749767135334212}
        b_motor: {interval: [0.010205008097840466, 0.05276407142517551], sigma_factor: 7.634962112170862}
        tau_c_motor: {interval: [1.5963061900777007, 3.702591035053125], sigma_factor: 5.633646906327365}
        q_load_offset: {interval: [-0.009601252732403502, 0.0023799471834043597], sigma_factor: 6.4572643886572685}
        tau_load_bias: {interval: [-2347.4215088272585, -1699.9651538163964], sigma_factor: 7.422676530516712}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 73.6958, rmse: 0.006632222067973068, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.1889, rmse: 1.76888781956255, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 24878
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 53}
        - {stage: 'full segments', termination: converged, iterations: 46}
        - {stage: 're-solve 1', termination: converged, iterations: 24}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.0334, 1.33e+03] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [2.88e+04, 8.65e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [5.33, 1.53e+06] spans more than a factor 100; the log''s blocks do not determine it'
