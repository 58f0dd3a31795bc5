# Tuning problem of rig_quick.yaml: a seconds-long tune for tests. Starts from the tuned gains
# (feasible), one 11 s ramp-and-swing (the metric window starts at 10 s), 6 evaluations.
tuning:
  plant: ../plants/rig_2kg.yaml
  start_gains: ../gains/rig_tuned.yaml
  mode: sampled
  sample_time: 0.001
  free:
    - {gain: K,       subsystems: [load_1], bounds: [0.1, 200.0]}
    - {gain: Lambda,  subsystems: [load_1], bounds: [1.0, 100.0]}
  scenarios:
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_nominal, duration: 11.0}
  objective:
    aggregation: worst
    terms:
      max_error: {weight: 1.0, scale: 0.25}
      itae: {weight: 0.2, scale: 0.5}
    failure_penalty: 1000.0
  theorem2: {margin: 0.1, window: 0.1, safety_factor: 1.2}
  search:
    seed: 1
    max_evals: 6
    lhs_points: 2
    global: {algorithm: none, evals: 0}
    local: {algorithm: cobyla, evals: 3, starts: 1}
  simulation: {budget: 60.0}
