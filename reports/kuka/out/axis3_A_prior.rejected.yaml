# Plant model (ninatune plant file, DESIGN.md section 9).
plant:
  model: flexible_joint_rig
  gear_ratio: 252.33333333333334
  coulomb_velocity: 0.0250182  # rad/s on the motor shaft
  parameters:
    J_load: 74.82327797804003  # kg m^2
    b_load: 6.843800219624854e-31  # N m s/rad
    g_load: 11965.599471472193  # N m
    k_s: 40708959.61831647  # N m/rad
    k_d: 17355.97920518906  # N m s/rad
    J_motor: 0.35019561152183337  # kg m^2
    b_motor: 6.688934440827886e-47  # N m s/rad
    tau_c_motor: 5.43461180741026  # N m
  uncertainty:  # 1-sigma
    J_load: 3.436631305638011
    b_load: 1124.0932906938936
    g_load: 112.06792569062532
    k_s: 1863384.4345371334
    k_d: 1368.7941301600802
    J_motor: 0.0039020319652232414
    b_motor: 0.01791664966206597
    tau_c_motor: 0.18826439663243788
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [11.810434730891222, 9.551448525113743, 26.32106109914278, 6401129.269552724, 2720.5153510424607, 0.0005152994765691755, -1.616940647062641e-05, -0.0075075604072419155]
    - [9.551448525113743, 1263585.726183026, 69.27460796170828, 826874.8759259786, -1250776.8740380425, 0.002593106775565862, -19.834212898309076, 0.7205048299404788]
    - [26.32106109914278, 69.27460796170828, 12559.219968599518, 14429962.458159467, 6119.784631181788, 0.326139843642729, 0.06509544897146352, -3.4730439636567256]
    - [6401129.269552724, 826874.8759259786, 14429962.458159467, 3472201550875.273, 1479155154.8981113, 287.0525513203378, 61.256394428017, -4150.433605251997]
    - [2720.5153510424607, -1250776.8740380425, 6119.784631181788, 1479155154.8981113, 1873597.3707606907, 0.12129963161332359, 19.664027406380775, -2.380709372413773]
    - [0.0005152994765691755, 0.002593106775565862, 0.326139843642729, 287.0525513203378, 0.12129963161332359, 1.522585345762395e-05, 3.1419371470325834e-06, -0.00016941790509489405]
    - [-1.616940647062641e-05, -19.834212898309076, 0.06509544897146352, 61.256394428017, 19.664027406380775, 3.1419371470325834e-06, 0.0003210063351132087, -0.00047213455947667314]
    - [-0.0075075604072419155, 0.7205048299404788, -3.4730439636567256, -4150.433605251997, -2.380709372413773, -0.00016941790509489405, -0.00047213455947667314, 0.03544348303937588]
  identification:
    method: output_error (multiple shooting in two stages, segment_duration / 4 then segment_duration; RK4 at decimation x the log period, ZOH torque)
    logs: ['reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv']
    spec: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml'
    constants:
      gear_ratio: {value: 252.33333333333334, from: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml (identification.constants)'}
      coulomb_velocity: {value: 0.0250182, from: 'reports/kuka/../../configs/identification/kuka_axis3_prior.yaml (identification.constants)'}
    preprocessing: {low_pass: zero-phase Butterworth (forward-backward), order: 4, cutoff_hz: 50.00000000000551, cutoff_from: 'data: 2 x the 95 % energy frequency of the position increments, at least 2 x the joint mode seen in the deflection (44.218750000004874 Hz)', derivatives: central differences, decimation: 1, trim_start_s: 0, trim_end_s: 0}
    alignment: estimated
    channel_delays: {q_load: 0.002983005625052247, tau_motor: 0}
    channel_delays_sigma: {q_load: 1.7430013181199432e-05, tau_motor: 0.0024926115477803892}
    channel_delay_rule: 'an estimate below half a sample period is not applied'
    channel_delay_estimates: {q_load: {estimate: 0.002983005625052247, applied: true, at_limit: false, method: 'smallest deflection'}, tau_motor: {estimate: 0.00045643478465210753, applied: false, at_limit: false, method: 'equation error'}}
    equation_error:
      values: {values: {J_load: 778.6465022832374, b_load: 0, g_load: 4064.26835679089, k_s: -1381179.861472741, k_d: 272.3296683259618, J_motor: 0.030863202755940296, b_motor: 0, tau_c_motor: 3.8291689509704345, tau_sensor_offset: 0, q_load_offset: .nan}, sigma: {J_load: 58.39255393485772, b_load: 0, g_load: 87.98392290511936, k_s: 183813.0593398092, k_d: 7253.252626555857, J_motor: 0.001761180853011822, b_motor: 0, tau_c_motor: 0.09222625550822966, tau_sensor_offset: 0, q_load_offset: .nan}}
    output_error: {status: converged, segments: 50, segment_duration_s: 0.2, decimation: 1, residuals: 5199, iterations: 563, initial_cost: 57453665929.17163, final_cost: 7046.690576903484, loss: none}
    noise_sigma: {q_load: 0.00022691323675129606, q_motor: 0.05353746339634232, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, 0.0025, 0.0683, 0.9996, 0.5783, 0.0384, -0.0003, -0.0116, 0, 0.4553]
      - [0.0025, 1, 0.0005, 0.0004, -0.8129, 0.0006, -0.9848, 0.0034, 0, 0.0008]
      - [0.0683, 0.0005, 1, 0.0691, 0.0399, 0.7458, 0.0324, -0.1646, 0, -0.061]
      - [0.9996, 0.0004, 0.0691, 1, 0.5799, 0.0395, 0.0018, -0.0118, 0, 0.4555]
      - [0.5783, -0.8129, 0.0399, 0.5799, 1, 0.0227, 0.8018, -0.0092, 0, 0.2637]
      - [0.0384, 0.0006, 0.7458, 0.0395, 0.0227, 1, 0.0449, -0.2306, 0, -0.0511]
      - [-0.0003, -0.9848, 0.0324, 0.0018, 0.8018, 0.0449, 1, -0.14, 0, -0.0028]
      - [-0.0116, 0.0034, -0.1646, -0.0118, -0.0092, -0.2306, -0.14, 1, 0, 0.0101]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [0.4553, 0.0008, -0.061, 0.4555, 0.2637, -0.0511, -0.0028, 0.0101, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.002318318822145753, tau_load: 0}
    sensor_offsets_sigma: {q_load: 7.015103003817529e-06, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 1863384.4345371334, posterior_over_prior_sigma: 0.8101671454509276}
    not_identifiable: []
    min_fit_percent: 50
    fit:
      estimation:
        - {log: 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv', channels: {q_load: {fit_percent: 33.118, rmse: 0.199447672656694, white: false, lags_outside: 20}, q_motor: {fit_percent: 33.1308, rmse: 50.30420520243127, white: false, lags_outside: 20}}}
    numerical_outcomes:
      faults: {no_excitation: 0, not_identifiable: 0, fit_failed: 0, no_convergence: 0, non_finite_model: 0, covariance_failed: 0, not_physical: 0, validation_rejected: 1}
      residual_evaluations: 101514
      non_finite_evaluations: 8
      covariance: schur_complement
      at_zero: []
      solves:
        - {stage: 'short segments', termination: no_convergence, iterations: 200}
        - {stage: 'full segments', termination: no_convergence, iterations: 200}
        - {stage: 're-solve 1', termination: converged, iterations: 163}
      equation_error_condition_number: 56.51884969815851
    warnings:
      - 'reports/kuka/../../../shared/datasets/kuka_kr300/kuka_A_axes23.csv: the velocity changes sign only once: tau_c_motor is seen at a single reversal, so it is poorly separated from the offset and viscous friction'
