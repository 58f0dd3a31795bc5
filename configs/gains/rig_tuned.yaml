# Controller gains (ninatune gains file, DESIGN.md section 9).
controller:
  type: nina
  sample_time: 0.001  # s
  inverse_map: {k_s: 927, k_d: 1.54}
  torque_limit: {motor: 6}  # N m; 0 or absent = no limit
  conditional_integration: true
  subsystems:
    - {name: load_1, theta_s: 0.25296851020737077, K: 1.2965746930124447, A: 0.002891930444984263, B: 317.71036197745735, Lambda: 26.010123820802068}
    - {name: motor_1, theta_s: 9.999999999999993, K: 0.0027523602380392343, A: 1.0432623789264883e-10, B: 0.4570382875693481, Lambda: 148.56655964598414}
stability:
  theorem: 2
  required_relative_margin: 0.1
  holds: true
  gains_hash: 'afce6544fca583b1'
  computed_for:
    load_1: {theta_s: 0.25296851020737077, K: 1.2965746930124447, A: 0.002891930444984263, B: 317.71036197745735, Lambda: 26.010123820802068}
    motor_1: {theta_s: 9.999999999999993, K: 0.0027523602380392343, A: 1.0432623789264883e-10, B: 0.4570382875693481, Lambda: 148.56655964598414}
  subsystems:
    - {name: load_1, K: 1.2965746930124447, K_min: 0.050533444922046755, margin: 1.246041248090398, W_s: 140.99201303625372, F_s: 48.24801370504155, xi_bound: 5.350129295056824, holds: true}
    - {name: motor_1, K: 0.0027523602380392343, K_min: 3.825291664924046e-06, margin: 0.00274853494637431, W_s: 255.91746761478421, F_s: 39.223292581625174, xi_bound: 964.9378302965569, holds: true}
  max_safe_sample_time: 0.0012968395546510097  # s; 0.001354 s fails (5 % resolution)
provenance:
  tool: ninatune tune
  toolkit_version: '0.1.0'
  problem: 'configs/tune/rig.yaml'
  problem_hash: '2305318895ac1f19'
  plant: 'configs/plants/rig_2kg.yaml'
  plant_hash: '7f097d64b940ae0c'
  start_gains: 'configs/gains/rig_table5.yaml'
  seed: 1
  evaluations: 199
  best_evaluation: 193
  stop_reason: stages_done
  objective: 0.6723804762535228
  start_objective: 1809.25
  status: success
  simulations: 597
  simulation_failures: {diverged: 115, solver_failed: 0, non_finite: 0, budget_exceeded: 0}
  optimizer_stops: {maxeval_reached: 2}
