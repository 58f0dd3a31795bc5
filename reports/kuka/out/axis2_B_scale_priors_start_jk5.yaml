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
    J_load: 6.594162071500817
    g_load: 2012.1911091673257
    k_s: 502697.8570580555
    k_d: 47.94115929629286
    J_motor: 0.015162563045113
    b_motor: 0.026979432216166253
    tau_c_motor: 0.9679142148039159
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 131, bandwidth_s: 0.524, score_rho: 0.7629, sigma_over_white: {J_load: 29.603, g_load: 55.614, k_s: 30.652, k_d: 7.03, J_motor: 57.058, b_motor: 85.056, tau_c_motor: 81.103, q_load_offset: 21.993, tau_load_bias: 93.563}}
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
    sensor_offsets_sigma: {q_load: 0.004194314551937992, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1840.5444998797893, sigma: 276.6922123994799, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 502697.8570580555, posterior_sigma_log: 1.2471816794764756, posterior_over_prior_sigma: 0.7749175472014628}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 47.94115929629286, posterior_sigma_log: 6.459954866904031, posterior_over_prior_sigma: 3.319760097885385}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.004194314551937992, posterior_over_prior_sigma: 0.4194314551937992}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 2.67 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 9.6e-05 rad, 2.56e+04 times the load encoder''s smallest step (3.8e-09 rad)'}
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
        J_load: [5.440462984494782, 6.708266001894008, 5.246853913171922, 6.978940806949647, 13.350685374880765]
        g_load: [8.501012973223996e-170, 700.7877395273438, 288.57253020471376, 1451.553665240169, 1487.3503891530183]
        k_s: [419775.57546684594, 489857.14291499445, 388114.8276556668, 694643.2791008014, 892323.4874912084]
        k_d: [1.1107815914300196, 102.09180403912119, 138.86889846785263, 101.05772000173911, 5.2718791850102145]
        J_motor: [0.04198771673247056, 0.05048005385511834, 0.04788536403722293, 0.0541048776101449, 0.05221236688499189]
        b_motor: [0.03632940745491328, 0.03181592859298978, 0.018199301727355406, 0.031208010802080525, 0.03752072389772533]
        tau_c_motor: [1.5730414086270061, 2.426852701161562, 2.155190283721945, 1.720013900662787, 1.4756504323395738]
        q_load_offset: [-0.004860008756160463, -0.004115901291943461, -0.004869861141074756, -0.002851635362236244, -0.0021436042401202786]
        tau_load_bias: [-2017.7270636424173, -1929.5787614633557, -1884.472773278702, -1845.8973014173419, -1760.4692277981553]
      intervals_95:
        J_load: [0.5014217090885477, 58.73189897032432]
        g_load: [0, 5107.667048976096]
        k_s: [34974.7672830332, 4645150.495887413]
        k_d: [2.353176236459613e-05, 2340473.0355699626]
        J_motor: [0.029219380973450875, 0.09196640497040309]
        b_motor: [0.006954212687143745, 0.16216814311111033]
        tau_c_motor: [0.6107324207353649, 5.168244810047263]
        q_load_offset: [-0.0129843348150217, 0.003457378228575226]
        tau_load_bias: [-2382.861236182771, -1298.227763576808]
      in_p: ['g_load']
      widened:
        J_load: {interval: [0.5014217090885477, 58.73189897032432], sigma_factor: 2.180982113792208}
        g_load: {interval: [0, 5107.667048976096], sigma_factor: 8.947807887903076}
        k_s: {interval: [34974.7672830332, 4645150.495887413], sigma_factor: 2.2351182125624125}
        k_d: {interval: [2.353176236459613e-05, 2340473.0355699626], sigma_factor: 2.03170305730982}
        J_motor: {interval: [0.029219380973450875, 0.09196640497040309], sigma_factor: 8.730101179174039}
        b_motor: {interval: [0.006954212687143745, 0.16216814311111033], sigma_factor: 20.793017918226504}
        tau_c_motor: {interval: [0.6107324207353649, 5.168244810047263], sigma_factor: 11.8637566045399}
        q_load_offset: {interval: [-0.0129843348150217, 0.003457378228575226], sigma_factor: 1.6379020558053659}
        tau_load_bias: {interval: [-2382.861236182771, -1298.227763576808], sigma_factor: 10.978046625591098}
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
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.501, 58.7] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0, 5.11e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_s: its jackknife interval [3.5e+04, 4.65e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [2.35e-05, 2.34e+06] spans more than a factor 100; the log''s blocks do not determine it'
