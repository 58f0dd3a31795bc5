# Ramp-then-swing motion of the paper's Section 7.2 (single-joint rig, Figures 12-13): the
# link starts hanging down (q = 0) at rest, rotates at a constant 18 deg/s towards the
# horizontal (90 deg), then swings about the horizontal with amplitude 21.6 deg at 0.8 Hz.
# The hold until 3 s is a reading of the figures: with it the ramp ends at 8 s, where the
# paper's switching phase (8 s to 10 s) begins. The duration (20 s) is an assumption too.
# Metric windows from 10 s: the waving phase, after the switching transient.
# Angles in rad on the link side (the motor reference follows from Eq. (51)).
scenario:
  name: section7_ramp_swing
  duration: 20.0                    # s
  output_period: 0.001              # s
  steady_state_start: 10.0          # t_M1, s (waving phase)
  estimation_steady_start: 10.0     # t_M2, s
  reference:
    - type: ramp_swing
      start: 0.0                        # rad (0 deg, hanging down)
      ramp_start_time: 3.0              # s
      rate: 0.3141592653589793          # rad/s (18 deg/s)
      target: 1.5707963267948966        # rad (90 deg, horizontal)
      amplitude: 0.37699111843077515    # rad (21.6 deg = 0.12 pi)
      frequency: 0.8                    # Hz
  initial_state: {q: [0.0], q_dot: [0.0], motor: [0.0], motor_dot: [0.0]}
