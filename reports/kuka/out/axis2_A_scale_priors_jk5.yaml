# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 24.135458239794115  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 781.327286431753  # N m
    k_s: 338122.6242328798  # N m/rad
    k_d: 213.09307501298832  # N m s/rad
    J_motor: 0.03400452601166811  # kg m^2
    b_motor: 0.031910817560105  # N m s/rad
    tau_c_motor: 1.7032403795355573  # N m
  uncertainty:  # 1-sigma
    J_load: 224.19052808074287
    g_load: 2680.5663439114765
    k_s: 1506848.428049937
    k_d: 2096.6789339375587
    J_motor: 0.03571733172858122
    b_motor: 0.04593269555158497
    tau_c_motor: 1.8444857309572236
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_scale_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (51.09375000000563 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.0030634056049025026, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.6594132542396435e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.0030634056049025026, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: -0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 14.575366127227817, b_load: 0.3263825673518138, g_load: 17.26510677044, k_s: 338123.8096706398, k_d: 41.97001934811147, J_motor: 0.027416868952550123, b_motor: 0.03151100082710827, tau_c_motor: 1.6993384056642806, tau_sensor_offset: 0, q_load_offset: -0.005258625780735431, tau_load_bias: -1750.7726837321097}, sigma: {J_load: 2.183582571079109, b_load: 9.689379932819904, g_load: 13.446517560906601, k_s: 24312.64000091849, k_d: 349.69221495971453, J_motor: 0.00020479901555515035, b_motor: 0.0006178095350992519, tau_c_motor: 0.04026704310637026, tau_sensor_offset: 0, q_load_offset: 2.0584877593097214e-05, tau_load_bias: 7.382885629747413}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 377, initial_cost: 4193163814.2616067, final_cost: 6738.532961277999, measurement_residuals: 5002, residual_rms_sigma: 191.7321, loss: none, rk4_substeps: 1, step_stiffness: 43.85434024875572}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 243, bandwidth_s: 0.972, score_rho: 0.9478, sigma_over_white: {J_load: 183.73, g_load: 85.707, k_s: 90.622, k_d: 64.253, J_motor: 224.35, b_motor: 101.749, tau_c_motor: 57.486, q_load_offset: 32.797, tau_load_bias: 199.331}}
    noise_sigma: {q_load: 0.0004985324049409116, q_motor: 0.07576781117237656, tau_load: 1}
    data_noise_sigma: {q_load: 1.3600329121584988e-05, q_motor: 0.0002940819236346083}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.7742, 0.9995, 0.9241, 0.2862, -0.1545, 0.1591, 0, 0.9967, -0.6217]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.7742, 0, 1, 0.7758, 0.643, 0.5245, -0.097, 0.0919, 0, 0.7423, -0.9348]
      - [0.9995, 0, 0.7758, 1, 0.9146, 0.2819, -0.149, 0.158, 0, 0.9979, -0.6195]
      - [0.9241, 0, 0.643, 0.9146, 1, 0.3718, -0.261, 0.2107, 0, 0.9052, -0.5175]
      - [0.2862, 0, 0.5245, 0.2819, 0.3718, 1, -0.1779, 0.1341, 0, 0.2469, -0.3793]
      - [-0.1545, 0, -0.097, -0.149, -0.261, -0.1779, 1, -0.8513, 0, -0.134, 0.0922]
      - [0.1591, 0, 0.0919, 0.158, 0.2107, 0.1341, -0.8513, 1, 0, 0.1476, -0.0547]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9967, 0, 0.7423, 0.9979, 0.9052, 0.2469, -0.134, 0.1476, 0, 1, -0.5756]
      - [-0.6217, 0, -0.9348, -0.6195, -0.5175, -0.3793, 0.0922, -0.0547, 0, -0.5756, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004869163315590945, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.007701392460200289, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1754.555092209287, sigma: 1421.6593859005254, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 1506848.428049937, posterior_sigma_log: 4.456514648993451, posterior_over_prior_sigma: 2.7689882377962975}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 2096.6789339375587, posterior_sigma_log: 9.839263588503583, posterior_over_prior_sigma: 5.056381248271036}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.007701392460200289, posterior_over_prior_sigma: 0.7701392460200289}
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
        J_load: [701.5873964458749, 22.89691532400247, 23.655822931208732, 3135.4121223060697, 1823.6234242340413]
        g_load: [3557.6286754876746, 1309.6670715621835, 457.04211595512754, 4332.428160172704, 2709.114149021087]
        k_s: [2791566.1327179302, 345899.2535056664, 338950.06559994246, 390378.7671187671, 5614657.665514667]
        k_d: [3698.6500238959334, 129.25639005577352, 204.12149148073425, 709.7908826532212, 259215.3453289558]
        J_motor: [0.03206394316371462, 0.03620080922397653, 0.030328315899994535, 0.03319890071274084, 0.015033189491401963]
        b_motor: [0.033855908819232464, 0.030641501673704614, 0.03026008140986827, 0.02002838883227574, 0.011365754699515888]
        tau_c_motor: [1.5432292578785818, 2.361262933422126, 1.7895769276055693, 2.4098797566236865, 3.432870633911686]
        q_load_offset: [-0.0007600749968689119, -0.004937686460602169, -0.00517129914966776, -0.004567884585484542, -0.00041092107379714186]
        tau_load_bias: [-2563.4031695820204, -1857.7429406687443, -1805.6110583634463, -2327.5082822765808, -2267.6458349777827]
      intervals_95:
        J_load: [2.991101488800174e-07, 1947511131.3541956]
        g_load: [0.9386191204933801, 650394.0897793724]
        k_s: [54.40168840477303, 2101532367.2950253]
        k_d: [8.978816310481099e-07, 50573101228.81657]
        J_motor: [0.00433954092086013, 0.2664585518066792]
        b_motor: [0.0018997167558191476, 0.5360274231593116]
        tau_c_motor: [0.20392454619883674, 14.225986251070431]
        q_load_offset: [-0.01996389253758351, 0.010225565906401621]
        tau_load_bias: [-4541.007488574318, 1031.8973041557442]
      in_p: []
      widened:
        J_load: {interval: [2.991101488800174e-07, 1947511131.3541956], sigma_factor: 16.68619850259841}
        g_load: {interval: [0.9386191204933801, 650394.0897793724], sigma_factor: 11.505755474983907}
        k_s: {interval: [54.40168840477303, 2101532367.2950253], sigma_factor: 8.224068903886053}
        k_d: {interval: [8.978816310481099e-07, 50573101228.81657], sigma_factor: 13.117642511744778}
        J_motor: {interval: [0.00433954092086013, 0.2664585518066792], sigma_factor: 45.24962851365293}
        b_motor: {interval: [0.0018997167558191476, 0.5360274231593116], sigma_factor: 18.317244356922345}
        tau_c_motor: {interval: [0.20392454619883674, 14.225986251070431], sigma_factor: 7.961159455705014}
        q_load_offset: {interval: [-0.01996389253758351, 0.010225565906401621], sigma_factor: 2.9918759987472336}
        tau_load_bias: {interval: [-4541.007488574318, 1031.8973041557442], sigma_factor: 19.227388053710257}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 69.6709, rmse: 0.007647043295472513, white: false, lags_outside: 20}, q_motor: {fit_percent: 68.8253, rmse: 2.0567832263475205, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 104488
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 262}
        - {stage: 'full segments', termination: converged, iterations: 90}
        - {stage: 're-solve 1', termination: converged, iterations: 25}
      equation_error_condition_number: 7.754560831016629
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (-32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [2.99e-07, 1.95e+09] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0.939, 6.5e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [54.4, 2.1e+09] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [8.98e-07, 5.06e+10] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on b_motor: its jackknife interval [0.0019, 0.536] spans more than a factor 100; the log''s blocks do not determine it'
