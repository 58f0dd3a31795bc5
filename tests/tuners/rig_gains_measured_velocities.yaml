# Test fixture: the rig gains shipped before configs/gains/rig_tuned.yaml was re-tuned with
# encoder-difference velocities (tuned with measured velocities, configs/tune/rig.yaml of that
# time). tests/tuners/monte_carlo_verify_test.cc builds its Theorem-2 margin construction on
# them (the default verification set, measured velocities, where they hold).
# Controller gains (ninatune gains file, DESIGN.md section 9).
controller:
  type: nina
  sample_time: 0.001  # s
  inverse_map: {k_s: 927, k_d: 1.54}
  torque_limit: {motor: 6}  # N m; 0 or absent = no limit
  conditional_integration: true
  subsystems:
    - {name: load_1, theta_s: 0.7083765505040283, K: 4.8945691392724555, A: 7.735228744673825e-07, B: 455.70574156345236, Lambda: 39.88679354933127}
    - {name: motor_1, theta_s: 0.3924161596591542, K: 0.09532647284306613, A: 3.0036719398543746e-09, B: 0.029267048973724192, Lambda: 23.07900026824747}
stability:
  theorem: 2
  required_relative_margin: 0.1
  holds: true
  gains_hash: 'b93abb618e305376'
  computed_for:
    load_1: {theta_s: 0.7083765505040283, K: 4.8945691392724555, A: 7.735228744673825e-07, B: 455.70574156345236, Lambda: 39.88679354933127}
    motor_1: {theta_s: 0.3924161596591542, K: 0.09532647284306613, A: 3.0036719398543746e-09, B: 0.029267048973724192, Lambda: 23.07900026824747}
  subsystems:
    - {name: load_1, K: 4.8945691392724555, K_min: 3.382228069497545e-05, margin: 4.89453531699176, W_s: 262.7996293913517, F_s: 103.14684928060514, xi_bound: 6.1672098892190865, holds: true}
    - {name: motor_1, K: 0.09532647284306613, K_min: 0.006257101482169745, margin: 0.08906937136089638, W_s: 491.57534446108957, F_s: 47.1633532022816, xi_bound: 46.53763340480869, holds: true}
provenance:
  tool: ninatune tune
  toolkit_version: '0.1.0'
  problem: 'configs/tune/rig.yaml'
  problem_hash: '8385ccdcc433b3a5'
  plant: 'configs/plants/rig_2kg.yaml'
  plant_hash: '7f097d64b940ae0c'
  start_gains: 'configs/gains/rig_table5.yaml'
  seed: 1
  evaluations: 198
  best_evaluation: 154
  stop_reason: stages_done
  objective: 0.8711238329231031
  start_objective: 1809.25
  status: success
