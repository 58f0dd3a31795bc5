# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 267.42857142857144
  coulomb_velocity: 0.005654  # rad/s on the motor shaft
  parameters:
    J_load: 26.10655418817384  # kg m^2
    b_load: 6.974752741377007e-64  # N m s/rad
    g_load: 447.937937512877  # N m
    k_s: 359561.95963505236  # N m/rad
    k_d: 69.03104935743099  # N m s/rad
    J_motor: 0.046409526796756716  # kg m^2
    b_motor: 0.03165385691327944  # N m s/rad
    tau_c_motor: 1.9359297574032392  # N m
  uncertainty:  # 1-sigma
    J_load: 24.879085381754695
    g_load: 292.86631766044087
    k_s: 341377.34052749636
    k_d: 77.7005518760148
    J_motor: 0.0020833767167012835
    b_motor: 0.0013976278704898365
    tau_c_motor: 0.10243501201947731
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis2_start_no_priors.yaml'
    constants:
      gear_ratio: {value: 267.42857142857144, from: 'reports/kuka/../../configs/identification/kuka_axis2_start_no_priors.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.005654, from: 'reports/kuka/../../configs/identification/kuka_axis2_start_no_priors.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (47.343750000005215 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.003097740495340771, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.8517136485350324e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.003097740495340771, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 0.4938746475704682, b_load: 0.12016077490280795, g_load: 0, k_s: 9636.466264148074, k_d: -1.864110636877293, J_motor: 0.04095073300972679, b_motor: 0.03409170302778607, tau_c_motor: 1.7146316010752507, tau_sensor_offset: 0, q_load_offset: -0.2011467053770008, tau_load_bias: -1937.825587709741}, sigma: {J_load: 0.6274694804535297, b_load: 2.9020837843010376, g_load: 0, k_s: 6125.553455121573, k_d: 100.85856056384051, J_motor: 0.00021227119254745515, b_motor: 0.0004504465072791119, tau_c_motor: 0.02200774150056881, tau_sensor_offset: 0, q_load_offset: 0.0004550800565305513, tau_load_bias: 4.402943097430395}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5198, iterations: 1547, initial_cost: 477247223.099634, final_cost: 6638.180245761283, measurement_residuals: 5002, residual_rms_sigma: 132.0775, loss: none, rk4_substeps: 1, step_stiffness: 35.37730221468595}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 217, bandwidth_s: 0.868, score_rho: 0.9548, sigma_over_white: {J_load: 11.773, g_load: 9.478, k_s: 11.742, k_d: 2.892, J_motor: 10.091, b_motor: 4.898, tau_c_motor: 8.952, q_load_offset: 11.751, tau_load_bias: 11.825}}
    noise_sigma: {q_load: 0.0003673548408795056, q_motor: 0.04005161366234182, tau_load: 1}
    data_noise_sigma: {q_load: 9.303812513109075e-06, q_motor: 0.00023697917198180242}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.7101, 0.9999, 0.9193, 0.5391, -0.2915, 0.5214, 0, 0.9999, 0.7184]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.7101, 0, 1, 0.7027, 0.5989, 0.9453, -0.751, 0.8922, 0, 0.7119, 0.9618]
      - [0.9999, 0, 0.7027, 1, 0.9192, 0.5302, -0.2825, 0.5157, 0, 0.9999, 0.7115]
      - [0.9193, 0, 0.5989, 0.9192, 1, 0.4423, -0.234, 0.4291, 0, 0.9188, 0.5966]
      - [0.5391, 0, 0.9453, 0.5302, 0.4423, 1, -0.7798, 0.8767, 0, 0.5404, 0.8772]
      - [-0.2915, 0, -0.751, -0.2825, -0.234, -0.7798, 1, -0.8548, 0, -0.2955, -0.7944]
      - [0.5214, 0, 0.8922, 0.5157, 0.4291, 0.8767, -0.8548, 1, 0, 0.5251, 0.9005]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9999, 0, 0.7119, 0.9999, 0.9188, 0.5404, -0.2955, 0.5251, 0, 1, 0.721]
      - [0.7184, 0, 0.9618, 0.7115, 0.5966, 0.8772, -0.7944, 0.9005, 0, 0.721, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.0053904472813800395, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0050662706461346695, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -1897.3411946783638, sigma: 33.758487315899195, estimated: true}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 76.3811, rmse: 0.003714759253536798, white: false, lags_outside: 20}, q_motor: {fit_percent: 76.0445, rmse: 0.9964737467934827, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 0}
      residual_evaluations: 225652
      non_finite_evaluations: 0
      covariance: schur_complement_qr
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 292, initial_cost: 477247223.099634, final_cost: 26717542.15227677, weights: data_noise}
        - {stage: 'full segments', termination: no_convergence, iterations: 1000, initial_cost: 6903233021.938838, final_cost: 165951519.201067, weights: data_noise}
        - {stage: 're-solve 1', termination: converged, iterations: 255, initial_cost: 12661.725539370002, final_cost: 6638.180245761283, weights: residuals}
      equation_error_condition_number: 18.76028929414265
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
