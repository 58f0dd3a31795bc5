# Tuning problem: the single-joint rig of the paper's Section 7 as a real rig runs it, a
# 1 kHz digital controller (T_c = 1 ms, zero-order hold) with the 6 N m motor torque limit of
# the start gains file (an assumption, DESIGN.md section 3) and conditional integration, that
# forms its velocities from the encoders (backward differences of consecutive samples,
# section7_ramp_swing_encoders.yaml), as the exported C controller's nina_step does: gains
# tuned with measured velocities can diverge on such a rig.
# Scenario set: the Section 7.2 ramp-and-swing at 2 kg and at 4 kg end load (Table 5 plants),
# and the 2 kg case with a 5 N m link-side disturbance pulse during the swing. The runs are
# cut at 16 s for speed (the swing phase from 10 s holds 4.8 periods of 0.8 Hz); `verify
# --problem rig_verify.yaml` checks the same set over the full 20 s.
# Start: the paper's Table 5 gains, clamped into the bounds. They diverge at 1 kHz (their
# motor-side adaptation gain B = 1e5 against J_motor = 4.65e-4 kg m^2 puts an adaptive pole
# far beyond the 1 kHz sampling), so the search starts from a failed point and must find
# gains that live with both the sampling and the torque limit. Bounds: DESIGN.md section 3
# needs T_c < 2 J / K on the motor side (K < 0.93 N m s/rad at 1 ms), hence the motor K
# ceiling of 0.5.
# Objective: the swing-phase error (max |e| after t_M1 = 10 s, degrees; the paper's rig
# reaches 0.25 deg), the ITAE of the whole run, and a little chattering of the motor torque.
# Budget: under 2 minutes on 2 cores (see reports/tuning/README.md for measured times).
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
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_2kg, duration: 16.0}
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_4kg, duration: 16.0,
       plant: ../plants/rig_4kg.yaml}
    - {file: ../scenarios/section7_ramp_swing_encoders.yaml, name: swing_2kg_disturbed, duration: 16.0,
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
    lhs_points: 0
    # CMA-ES from the box centre, population 6, initial step 1/6 of the shortest log10 range
    # in every variable, a run whose best has not improved for 5 generations restarted from
    # its best point (at most twice); then COBYLA from the best point (reports/tuner_benchmark/).
    global: {algorithm: cmaes, evals: 162, population: 6, sigma: 0.167, sigma_of: shortest,
             from: centre, restarts: 2, stall: 5, growth: 1}
    local: {algorithm: cobyla, evals: 37, starts: 1, step: 0.05}
  simulation: {budget: 60.0}
