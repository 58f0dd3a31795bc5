# Plant model REJECTED by identify (ninatune plant file, DESIGN.md section 9): for
# inspection only, not a result; plant.rejected says why, and no command reads the
# file while that key is there.
plant:
  rejected:
    - 'validation_rejected: the identified plant''s free-run fit over 0.5 s windows (validation_horizon) on the estimation log(s) is below min_fit_percent 50 % (identification.min_fit_percent in the spec, or --min-fit-percent): q_load 40.77 % on /tmp/tmp.bQruolEG8Q/kuka_B_axes23.csv, q_motor 41.3 % on /tmp/tmp.bQruolEG8Q/kuka_B_axes23.csv; the model does not reproduce the log (check the channel delays, units and the fit''s warnings)'
    - 'validation_rejected: the output-error fit''s residual RMS is 456.077 noise sigmas over its 5002 output residuals (the data''s noise levels, from the channels'' high-frequency content: q_load 1.06e-06, q_motor 0.000247), above max_residual_rms 300 (identification.max_residual_rms in the spec, or --max-residual-rms): the fit does not explain its log (one that does measures of order 1). Likely causes: a local minimum (a start far from the solution, or a prior the data contradict: give initial values or priors); a model that lacks an effect of the rig; a fixed parameter held at a value the log contradicts (fixed: tau_sensor_offset); or noise levels below the log''s real noise (a quantised encoder whose steps the filter hides)'
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 54.87666275083246  # kg m^2
    b_load: 0  # N m s/rad
    g_load: 12373.299625614834  # N m
    k_s: 2767859.092174199  # N m/rad
    k_d: 2286.482964716896  # N m s/rad
    J_motor: 0.0513976358679924  # kg m^2
    b_motor: 0.003632878519882267  # N m s/rad
    tau_c_motor: 3.0670804001352696  # N m
  uncertainty:  # 1-sigma
    J_load: 7.672957435436801
    g_load: 2979.312229525686
    k_s: 377312.1838928038
    k_d: 804.9767079475771
    J_motor: 0.005677065961935853
    b_motor: 0.003435708957698316
    tau_c_motor: 0.25632276811041627
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['/tmp/tmp.bQruolEG8Q/kuka_B_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_scale_priors_signed_gravity.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (39.53125000000435 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0.0020138887549320597}
    channel_delays_sigma: {q_load: 2.2774683568120398e-05, tau_motor: 0.0003611789546764062}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.0020138887549320597, applied: true, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 61.44334819430261, b_load: 0, g_load: 12832.31188295259, k_s: 2887372.4778403733, k_d: -429.41346463691787, J_motor: 0.027740002110100043, b_motor: 0.0173125800739099, tau_c_motor: 1.9037798815171665, tau_sensor_offset: 0, q_load_offset: 0.0014551402517804526, tau_load_bias: 9768.48625987587}, sigma: {J_load: 10.03645534017892, b_load: 0, g_load: 245.76878608527474, k_s: 45730.945322068794, k_d: 1351.9734804006414, J_motor: 0.0005573742426387805, b_motor: 0.0005752833817399048, tau_c_motor: 0.029337138912970816, tau_sensor_offset: 0, q_load_offset: 3.782751946850824e-05, tau_load_bias: 238.72887928918732}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5201, iterations: 197, initial_cost: 1306569727.5529158, final_cost: 2520234232.1098804, measurement_residuals: 5002, residual_rms_sigma: 456.077, loss: none, rk4_substeps: 1, step_stiffness: 10.977477977288537}
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 30, bandwidth_s: 0.12, score_rho: 0.8069, sigma_over_white: {J_load: 1.335, g_load: 7.187, k_s: 1.383, k_d: 1.946, J_motor: 4.339, b_motor: 3.342, tau_c_motor: 4.739, q_load_offset: 1.438, tau_load_bias: 7.275}}
    noise_sigma: {q_load: 0.0004736669999376889, q_motor: 0.11478113318910184, tau_load: 1}
    data_noise_sigma: {q_load: 1.0575464194167766e-06, q_motor: 0.00024731064872957965}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset, tau_load_bias]
    correlation:
      - [1, 0, 0.5213, 0.9755, 0.3454, -0.6722, -0.1212, 0.0947, 0, 0.9639, 0.5198]
      - [0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      - [0.5213, 0, 1, 0.6158, 0.0991, -0.8568, -0.4693, 0.574, 0, 0.6646, 1]
      - [0.9755, 0, 0.6158, 1, 0.3969, -0.7219, -0.1483, 0.1474, 0, 0.9963, 0.6148]
      - [0.3454, 0, 0.0991, 0.3969, 1, -0.0862, 0.0948, -0.0775, 0, 0.3811, 0.0986]
      - [-0.6722, 0, -0.8568, -0.7219, -0.0862, 1, 0.2414, -0.2482, 0, -0.7452, -0.8557]
      - [-0.1212, 0, -0.4693, -0.1483, 0.0948, 0.2414, 1, -0.8808, 0, -0.1834, -0.4699]
      - [0.0947, 0, 0.574, 0.1474, -0.0775, -0.2482, -0.8808, 1, 0, 0.1961, 0.5757]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0]
      - [0.9639, 0, 0.6646, 0.9963, 0.3811, -0.7452, -0.1834, 0.1961, 0, 1, 0.664]
      - [0.5198, 0, 1, 0.6148, 0.0986, -0.8557, -0.4699, 0.5757, 0, 0.664, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.001456899500307462, tau_load: 0}
    sensor_offsets_sigma: {q_load: 0.00013929694068635877, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    load_bias: {value: 9327.52252104131, sigma: 2923.4055922328007, estimated: true}
    gravity_sign: any
    priors:
      k_s: {kind: log_normal, median: 900000, factor: 5, posterior_sigma: 377312.1838928038, posterior_sigma_log: 0.13631914462683822, posterior_over_prior_sigma: 0.0846998468059388}
      k_d: {kind: log_normal, median: 1000, factor: 7, posterior_sigma: 804.9767079475771, posterior_sigma_log: 0.352058913348277, posterior_over_prior_sigma: 0.18092249198617524}
      q_load_offset: {mean: 0, sigma: 0.01, posterior_sigma: 0.00013929694068635877, posterior_over_prior_sigma: 0.013929694068635876}
    not_identifiable: []
    min_fit_percent: 50
    max_residual_rms: 300
    validation_horizon_s: 0.5
    fit:
      estimation:
        - {log: '/tmp/tmp.bQruolEG8Q/kuka_B_axes23.csv', channels: {q_load: {fit_percent: 40.7724, rmse: 0.006874397202195373, white: false, lags_outside: 20}, q_motor: {fit_percent: 41.2991, rmse: 1.7274798928988289, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 2}
      residual_evaluations: 61925
      non_finite_evaluations: 3
      covariance: schur_complement
      at_zero: [b_load]
      solves:
        - {stage: 'short segments', termination: converged, iterations: 163, initial_cost: 1306569727.5529158, final_cost: 65855963.19586714, weights: data_noise}
        - {stage: 'full segments', termination: converged, iterations: 34, initial_cost: 39668045215.868004, final_cost: 2520234232.1098804, weights: data_noise}
      equation_error_condition_number: 189.55529089519567
    warnings:
      - '/tmp/tmp.bQruolEG8Q/kuka_B_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
      - 'the fit drove b_load to zero, its lower limit: the data put it at 0 (no interval)'
