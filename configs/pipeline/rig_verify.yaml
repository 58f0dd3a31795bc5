# Verification set of the bundled pipeline (configs/pipeline/rig.yaml, `verify: {problem:
# rig_verify.yaml}`): the scenarios of rig_tune.yaml over their full 20 s on the IDENTIFIED
# plant (`ninatune run` replaces `plant`), sampled at 1 kHz with encoder-difference velocities
# as the exported C controller runs (section7_ramp_swing_encoders.yaml). Verify reads the
# scenario set, mode, T_c and Theorem-2 settings; the rest is rig_tune.yaml's.
tuning:
  plant: ../plants/rig_2kg.yaml
  start_gains: ../gains/rig_table5.yaml
  mode: sampled
  sample_time: 0.001
  free:
    - {gain: theta_s, subsystems: [load_1], bounds: [0.01, 10.0]}
    - {gain: K,       subsystems: [load_1], bounds: [0.1, 200.0]}
    - {gain: A,       subsystems: [load_1], bounds: [1.0e-8, 1.0e-2]}
    - {gain: B,       subsystems: [load_1], bounds: [1.0, 1.0e5]}
    - {gain: Lambda,  subsystems: [load_1], bounds: [1.0, 100.0]}
    - {gain: theta_s, subsystems: [motor_1], bounds: [0.01, 10.0]}
    - {gain: K,       subsystems: [motor_1], bounds: [1.0e-3, 0.5]}
    - {gain: A,       subsystems: [motor_1], bounds: [1.0e-10, 1.0e-4]}
    - {gain: B,       subsystems: [motor_1], bounds: [1.0e-3, 1.0e2]}
    - {gain: Lambda,  subsystems: [motor_1], bounds: [1.0, 500.0]}
  scenarios:
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_nominal}
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_heavy,
       load_scale: 1.6}
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_disturbed,
       disturbances: [{joint: 1, magnitude: 5.0, start: 12.0, stop: 12.5}]}
  covariance_samples: {count: 1, seed: 1}
  objective:
    aggregation: worst
    terms:
      max_error: {weight: 1.0, scale: 0.25}       # deg: 1.0 = the paper's 0.25 deg
      itae: {weight: 0.2, scale: 0.5}             # rad s^2
      chattering: {weight: 0.05, scale: 10.0}     # N m/s at the motor shaft
    failure_penalty: 1000.0
  theorem2: {margin: 0.1, window: 0.1, safety_factor: 1.2}
  search:
    seed: 1
    max_evals: 200
    lhs_points: 40
    global: {algorithm: isres, evals: 80, population: 20}
    local: {algorithm: cobyla, evals: 40, starts: 2}
  simulation: {budget: 60.0}
