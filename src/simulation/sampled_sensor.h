// The sampled loop's sensor (simulator.cc): the plant state as the controller measures it at
// a sample, with the scenario's noise, encoder quantisation and velocity estimate. Internal
// to the simulation layer.
//
// Thread safety: one instance per simulation (it holds the noise generator's state).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include "src/models/flexible_joint_dynamics.h"
#include "src/models/joint_types.h"
#include "src/simulation/scenario.h"

namespace ninatune::simulation {

// Sampled measurements: noise, encoder quantisation and the velocity estimate.
class Sensor {
 public:
  Sensor(const MeasurementNoise& noise, int num_joints, double period)
      : noise_(noise), clean_(noise.IsClean()), n_(num_joints), period_(period), rng_(noise.seed) {}

  // Into `measured` (its storage reused from one sample to the next).
  void Measure(const double* plant_x, models::FlexibleJointState<double>* measured) {
    models::FlexibleJointState<double>& m = *measured;
    static_assert(models::kMaxJoints == 2, "Measure fills one or two joints");
    if (n_ == 1) {
      FillState<1>(plant_x, &m);
    } else {
      FillState<2>(plant_x, &m);
    }
    if (clean_) return;
    for (int j = 0; j < n_; ++j) {
      // A fixed draw order (four normals per joint and sample) keeps runs reproducible.
      const double n_q = normal_(rng_), n_m = normal_(rng_), n_qd = normal_(rng_), n_md = normal_(rng_);
      m.q[j] = Quantise(m.q[j] + noise_.load_position_std * n_q, noise_.load_encoder_counts);
      m.motor[j] = Quantise(m.motor[j] + noise_.motor_position_std * n_m, noise_.motor_encoder_counts);
      if (noise_.velocity_source == MeasurementNoise::VelocitySource::kDifference) {
        if (previous_.q.size() > 0) {
          m.q_dot[j] = (m.q[j] - previous_.q[j]) / period_;
          m.motor_dot[j] = (m.motor[j] - previous_.motor[j]) / period_;
        }
      } else {
        m.q_dot[j] += noise_.load_velocity_std * n_qd;
        m.motor_dot[j] += noise_.motor_velocity_std * n_md;
      }
    }
    previous_ = m;
  }

 private:
  // FlexibleJointState::FromArray for N joints, in place. The loop's length is a constant:
  // GCC turns a loop over a run-time number of joints into one library memcpy call a block.
  template <int N>
  static void FillState(const double* plant_x, models::FlexibleJointState<double>* m) {
    m->q.resize(N);
    m->motor.resize(N);
    m->q_dot.resize(N);
    m->motor_dot.resize(N);
    for (int j = 0; j < N; ++j) {
      m->q[j] = plant_x[j];
      m->motor[j] = plant_x[N + j];
      m->q_dot[j] = plant_x[2 * N + j];
      m->motor_dot[j] = plant_x[3 * N + j];
    }
  }

  static double Quantise(double angle, int counts) {
    if (counts <= 0) return angle;
    const double resolution = 2.0 * 3.141592653589793 / counts;
    return std::round(angle / resolution) * resolution;
  }

  MeasurementNoise noise_;
  bool clean_;  // noise_.IsClean(), looked up once
  int n_;
  double period_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  models::FlexibleJointState<double> previous_;
};

}  // namespace ninatune::simulation
