# Estimation experiment: ramp to 0.6 rad, then a 30-tone Schroeder multisine (0.2-15 Hz,
# 0.3 N m peak at the motor shaft) on top of a motor-shaft PD; 16-bit load encoder, 12-bit
# motor encoder, torque sensor with 0.05 N m noise and a 0.15 N m offset.
excitation:
  duration: 20.0
  sample_time: 0.001
  substeps: 10
  set_point: 0.6
  ramp_time: 2.0
  controller: {kp: 2.0, kd: 0.05}
  signal: {type: multisine, amplitude: 0.3, f_min: 0.2, f_max: 15.0, num_tones: 30}
  sensors: {load_encoder_counts: 65536, motor_encoder_counts: 4096, position_noise_std: 0.0,
            torque_sensor: true, torque_sensor_std: 0.05, torque_sensor_offset: 0.15}
