# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 73.75730711262986  # kg m^2
    b_load: 2.1941235932449637e-50  # N m s/rad
    g_load: 0  # N m
    k_s: 973767.2986080586  # N m/rad
    k_d: 47413.44350364783  # N m s/rad
    J_motor: 0.029201091482628744  # kg m^2
    b_motor: 0.0006628254590382707  # N m s/rad
    tau_c_motor: 2.6524672333494532  # N m
  uncertainty:  # 1-sigma
    J_load: 13.800243072635487
    b_load: 76.98760948519615
    k_s: 352067.8288183675
    k_d: 2371.6958256132043
    J_motor: 0.0013536637549930498
    b_motor: 0.002657699370163218
    tau_c_motor: 0.13104518514108798
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_damping_prior.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_damping_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_damping_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (28.59375000000315 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002917960675005987, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.5363416270610753e-05, tau_motor: .inf}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002917960675005987, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.031964996237076354, applied: false, at_limit: true, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 72.12558187350866, b_load: 14.420402788776997, g_load: 0, k_s: 988669.3956763484, k_d: 21.79104448659791, J_motor: 0.020525136015284665, b_motor: 0.01298625129861942, tau_c_motor: 1.9153369935680413, tau_sensor_offset: 0, q_load_offset: -0.0003455647941023566, tau_load_bias: -2861.266922378062}, sigma: {J_load: 5.144559393910953, b_load: 12.429977378400395, g_load: 0, k_s: 36363.353311286344, k_d: 815.0243124415514, J_motor: 0.0001948265650893255, b_motor: 0.0005585917205484943, tau_c_motor: 0.024789303274290762, tau_sensor_offset: 0, q_load_offset: 9.378311702893355e-05, tau_load_bias: 4.586635051628674}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5200, iterations: 1409, initial_cost: 7561186799.578977, final_cost: 1486706189.1266234, measurement_residuals: 5002, residual_rms_sigma: 456.3136, loss: none, rk4_substeps: 1, step_stiffness: 14.922400345910779}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 74, bandwidth_s: 0.296, score_rho: 0.9368, sigma_over_white: {J_load: 3.161, b_load: 1.165, k_s: 2.97, k_d: 1.193, J_motor: 5.285, b_motor: 2.238, tau_c_motor: 5.759, q_load_offset: 2.95, tau_load_bias: 5.388}}
    noise_sigma: {q_load: 0.00039544519505576437, q_motor: 0.10430203199674047, tau_load: 1}
    data_noise_sigma: {q_load: 8.588040516141045e-07, q_motor: 0.00023069091078782163}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, -0.04, 0, 0.5993, 0.5463, 0.4197, 0.0423, -0.0717, 0, 0.5893, -0.932]
      - [-0.04, 1, 0, 0.1106, -0.0992, 0.0159, -0.4239, 0.221, 0, 0.1169, 0.0113]
      - [0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5993, 0.1106, 0, 1, 0.4375, 0.4825, -0.2178, 0.186, 0, 0.9998, -0.5733]
      - [0.5463, -0.0992, 0, 0.4375, 1, 0.0933, -0.0109, 0.0649, 0, 0.4376, -0.248]
      - [0.4197, 0.0159, 0, 0.4825, 0.0933, 1, -0.2711, 0.2882, 0, 0.483, -0.5299]
      - [0.0423, -0.4239, 0, -0.2178, -0.0109, -0.2711, 1, -0.8587, 0, -0.231, -0.0799]
      - [-0.0717, 0.221, 0, 0.186, 0.0649, 0.2882, -0.8587, 1, 0, 0.2004, 0.1535]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.5893, 0.1169, 0, 0.9998, 0.4376, 0.483, -0.231, 0.2004, 0, 1, -0.5612]
      - [-0.932, 0.0113, 0, -0.5733, -0.248, -0.5299, -0.0799, 0.1535, 0, -0.5612, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: -0.00036287380702114137, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.0010541690065702046, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: -2879.5917402105224, sigma: 23.32460051074581, estimated: true}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 352067.8288183675, posterior_over_prior_sigma: 0.15307296905146414}
      k_d: {mean: 2000, sigma: 2000, posterior_sigma: 2371.6958256132043, posterior_over_prior_sigma: 1.1858479128066022}
    not_identifiable:
      - {parameter: k_d, decided_by: prior, reason: 'the data''s information on it is 0 of its prior''s (posterior variance 1.41 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 6.3e-05 rad, 1.54e+04 times the load encoder''s smallest step (4.1e-09 rad)'}
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_C_axes23.csv', channels: {q_load: {fit_percent: 63.343, rmse: 0.0066785159170347965, white: false, lags_outside: 20}, q_motor: {fit_percent: 63.8295, rmse: 1.6814503156758211, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 449390
      non_finite_evaluations: 2
      covariance: schur_complement
      at_zero: [g_load]
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 1000}
        - {stage: 'full segments', termination: converged, iterations: 409}
      equation_error_condition_number: 116.65580070697906
    warnings:
      - 'the delay of tau_motor is not resolved: its estimate (32 ms, equation error) is at the end of the search range of +-8 samples, so model error rather than timing decides it; not applied (give it in the spec: identification.alignment: {tau_motor: <s>})'
      - 'k_d is not identifiable from this log: the data''s information on it is 0 of its prior''s (posterior variance 1.41 of the prior''s, in log units, above one half): the prior on k_d decides it, not the log; the spring deflection q_motor/eta - q_load varies by RMS 6.3e-05 rad, 1.54e+04 times the load encoder''s smallest step (4.1e-09 rad)'
      - 'the fit drove g_load to zero, its lower limit: the data put it at 0 (no interval)'
