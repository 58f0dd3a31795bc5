# Controller gains (ninatune gains file, DESIGN.md section 9).
controller:
  type: nina
  sample_time: 0.001  # s
  inverse_map: {k_s: 927, k_d: 1.54}
  torque_limit: {motor: 6}  # N m; 0 or absent = no limit
  conditional_integration: true
  subsystems:
    - {name: load_1, theta_s: 0.5641324169323123, K: 2.2559126323571497, A: 1.5602777009890155e-06, B: 331.66075594271587, Lambda: 41.93380776187949}
    - {name: motor_1, theta_s: 4.819744513344693, K: 0.11894057031344633, A: 1.2022363599175685e-08, B: 0.2755909754593097, Lambda: 28.342841265534616}
stability:
  theorem: 2
  required_relative_margin: 0.1
  holds: true
  gains_hash: '02c53bb9e4bedd3e'
  computed_for:
    load_1: {theta_s: 0.5641324169323123, K: 2.2559126323571497, A: 1.5602777009890155e-06, B: 331.66075594271587, Lambda: 41.93380776187949}
    motor_1: {theta_s: 4.819744513344693, K: 0.11894057031344633, A: 1.2022363599175685e-08, B: 0.2755909754593097, Lambda: 28.342841265534616}
  subsystems:
    - {name: load_1, K: 2.2559126323571497, K_min: 7.339468872444043e-05, margin: 2.2558392376684253, W_s: 235.81781627984788, F_s: 82.42928472721982, xi_bound: 7.679355303456942, holds: true}
    - {name: motor_1, K: 0.11894057031344633, K_min: 0.002773539792596783, margin: 0.11616703052084955, W_s: 500.82287472769207, F_s: 59.07633397224049, xi_bound: 144.1493349911296, holds: true}
  max_safe_sample_time: 0.0010905077326652578  # s; 0.001139 s fails (5 % resolution)
provenance:
  tool: ninatune tune
  toolkit_version: '0.1.0'
  problem: 'configs/tune/rig.yaml'
  problem_hash: 'c96ce5b0a76fed52'
  plant: 'configs/plants/rig_2kg.yaml'
  plant_hash: '7f097d64b940ae0c'
  start_gains: 'configs/gains/rig_table5.yaml'
  seed: 1
  evaluations: 200
  best_evaluation: 199
  stop_reason: stages_done
  objective: 0.7835584545871752
  start_objective: 1809.25
  status: success
  simulations: 600
  simulation_failures: {diverged: 121, solver_failed: 0, non_finite: 0, budget_exceeded: 0}
  optimizer_stops: {maxeval_reached: 2}
