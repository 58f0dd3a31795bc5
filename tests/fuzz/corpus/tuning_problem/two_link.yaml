# Tuning problem: the two-link flexible-joint arm of the paper's Section 6 in its own,
# continuous-time setting (CVODE, no sampling, no torque limits), starting from the paper's
# Table 2 gains (default reading, DESIGN.md section 3).
# Scenario set: the Section 6.2 sinusoid (nominal, joint stiffness -20 % / +20 %, link
# lengths -20 % / +20 %) and the Section 6.3 step with the 10 N m disturbance pulse from
# 4 s to 6 s. Runs are cut at 6 s for speed (the paper's t_M1 = t_M2 = 4 s windows keep 2 s
# of steady state, two thirds of the sinusoid's period; the disturbance pulse starts at 4 s
# and is still on at the end, so the step case scores the disturbance rejection).
# Decision vector: the five NINA gains of the load side and of the motor side, each tied
# across the two joints (10 variables), in log10 space, the Table 2 values inside the bounds.
# Objective (mean over the set): load-side ITAE, plus motor-torque chattering (total
# variation per second) and the steady-state estimation error, each divided by a fixed
# scale (the report lists Table 2's value of every term). Theorem 2 with a 10 % relative
# margin, W_s and F_s from every run (safety factor 1.2), as a hard constraint per subsystem.
tuning:
  plant: ../plants/two_link_table1.yaml
  start_gains: ../gains/two_link_table2.yaml
  mode: continuous
  free:
    - {gain: theta_s, subsystems: [load_1, load_2], bounds: [0.5, 50.0]}
    - {gain: K,       subsystems: [load_1, load_2], bounds: [1.0, 50.0]}
    - {gain: A,       subsystems: [load_1, load_2], bounds: [1.0e-3, 10.0]}
    - {gain: B,       subsystems: [load_1, load_2], bounds: [100.0, 1.0e4]}
    - {gain: Lambda,  subsystems: [load_1, load_2], bounds: [2.0, 20.0]}
    - {gain: theta_s, subsystems: [motor_1, motor_2], bounds: [0.03, 3.0]}
    - {gain: K,       subsystems: [motor_1, motor_2], bounds: [1.0, 50.0]}
    - {gain: A,       subsystems: [motor_1, motor_2], bounds: [1.0e-3, 3.0]}
    - {gain: B,       subsystems: [motor_1, motor_2], bounds: [100.0, 1.0e4]}
    - {gain: Lambda,  subsystems: [motor_1, motor_2], bounds: [2.0, 20.0]}
  scenarios:
    - {file: ../scenarios/section6_sinusoid.yaml, name: sinusoid, duration: 6.0}
    - {file: ../scenarios/section6_sinusoid.yaml, name: sinusoid_stiffness_-20, duration: 6.0,
       stiffness_scale: 0.8}
    - {file: ../scenarios/section6_sinusoid.yaml, name: sinusoid_stiffness_+20, duration: 6.0,
       stiffness_scale: 1.2}
    - {file: ../scenarios/section6_sinusoid.yaml, name: sinusoid_length_-20, duration: 6.0,
       link_length_scale: 0.8}
    - {file: ../scenarios/section6_sinusoid.yaml, name: sinusoid_length_+20, duration: 6.0,
       link_length_scale: 1.2}
    - {file: ../scenarios/section6_step_impulse.yaml, name: step_impulse, duration: 6.0}
  objective:
    aggregation: mean
    terms:
      itae: {weight: 1.0, scale: 0.05}             # rad s^2, both load joints
      chattering: {weight: 0.2, scale: 300.0}      # N m/s, both motors
      estimation_error: {weight: 0.2, scale: 5.0}  # N m, max |F - F_hat| after t_M2, all
    failure_penalty: 1000.0
  theorem2: {margin: 0.1, window: 0.1, safety_factor: 1.2}
  search:
    seed: 1
    max_evals: 120
    lhs_points: 12
    global: {algorithm: isres, evals: 50, population: 12}
    local: {algorithm: cobyla, evals: 30, starts: 2}
  simulation: {budget: 120.0}
