# The ramp-then-swing of section7_ramp_swing.yaml as an encoder-only rig runs it: the
# controller sees no velocity sensor, only the link and motor encoders, and forms its
# velocities as backward differences of consecutive samples (noise.velocity_source). This is
# the measurement model of the exported C controller's nina_step (`ninatune export --format
# c-controller`); the default scenario hands the controller the true velocities, as
# nina_step_with_velocity does. Positions are not quantised here (a 1 kHz trace replays
# through the exported step sample by sample); add load_encoder_counts / motor_encoder_counts
# for a rig's resolution. Everything else is section7_ramp_swing.yaml (see there).
scenario:
  name: section7_ramp_swing_encoders
  duration: 20.0                    # s
  output_period: 0.001              # s (= the rig's T_c, so every sample is in the trace)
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
  noise: {velocity_source: difference}
