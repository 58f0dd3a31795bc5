identification:
  model: rig
  constants: {gear_ratio: 50, coulomb_velocity: 0.05}
  columns:
    t: {column: t}
    q_load: {column: q_load}
    q_motor: {column: q_motor, scale: 1.0}
    tau_motor: {column: tau_motor, scale: 1.0}
  ranges: {q_load: [-10, 10], tau_motor: [-100, 100]}
  max_jitter: 0.1
  preprocessing: {cutoff_hz: 100, order: 4, decimation: 1, trim_start: 0, trim_end: 0}
  method: output_error
  segment_duration: 0.2
  output_error_decimation: 1
  loss: {type: huber, scale: 3}
  parameters: {k_s: {initial: 900, fixed: false, lower: 100, upper: 5000}, J_motor: {initial: 5e-4, fixed: true}}
