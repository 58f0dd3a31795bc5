# Controller gains (ninatune gains file, DESIGN.md section 9).
controller:
  type: nina
  sample_time: 0.001  # s
  inverse_map: {k_s: 927, k_d: 1.54}
  torque_limit: {motor: 6}  # N m; 0 or absent = no limit
  conditional_integration: true
  subsystems:
    - {name: load_1, theta_s: 0.630995426508496, K: 2.977083398760433, A: 3.0780830459558366e-05, B: 570.4126905786977, Lambda: 33.28804850907353}
    - {name: motor_1, theta_s: 3.3120385316374703, K: 0.1344689311708554, A: 5.327968143757686e-09, B: 0.0633470867697924, Lambda: 81.14061636871698}
stability:
  theorem: 2
  required_relative_margin: 0.1
  holds: true
  gains_hash: 'b1cda6106bcc30f1'
  computed_for:
    load_1: {theta_s: 0.630995426508496, K: 2.977083398760433, A: 3.0780830459558366e-05, B: 570.4126905786977, Lambda: 33.28804850907353}
    motor_1: {theta_s: 3.3120385316374703, K: 0.1344689311708554, A: 5.327968143757686e-09, B: 0.0633470867697924, Lambda: 81.14061636871698}
  subsystems:
    - {name: load_1, K: 2.977083398760433, K_min: 0.0004930128951053619, margin: 2.9765903858653275, W_s: 184.44728860967714, F_s: 50.240682843837654, xi_bound: 6.253018392546451, holds: true}
    - {name: motor_1, K: 0.1344689311708554, K_min: 0.004266522510622045, margin: 0.13020240866023336, W_s: 448.69688979978315, F_s: 39.73725928300025, xi_bound: 106.83528445259766, holds: true}
  max_safe_sample_time: 0.0016817928305074292  # s; 0.001756 s fails (5 % resolution)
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
  best_evaluation: 162
  stop_reason: stages_done
  objective: 0.8840050722985108
  start_objective: 1809.25
  status: success
  simulations: 597
  simulation_failures: {diverged: 129, solver_failed: 0, non_finite: 0, budget_exceeded: 0}
  optimizer_stops: {maxeval_reached: 2}
