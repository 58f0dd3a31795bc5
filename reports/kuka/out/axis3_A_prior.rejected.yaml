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
    J_load: 27.709102210130894
    b_load: 4839.710466680975
    g_load: 1223.4314391761632
    k_s: 15044339.685892906
    k_d: 8908.260590299584
    J_motor: 0.043678580252225235
    b_motor: 0.08022474992075197
    tau_c_motor: 1.1022352649805283
  covariance:  # parameter order: J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor
    - [767.7943452914808, -33293.09524809144, 12213.791527305548, 416863525.25976866, 210659.26741077242, 0.1818199409926196, 0.46432165032710293, 1.9655431138811528]
    - [-33293.09524809144, 23422797.401301373, -7333.664041438975, -18132049417.711018, -30901837.452913, -8.679904810492818, -369.9962369655767, -730.7610601409039]
    - [12213.791527305548, -7333.664041438975, 1496784.4863646578, 6625878708.393055, 2838099.462157227, 49.58304248982877, 5.989254934944681, 87.68164391115594]
    - [416863525.25976866, -18132049417.711018, 6625878708.393055, 226332156584532.28, 114430121656.07047, 98746.0185162134, 252573.318302103, 1088453.6528723675]
    - [210659.26741077242, -30901837.452913, 2838099.462157227, 114430121656.07047, 79357106.74468468, 50.840177831007466, 474.08781084688314, 1186.2347617868593]
    - [0.1818199409926196, -8.679904810492818, 49.58304248982877, 98746.0185162134, 50.840177831007466, 0.0019078183728500804, 0.00026366210075248406, 0.012682047396157567]
    - [0.46432165032710293, -369.9962369655767, 5.989254934944681, 252573.318302103, 474.08781084688314, 0.00026366210075248406, 0.006436010499847194, 0.0018858460940816917]
    - [1.9655431138811528, -730.7610601409039, 87.68164391115594, 1088453.6528723675, 1186.2347617868593, 0.012682047396157567, 0.0018858460940816917, 1.2149225793666951]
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
    uncertainty: {method: hac, kernel: bartlett, bandwidth_samples: 333, bandwidth_s: 1.332, score_rho: 0.9424, sigma_over_white: {J_load: 8.063, b_load: 4.305, g_load: 10.917, k_s: 8.074, k_d: 6.508, J_motor: 11.194, b_motor: 4.478, tau_c_motor: 5.855, q_load_offset: 6.742}}
    noise_sigma: {q_load: 0.00022691323675129606, q_motor: 0.05353746339634232, tau_load: 1}
    parameter_order: [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset, q_load_offset]
    correlation:
      - [1, -0.2483, 0.3603, 1, 0.8534, 0.1502, 0.2089, 0.0644, 0, -0.1486]
      - [-0.2483, 1, -0.0012, -0.249, -0.7168, -0.0411, -0.9529, -0.137, 0, 0.1493]
      - [0.3603, -0.0012, 1, 0.36, 0.2604, 0.9279, 0.061, 0.065, 0, 0.1266]
      - [1, -0.249, 0.36, 1, 0.8538, 0.1503, 0.2093, 0.0656, 0, -0.1477]
      - [0.8534, -0.7168, 0.2604, 0.8538, 1, 0.1307, 0.6634, 0.1208, 0, -0.1873]
      - [0.1502, -0.0411, 0.9279, 0.1503, 0.1307, 1, 0.0752, 0.2634, 0, 0.4022]
      - [0.2089, -0.9529, 0.061, 0.2093, 0.6634, 0.0752, 1, 0.0213, 0, -0.2518]
      - [0.0644, -0.137, 0.065, 0.0656, 0.1208, 0.2634, 0.0213, 1, 0, 0.653]
      - [0, 0, 0, 0, 0, 0, 0, 0, 1, 0]
      - [-0.1486, 0.1493, 0.1266, -0.1477, -0.1873, 0.4022, -0.2518, 0.653, 0, 1]
    torque_sensor_offset: {value: 0, sigma: 0, estimated: false}
    sensor_offsets: {q_load: 0.002318318822145753, tau_load: 0}
    sensor_offsets_sigma: {q_load: 4.7292572587748266e-05, tau_load: 0}
    sensor_offsets_estimated: {q_load: true, tau_load: false}
    priors:
      k_s: {mean: 4600000, sigma: 2300000, posterior_sigma: 15044339.685892906, posterior_over_prior_sigma: 6.541017254736046}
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
