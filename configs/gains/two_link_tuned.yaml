# Controller gains (ninatune gains file, DESIGN.md section 9).
controller:
  type: nina
  inverse_map:  # per joint
    - {k_s: 120, k_d: 0.0679}
    - {k_s: 100, k_d: 0.0369}
  conditional_integration: true
  subsystems:
    - {name: load_1, theta_s: 11.093006880801926, K: 12.176070994539197, A: 0.011018456359675093, B: 2476.560616216692, Lambda: 8.73007835927822}
    - {name: motor_1, theta_s: 0.4750374894722693, K: 4.7518666037663815, A: 0.01233233485404293, B: 7243.4080872605955, Lambda: 4.244848575470969}
    - {name: load_2, theta_s: 11.093006880801926, K: 12.176070994539197, A: 0.011018456359675093, B: 2476.560616216692, Lambda: 8.73007835927822}
    - {name: motor_2, theta_s: 0.4750374894722693, K: 4.7518666037663815, A: 0.01233233485404293, B: 7243.4080872605955, Lambda: 4.244848575470969}
stability:
  theorem: 2
  required_relative_margin: 0.1
  holds: true
  gains_hash: '898e59e58d4fb6d6'
  computed_for:
    load_1: {theta_s: 11.093006880801926, K: 12.176070994539197, A: 0.011018456359675093, B: 2476.560616216692, Lambda: 8.73007835927822}
    motor_1: {theta_s: 0.4750374894722693, K: 4.7518666037663815, A: 0.01233233485404293, B: 7243.4080872605955, Lambda: 4.244848575470969}
    load_2: {theta_s: 11.093006880801926, K: 12.176070994539197, A: 0.011018456359675093, B: 2476.560616216692, Lambda: 8.73007835927822}
    motor_2: {theta_s: 0.4750374894722693, K: 4.7518666037663815, A: 0.01233233485404293, B: 7243.4080872605955, Lambda: 4.244848575470969}
  subsystems:
    - {name: load_1, K: 12.176070994539197, K_min: 0.19404907369886001, margin: 11.982021920840337, W_s: 361.4087303404776, F_s: 209.39268778250084, xi_bound: 18.29190368532994, holds: true}
    - {name: motor_1, K: 4.7518666037663815, K_min: 0.5063593749560047, margin: 4.245507228810377, W_s: 887.414823936337, F_s: 634.1431124032481, xi_bound: 9.964660111467474, holds: true}
    - {name: load_2, K: 12.176070994539197, K_min: 0.022398866723812503, margin: 12.153672127815385, W_s: 69.8896548281583, F_s: 123.50440917878028, xi_bound: 7.986883155011007, holds: true}
    - {name: motor_2, K: 4.7518666037663815, K_min: 0.10650894919569685, margin: 4.6453576545706845, W_s: 480.6207162143987, F_s: 138.69477162023125, xi_bound: 7.01060676021445, holds: true}
provenance:
  tool: ninatune tune
  toolkit_version: '0.1.0'
  problem: 'configs/tune/two_link.yaml'
  problem_hash: '740fd580e21e61f7'
  plant: 'configs/plants/two_link_table1.yaml'
  plant_hash: '51221b02dab3d3ae'
  start_gains: 'configs/gains/two_link_table2.yaml'
  seed: 1
  evaluations: 120
  best_evaluation: 90
  stop_reason: stages_done
  objective: 2.5202344047605565
  start_objective: 6.049985893769365
  status: success
