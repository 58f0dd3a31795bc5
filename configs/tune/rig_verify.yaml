# Verification set of the rig (`ninatune verify --problem configs/tune/rig_verify.yaml`):
# the scenarios of configs/tune/rig.yaml over their full 20 s, as the rig runs them: a 1 kHz
# digital controller that forms its velocities from the encoders (backward differences,
# section7_ramp_swing_encoders.yaml; the exported C controller's nina_step), the 6 N m motor
# limit of the gains file, at 2 kg, at 4 kg (Table 5 plants) and at 2 kg with the 5 N m
# link-side pulse. The free list, objective and search are rig.yaml's (verify reads the
# scenario set, the mode, T_c and the Theorem-2 settings; it searches nothing).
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
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_2kg}
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_4kg,
       plant: ../plants/rig_4kg.yaml}
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_2kg_disturbed,
       disturbances: [{joint: 1, magnitude: 5.0, start: 12.0, stop: 12.5}]}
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
