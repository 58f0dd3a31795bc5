# Step change and impulse disturbance of the paper's Section 6.3 (two-link arm, Figure 8):
# step references at t = 0 and a 10 N m "impulse" disturbance torque on both joints,
# introduced at 4 s and revoked at 6 s.
# ASSUMPTION: the paper does not give the step sizes; this file steps joint 1 from 0 to
# pi/4 (45 deg) and joint 2 from 0 to pi/6 (30 deg). The arm starts at rest at 0
# (horizontal), as in Section 6.2. Angles in rad.
scenario:
  name: section6_step_impulse
  duration: 10.0                    # s
  output_period: 0.001              # s
  steady_state_start: 4.0           # t_M1, s
  estimation_steady_start: 4.0      # t_M2, s
  reference:
    - {type: step, initial: 0.0, final: 0.7853981633974483, time: 0.0}   # joint 1: pi/4 = 45 deg
    - {type: step, initial: 0.0, final: 0.5235987755982988, time: 0.0}   # joint 2: pi/6 = 30 deg
  initial_state: {q: [0.0, 0.0], q_dot: [0.0, 0.0], motor: [0.0, 0.0], motor_dot: [0.0, 0.0]}
  disturbances:                     # link-side torque, N m; joints numbered from 1
    - {joint: 1, magnitude: 10.0, start: 4.0, stop: 6.0}
    - {joint: 2, magnitude: 10.0, start: 4.0, stop: 6.0}
