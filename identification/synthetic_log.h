// Design of experiments and synthetic logs (`ninatune synth-log`): the rig is simulated in
// closed loop under a stabilising motor-shaft PD controller (with gravity and spring-
// deflection feedforward to a set point reached by a smooth ramp) plus a multisine or chirp
// torque excitation; the controller runs every sample_time on the measured (quantised,
// noisy) encoders, its velocity a backward difference, and holds its torque over the period
// (zero-order hold). The plant is integrated with RK4 at sample_time / substeps.
//
// Logged per sample (DESIGN.md section 9): t, q_load, q_motor (quantised + noise),
// tau_motor (the held command: what a drive logs), tau_load (true elastic torque + offset +
// noise) when the torque sensor is on; metadata gear_ratio, coulomb_velocity, seed.
//
//   excitation:
//     duration: 20.0            # s
//     sample_time: 0.001        # s
//     substeps: 10              # plant RK4 steps per sample
//     set_point: 0.6            # rad, link
//     ramp_time: 2.0            # s, smooth ramp from hanging (q = 0) to the set point
//     controller: {kp: 2.0, kd: 0.05}   # N m/rad and N m s/rad at the motor shaft
//     signal: {type: multisine, amplitude: 0.3, f_min: 0.2, f_max: 15, num_tones: 30}
//                                        # or {type: chirp, amplitude, f_min, f_max}; N m, Hz
//     sensors: {load_encoder_counts: 65536, motor_encoder_counts: 4096,
//               position_noise_std: 0, torque_sensor: true, torque_sensor_std: 0.05,
//               torque_sensor_offset: 0.15,
//               q_load_delay: 0.0027,        # s: the channel is sampled this much late
//               q_motor_delay: 0, tau_motor_delay: 0, tau_load_delay: 0,
//               q_load_offset: 0.0012}       # rad: load-encoder zero offset
//     unmodelled: {load_coulomb: 0.05,          # N m: link Coulomb friction (tanh, coulomb_velocity)
//                  cogging_amplitude: 0.005,    # N m at the motor shaft: torque ripple
//                  cogging_periods: 6,          #   A sin(n q_motor + phi) per motor revolution
//                  q_load_ripple: 2e-5,         # rad: load-encoder interpolation error
//                  q_load_ripple_periods: 512,  #   A sin(n q_load + phi) per revolution
//                  load_bias: 2.0}              # N m: a constant link torque (the model's
//                                               #   tau_load_bias, with `load_bias: estimate`)
//
// Sensor defects of real rigs: a channel delay d logs the channel's value at t - d (encoders:
// the true angle then, interpolated from the plant's substeps by cubic Hermite; tau_load: the
// elastic torque d / h samples, rounded, before). tau_motor: the logged channel lags the
// torque the motor applies by d, to a fraction of a period: the log holds each command
// M = ceil(d / h) periods after it was computed, and the motor applies it M h - d after it
// was computed (the previous command acts until then; the RK4 substep that holds the switch
// is split there). With d = 2.7 ms at 1 kHz a command computed at t is applied from t + 0.3
// ms and logged at t + 3 ms; a whole number of periods is the plain hold, logged late (before
// the latency existed, a torque delay acted in whole periods only: 2.7 ms logged the same as
// 3 ms). The load-encoder offset is added to every q_load sample; `torque_sensor: false` drops
// tau_load.
//
// Unmodelled effects (absent from the identified model, so its residuals are not white): a
// link-side Coulomb friction tau_c tanh(q_load_dot / coulomb_velocity) (a systematic
// mismatch: the same on every seed) and a motor cogging torque A sin(n q_motor + phi) whose
// phase phi is drawn from the seed (from its own random stream: the noise of a log does not
// change when cogging is switched on), as it differs between drives of one type. The
// elastic torque logged as tau_load is unchanged by either. A load-encoder interpolation
// error A sin(n q_load + phi), phi drawn from the seed like the cogging phase (the
// sub-division error of an incremental encoder, periodic in the angle): a coloured
// measurement error that the controller (on q_motor) does not see.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "src/models/flexible_joint_rig.h"

namespace ninatune::identification {

struct ExcitationSpec {
  double duration = 20.0;
  double sample_time = 1e-3;
  int substeps = 10;
  double set_point = 0.6;
  double ramp_time = 2.0;
  double kp = 2.0;
  double kd = 0.05;
  bool chirp = false;
  double amplitude = 0.3;
  double f_min = 0.2;
  double f_max = 15.0;
  int num_tones = 30;
  int load_encoder_counts = 0;
  int motor_encoder_counts = 0;
  double position_noise_std = 0.0;  // rad, both encoders (motor: motor shaft)
  bool torque_sensor = true;
  double torque_sensor_std = 0.0;
  double torque_sensor_offset = 0.0;
  double q_load_delay = 0.0, q_motor_delay = 0.0, tau_motor_delay = 0.0, tau_load_delay = 0.0;
  double q_load_offset = 0.0;
  double load_coulomb = 0.0;       // N m
  double load_bias = 0.0;          // N m, constant link torque (J q_ddot + ... + load_bias = tau_e)
  double cogging_amplitude = 0.0;  // N m, motor shaft
  int cogging_periods = 6;         // per motor revolution
  double q_load_ripple = 0.0;      // rad
  int q_load_ripple_periods = 512;  // per revolution
};

ExcitationSpec LoadExcitationSpec(const std::string& path);
ExcitationSpec ParseExcitationSpec(const std::string& text, const std::string& source_name);

// How many RK4 substeps of plant state the log keeps for its delayed encoder channels (32
// bytes each): the longest encoder delay over the substep, plus a margin. The work of a log is
// (duration / sample_time) * substeps RK4 steps and, for a multisine, as many samples times
// num_tones sines (twice); synth-log checks all three against the stated limits
// (core/time_grid.h) before it starts.
long DelayWindowSubsteps(const ExcitationSpec& excitation);

// The experiment's simulation left every bound an experiment can have (SynthesizeRigLog).
class ExperimentDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The log as CSV text; `header_comment` lines are written first (each prefixed by "# ").
// Throws ExperimentDiverged when the fixed-step simulation diverges.
std::string SynthesizeRigLog(const models::FlexibleJointRig<double>& rig,
                             const ExcitationSpec& excitation, std::uint64_t seed,
                             const std::string& header_comment = "");

}  // namespace ninatune::identification
