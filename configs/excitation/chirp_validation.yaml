# Validation experiment (different signal from the estimation one): a linear chirp
# 0.1-10 Hz around 0.4 rad; same sensors.
excitation:
  duration: 10.0
  sample_time: 0.001
  substeps: 10
  set_point: 0.4
  ramp_time: 1.5
  controller: {kp: 2.0, kd: 0.05}
  signal: {type: chirp, amplitude: 0.25, f_min: 0.1, f_max: 10.0}
  sensors: {load_encoder_counts: 65536, motor_encoder_counts: 4096, position_noise_std: 0.0,
            torque_sensor: true, torque_sensor_std: 0.05, torque_sensor_offset: 0.15}
