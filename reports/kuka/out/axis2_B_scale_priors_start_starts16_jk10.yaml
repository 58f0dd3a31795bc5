# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 1066.520176875081  # kg m^2
    b_load: 349.39864944176  # N m s/rad
    g_load: 2.130269892560939e-127  # N m
    k_s: 406303.14478555176  # N m/rad
    k_d: 6787.402527243824  # N m s/rad
    J_motor: 0.03170760991280118  # kg m^2
    b_motor: 0.03492816521659115  # N m s/rad
    tau_c_motor: 1.4095611725653923  # N m
  uncertainty:  # 1-sigma
    J_load: 559.2482606583235
    b_load: 977.1059936435875
    k_s: 253790.60061472494
    k_d: 38412.45802870645
    J_motor: 0.0064747572345701535
    b_motor: 0.009814554813176937
    tau_c_motor: 0.5848294122113981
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 518, initial_cost: 27063238102.809155, final_cost: 12571.458643253749, measurement_residuals: 5002, residual_rms_sigma: 82.5259, loss: none, rk4_substeps: 1, step_stiffness: 40.28236487258707}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9762, sigma_over_white: {J_load: 26.524, b_load: 24.008, k_s: 39.158, k_d: 239.613, J_motor: 21.991, b_motor: 16.543, tau_c_motor: 35.578, q_load_offset: 29.077, tau_load_bias: 12.353}}
    noise_sigma: {q_load: 0.0008292601220377172, q_motor: 0.01786141690785008, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0.4433, 0, 0.9616, 0.9608, -0.9868, -0.4938, 0.013, 0, 0.9332, 0.0147]
      - [0.4433, 1, 0, 0.4443, 0.3236, -0.3348, -0.9145, 0.1059, 0, 0.4202, -0.2271]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.9616, 0.4443, 0, 1, 0.9794, -0.9498, -0.5486, 0.1756, 0, 0.9901, 0.0079]
      - [0.9608, 0.3236, 0, 0.9794, 1, -0.9679, -0.3999, 0.0414, 0, 0.9755, 0.1042]
      - [-0.9868, -0.3348, 0, -0.9498, -0.9679, 1, 0.386, 0.0083, 0, -0.9263, -0.0851]
      - [-0.4938, -0.9145, 0, -0.5486, -0.3999, 0.386, 1, -0.4448, 0, -0.5145, 0.3519]
      - [0.013, 0.1059, 0, 0.1756, 0.0414, 0.0083, -0.4448, 1, 0, 0.1656, -0.5605]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9332, 0.4202, 0, 0.9901, 0.9755, -0.9263, -0.5145, 0.1656, 0, 1, 0.0126]
      - [0.0147, -0.2271, 0, 0.0079, 0.1042, -0.0851, 0.3519, -0.5605, 0, 0.0126, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.004745989646579084, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.002241007281491629, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1900.6851652926252, sigma: 39.49458423043175, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 253790.60061472494, posterior_sigma_log: 0.6246336113117621, posterior_over_prior_sigma: 0.3881066840081277}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 38412.45802870645, posterior_sigma_log: 5.65937527272376, posterior_over_prior_sigma: 2.908343571501096}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.002241007281491629, posterior_over_prior_sigma: 0.2241007281491629}
    not_identifiable: []
    starts:
      count: 16
      factor: 10
      seed: 1
      best: 3
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 178.84113220392192, degrees_of_freedom: 3.64125242971027, threshold: 8.900044024836477}
      records:
        - {start: 1, outcome: plant, objective: 336155258.8660762, statistic: 518.796718477837, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 241225488.8484346, statistic: 321.9775141798948, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 77456034.74246384, statistic: 0, in_set: true, same_as_best: true}
        - {start: 4, outcome: plant, objective: 210187128.25377125, statistic: 267.6656645131185, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 1159585833.2470531, statistic: 1606.8263520199396, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 480119522.0917195, statistic: 797.5172235785122, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 84793937.75451021, statistic: 13.84349781478373, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 208366539.1696451, statistic: 269.2338425241235, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 215885964.84671184, statistic: 282.97837811396624, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 162495706.74232146, statistic: 177.25577121157446, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 254200961.79759538, statistic: 358.4498473713217, in_set: false, same_as_best: false}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 216028773.21492398, statistic: 281.48482602006567, in_set: false, same_as_best: false}
      widened: {}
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
        J_load: [857.1407818286298, 988.6561666562569, 1095.8175042993403, 1222.8869110022777, 1205.268081336917, 1415.5120202401004, 993.0889522203447, 1034.0648592230714, 1148.5247705442832, 1333.0334480869712]
        b_load: [30.22353506801675, 63.78775921970652, 109.31052869761946, 463.42452450070664, 2.0906251061884236e-196, 383.60823295795745, 0, 52.926723318379956, 54.50604487320562, 1.9282858401718264e-174]
        k_s: [409761.72722645575, 406420.4630848134, 406276.158162931, 406271.699300446, 406877.0143036057, 406542.1638701552, 407347.06482658687, 406297.46976418287, 406236.00692505523, 718743.5792813534]
        k_d: [78852.4587350421, 29100.806030349344, 15115.715765265231, 28400.900667720016, 37399.014092284655, 25934.928940627502, 43845.57282690598, 12001.114225028716, 37392.66100177814, 56157.200328059866]
        J_motor: [0.033907193213203256, 0.03323797800550655, 0.03138491382000883, 0.03283021790211702, 0.03362274592535739, 0.03257067221996199, 0.03239506461032797, 0.03223196679846927, 0.03254524240305984, 0.027413524560591554]
        b_motor: [0.03761034748010526, 0.03859138541039111, 0.037625552752606845, 0.03578039664969356, 0.03248804264869206, 0.03519711659969263, 0.03799208889935814, 0.03848444106960184, 0.03652230878471829, 0.030262851423346095]
        tau_c_motor: [1.4458332970570809, 1.4268166774222848, 1.4452038285462632, 1.420753191236229, 1.4810614827525823, 1.4311830948914337, 1.489053020778789, 1.4250238039886987, 1.4340113846005995, 2.0381927530111494]
        q_load_offset: [-0.004903816637978775, -0.004823414860751588, -0.004725429656968992, -0.00468584522216498, -0.00472394440136662, -0.0048617476751437365, -0.0046187811235048155, -0.0047034446249567315, -0.004693130677393481, -0.0027163625016548057]
        tau_load_bias: [-1930.8078816382895, -1905.7065713219506, -1902.4744625540477, -1906.2250002858757, -1884.8911083473276, -1897.2315410691838, -1906.9340362930275, -1899.9577068573074, -1898.5136884311987, -1906.0618727642577]
      intervals_95:
        J_load: [381.60904075396536, 2980.708437709712]
        b_load: [0, 2264.5263969831913]
        k_s: [119440.41942859377, 1382130.4902677585]
        k_d: [0.10335848143790127, 445718942.71216154]
        J_motor: [0.02124923299001098, 0.04731335605642716]
        b_motor: [0.020136782105052365, 0.06058449254865767]
        tau_c_motor: [0.6250466325094712, 3.178743146294476]
        q_load_offset: [-0.009138363918302677, -0.00035361537485549023]
        tau_load_bias: [-1978.0945503842713, -1823.2757802009792]
      in_p: ['b_load']
      widened:
        J_load: {interval: [381.60904075396536, 2980.708437709712], sigma_factor: 1.9959904018512042}
        b_load: {interval: [0, 2350.1631085400113], sigma_factor: 2.875726614234016}
        k_s: {interval: [119440.41942859377, 1382130.4902677585], sigma_factor: 2.713905599753002}
        k_d: {interval: [0.10335848143790127, 445718942.71216154], sigma_factor: 19.03666078677367}
        J_motor: {interval: [0.02124923299001098, 0.04731335605642716], sigma_factor: 1.9157293946786687}
        b_motor: {interval: [0.020136782105052365, 0.06058449254865767], sigma_factor: 2.0057373395817004}
        tau_c_motor: {interval: [0.6250466325094712, 3.178743146294476], sigma_factor: 3.835954678489672}
        q_load_offset: {interval: [-0.009138363918302677, -0.00035361537485549023], sigma_factor: 1.8891362030024381}
        tau_load_bias: {interval: [-1978.0945503842713, -1823.2757802009792], sigma_factor: 1.4195539926024174}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 72.4043, rmse: 0.004340230442718597, white: false, lags_outside: 20}, q_motor: {fit_percent: 73.0723, rmse: 1.1201079188132363, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 64037
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 66}
        - {stage: 'full segments', termination: converged, iterations: 180}
        - {stage: 're-solve 1', termination: converged, iterations: 272}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on b_load: its jackknife interval [0, 2.26e+03] reaches 0 (a fit without a block drove it there); the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [0.103, 4.46e+08] spans more than a factor 100; the log''s blocks do not determine it'
