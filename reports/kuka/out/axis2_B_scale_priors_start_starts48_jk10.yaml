# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 8.951891841700936  # kg m^2
    b_load: 1.8044103533604973e-59  # N m s/rad
    g_load: 740.6452622909145  # N m
    k_s: 1443070.6823020095  # N m/rad
    k_d: 7259.634723381867  # N m s/rad
    J_motor: 0.04554528426390451  # kg m^2
    b_motor: 0.0312325721995698  # N m s/rad
    tau_c_motor: 1.981141723843975  # N m
  uncertainty:  # 1-sigma
    J_load: 50.9983908107372
    g_load: 2938.8854525409793
    k_s: 2064162.590982385
    k_d: 16115.702008637023
    J_motor: 0.07981206822005782
    b_motor: 0.011746792044971845
    tau_c_motor: 0.5078803580939037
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
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 2175, initial_cost: 5315624039.181639, final_cost: 6330.135687749237, measurement_residuals: 5002, residual_rms_sigma: 128.8907, loss: none, rk4_substeps: 1, step_stiffness: 10.767016391488351}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 220, bandwidth_s: 0.88, score_rho: 0.8759, sigma_over_white: {J_load: 12.228, g_load: 101.73, k_s: 16.54, k_d: 8.17, J_motor: 390.608, b_motor: 38.705, tau_c_motor: 37.188, q_load_offset: 12.171, tau_load_bias: 120.624}}
    noise_sigma: {q_load: 0.000225272420726119, q_motor: 0.042364084475336315, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, -0.4715, 0.2064, 0.9472, -0.5865, 0.4656, -0.2391, 0, 0.197, -0.204]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [-0.4715, 0, 1, 0.0609, -0.285, 0.9264, -0.8642, 0.8575, 0, 0.0655, 0.8378]
      - [0.2064, 0, 0.0609, 1, 0.4593, 0.2032, 0.0798, 0.1058, 0, 0.9998, 0.2277]
      - [0.9472, 0, -0.285, 0.4593, 1, -0.3708, 0.295, -0.0233, 0, 0.4508, 0.0278]
      - [-0.5865, 0, 0.9264, 0.2032, -0.3708, 1, -0.7877, 0.8112, 0, 0.2074, 0.7742]
      - [0.4656, 0, -0.8642, 0.0798, 0.295, -0.7877, 1, -0.8993, 0, 0.0751, -0.8051]
      - [-0.2391, 0, 0.8575, 0.1058, -0.0233, 0.8112, -0.8993, 1, 0, 0.1059, 0.8831]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.197, 0, 0.0655, 0.9998, 0.4508, 0.2074, 0.0751, 0.1059, 0, 1, 0.2323]
      - [-0.204, 0, 0.8378, 0.2277, 0.0278, 0.7742, -0.8051, 0.8831, 0, 0.2323, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.001388620015409841, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0013999839169936358, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1884.699299469342, sigma: 166.07958917630066, estimated: true}
    priors:
      k_s: {kind: log_normal, median: 1800000, factor: 5, posterior_sigma: 2064162.590982385, posterior_sigma_log: 1.4303960410931498, posterior_over_prior_sigma: 0.88875503058694}
      k_d: {kind: log_normal, median: 2000, factor: 7, posterior_sigma: 16115.702008637023, posterior_sigma_log: 2.2199053564956226, posterior_over_prior_sigma: 1.140805682920831}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.0013999839169936358, posterior_over_prior_sigma: 0.13999839169936357}
    not_identifiable: []
    starts:
      count: 48
      factor: 10
      seed: 1
      best: 45
      test: {statistic: 'QLR / c, QLR = 2 (cost - best cost)', probability: 0.95, scale_c: 173.37831431864714, degrees_of_freedom: 2.6903485256512303, threshold: 7.270610614414281}
      records:
        - {start: 1, outcome: plant, objective: 336155258.8660762, statistic: 130.27505731394, in_set: false, same_as_best: false}
        - {start: 2, outcome: plant, objective: 241225488.8484346, statistic: 439.3292663599682, in_set: false, same_as_best: false}
        - {start: 3, outcome: plant, objective: 77456034.74246384, statistic: 364.66333777245353, in_set: false, same_as_best: false}
        - {start: 4, outcome: plant, objective: 210187128.25377125, statistic: 193.95716188947296, in_set: false, same_as_best: false}
        - {start: 5, outcome: plant, objective: 1159585833.2470531, statistic: 18782.008041809582, in_set: false, same_as_best: false}
        - {start: 6, outcome: plant, objective: 480119522.0917195, statistic: 343.5593245993408, in_set: false, same_as_best: false}
        - {start: 7, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 8, outcome: plant, objective: 84793937.75451021, statistic: 389.1019886889433, in_set: false, same_as_best: false}
        - {start: 9, outcome: plant, objective: 208366539.1696451, statistic: 18.334531120883717, in_set: false, same_as_best: false}
        - {start: 10, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 11, outcome: plant, objective: 215885964.84671184, statistic: 54.02353000449717, in_set: false, same_as_best: false}
        - {start: 12, outcome: plant, objective: 162495706.74232146, statistic: 56.979056642054495, in_set: false, same_as_best: false}
        - {start: 13, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 14, outcome: plant, objective: 254200961.79759538, statistic: 67.3057377165021, in_set: false, same_as_best: false}
        - {start: 15, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 16, outcome: plant, objective: 216028773.21492398, statistic: 116.39318101264132, in_set: false, same_as_best: false}
        - {start: 17, outcome: plant, objective: 53851244.34023364, statistic: 0, in_set: true, same_as_best: false}
        - {start: 18, outcome: plant, objective: 174994653.04726934, statistic: 9.101893093500642, in_set: false, same_as_best: false}
        - {start: 19, outcome: plant, objective: 172874689.28556314, statistic: 9.862898825733447, in_set: false, same_as_best: false}
        - {start: 20, outcome: plant, objective: 531319300.6639983, statistic: 1123.556912068712, in_set: false, same_as_best: false}
        - {start: 21, outcome: plant, objective: 953672695.7463526, statistic: 2646.8383014702436, in_set: false, same_as_best: false}
        - {start: 22, outcome: plant, objective: 111716343.7461179, statistic: 68.66086243684015, in_set: false, same_as_best: false}
        - {start: 23, outcome: plant, objective: 228805485.07149085, statistic: 439.97237481487343, in_set: false, same_as_best: false}
        - {start: 24, outcome: plant, objective: 376186356.27146864, statistic: 213.6810555510321, in_set: false, same_as_best: false}
        - {start: 25, outcome: plant, objective: 153653508.4966428, statistic: 12.60655613879841, in_set: false, same_as_best: false}
        - {start: 26, outcome: plant, objective: 193527854.47664848, statistic: 278.25689127311585, in_set: false, same_as_best: false}
        - {start: 27, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 28, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 29, outcome: plant, objective: 298595366.95900136, statistic: 196.77133130940277, in_set: false, same_as_best: false}
        - {start: 30, outcome: plant, objective: 239357186.57765847, statistic: 1739.21858319087, in_set: false, same_as_best: false}
        - {start: 31, outcome: plant, objective: 316067775.1008248, statistic: 87.0055480807778, in_set: false, same_as_best: false}
        - {start: 32, outcome: plant, objective: 45385758.53222185, statistic: 185.1814693492576, in_set: false, same_as_best: false}
        - {start: 33, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 34, outcome: plant, objective: 275412410.032488, statistic: 2153.320100905175, in_set: false, same_as_best: false}
        - {start: 35, outcome: plant, objective: 169949587.7953545, statistic: 53.39493885886496, in_set: false, same_as_best: false}
        - {start: 36, outcome: plant, objective: 615139353.0363625, statistic: 2282.659999787388, in_set: false, same_as_best: false}
        - {start: 37, outcome: plant, objective: 414810999.5274164, statistic: 189.8435256383584, in_set: false, same_as_best: false}
        - {start: 38, outcome: plant, objective: 166838861.67355022, statistic: 1.9268317175302023, in_set: true, same_as_best: false}
        - {start: 39, outcome: plant, objective: 234720771.04817224, statistic: 524.084115505493, in_set: false, same_as_best: false}
        - {start: 40, outcome: plant, objective: 177598364.99335134, statistic: 21.99039252919502, in_set: false, same_as_best: false}
        - {start: 41, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 42, outcome: plant, objective: 201410484.05992618, statistic: 31.608087086325007, in_set: false, same_as_best: false}
        - {start: 43, outcome: plant, objective: 170904693.3828787, statistic: 22.032729927045093, in_set: false, same_as_best: false}
        - {start: 44, outcome: plant, objective: 187466164.12184277, statistic: 53.092791998585426, in_set: false, same_as_best: false}
        - {start: 45, outcome: plant, objective: 171984614.61541128, statistic: 0, in_set: true, same_as_best: true}
        - {start: 46, outcome: no_convergence, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 47, outcome: validation_rejected, objective: .nan, statistic: .nan, in_set: false, same_as_best: false}
        - {start: 48, outcome: plant, objective: 180840385.86689615, statistic: 60.290629935773396, in_set: false, same_as_best: false}
      widened:
        J_load: {interval: [0.2903941920714397, 3590.7961927581528], sigma_factor: 1.7484242707988633}
        g_load: {interval: [442.636645282832, 1645.862293290819], sigma_factor: 1.5511664605800737}
        k_s: {interval: [176978.2755686726, 23815806.574508917], sigma_factor: 1.335989595740938}
        k_d: {interval: [387.5453290474007, 563036.2496848677], sigma_factor: 2.0121168459439414}
        J_motor: {interval: [0.0014682439884132336, 0.05354504720382571], sigma_factor: 47.12627786076687}
        b_motor: {interval: [0.02470895216250046, 0.04559412459380159], sigma_factor: 3.531815682572353}
        tau_c_motor: {interval: [1.6266757662027826, 2.2683871856765996], sigma_factor: 1.4559890979369359}
        tau_load_bias: {interval: [-1918.094530846753, -1794.3356726672023], sigma_factor: 3.801310564296807}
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
        J_load: [10.204764114119586, 6.847644842355034, 9.172965976773733, 58.74494992631773, 9.945762069562635, 6.316289280818239, 8.373509550326743, 5.584944950912668, 7.202601684961112, 1087.201600624587]
        g_load: [389.4301789690335, 590.2360470760308, 789.2129083148704, 887.2817980096262, 23.45159543349434, 1054.875320077629, 848.8438510902282, 715.4174484035677, 1558.7662172597131, 829.3374986678236]
        k_s: [1449489.2505417855, 1961947.4801122737, 1438303.5675895251, 1634908.6294156688, 1450168.7452699596, 1466429.346950906, 1450429.2699881431, 1468411.797876581, 2360162.807319408, 1455059.801199284]
        k_d: [8554.579800356261, 6522.436218327238, 7220.904454781631, 34942.152464546714, 8641.812738812238, 6411.168184262764, 6869.453228507356, 4705.470874156169, 6932.945828088866, 22791.594383164254]
        J_motor: [0.044473568096686546, 0.04608662200074647, 0.04740631228653685, 0.051777658497238, 0.04577430177682869, 0.04715722383210988, 0.04891263074498673, 0.0483743669951261, 0.05338227933433009, 0.03270719465518808]
        b_motor: [0.03212042791586528, 0.030489571304556037, 0.030300658807875157, 0.0354885542412928, 0.024558135262661835, 0.026798392378707257, 0.029925820657599016, 0.03251407590500727, 0.035206175788421556, 0.0318266577588213]
        tau_c_motor: [1.8844213437912027, 2.053534380575006, 2.1391425898240284, 2.0934359213266016, 2.0127453654305136, 1.9702161556614757, 1.9653009619642867, 1.8470569051629802, 1.6359945897058845, 1.9535204076318484]
        q_load_offset: [-0.001376361316630095, -0.0010293874764519613, -0.0013838704247113249, -0.0012932887590557764, -0.0013581924112790295, -0.0013645316383336203, -0.0014007800582949079, -0.001371798279773724, -0.0008416324561491852, -0.0013942280391882299]
        tau_load_bias: [-1896.0214978505292, -1884.6367055833314, -1867.8058760618244, -1962.3222769485596, -1907.1509942583607, -1922.225720788204, -1896.4320243911134, -1886.3975115719822, -1765.1871645879626, -1869.470766200725]
      intervals_95:
        J_load: [0.0001266431165160568, 632773.1798621]
        g_load: [0.3104378413954638, 1767037.8137154295]
        k_s: [403461.03993757005, 5161472.33061665]
        k_d: [96.3767976200684, 546835.9358099033]
        J_motor: [0.019121048843510628, 0.10848635635298194]
        b_motor: [0.01494372713182034, 0.06527645731192597]
        tau_c_motor: [1.1986702125963158, 3.2743973185536226]
        q_load_offset: [-0.00281130898087665, 3.4068950056968155e-05]
        tau_load_bias: [-2210.215294254893, -1559.183304683791]
      in_p: []
      widened:
        J_load: {interval: [0.0001266431165160568, 632773.1798621], sigma_factor: 1.8627811142131123}
        g_load: {interval: [0.3104378413954638, 1767037.8137154295], sigma_factor: 9.739904184616154}
        k_d: {interval: [96.3767976200684, 563036.2496848677], sigma_factor: 1}
        J_motor: {interval: [0.0014682439884132336, 0.10848635635298194], sigma_factor: 1}
        b_motor: {interval: [0.01494372713182034, 0.06527645731192597], sigma_factor: 1.9485491397215633}
        tau_c_motor: {interval: [1.1986702125963158, 3.2743973185536226], sigma_factor: 2.54881719282594}
        tau_load_bias: {interval: [-2210.215294254893, -1559.183304683791], sigma_factor: 3.602290061888523}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 76.3228, rmse: 0.0037239261542100907, white: false, lags_outside: 20}, q_motor: {fit_percent: 76.1438, rmse: 0.9923428647441929, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 687393
      non_finite_evaluations: 7
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 1780}
        - {stage: 'full segments', termination: converged, iterations: 89}
        - {stage: 're-solve 1', termination: converged, iterations: 306}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
      - 'the jackknife''s fits do not agree on J_load: its jackknife interval [0.000127, 6.33e+05] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on g_load: its jackknife interval [0.31, 1.77e+06] spans more than a factor 100; the log''s blocks do not determine it'
      - 'the jackknife''s fits do not agree on k_d: its jackknife interval [96.4, 5.47e+05] spans more than a factor 100; the log''s blocks do not determine it'
