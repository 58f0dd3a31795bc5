// Reference trajectories for the load side (DESIGN.md section 4): value and its first three
// time derivatives (the third feeds the true motor-side nonlinearity through d/dt of
// Eq. (51)). Kinds:
//   sinusoid     r = offset + amplitude sin(omega t + phase)            (Section 6.2)
//   step         r = initial for t < time, final after                   (Section 6.3)
//   ramp_swing   hold `start` until ramp_start_time, ramp at `rate` to `target`, then
//                r = target + amplitude sin(2 pi f (t - t_switch))       (Section 7.2)
//   multisine    r = offset + sum_i a_i sin(2 pi f_i t + phi_i)
//   table        samples (t_k, r_k) read from CSV, linear interpolation, derivatives by
//                central differences on the samples
// An optional prefilter (critically damped, bandwidth w: r_f'' = w^2 (r - r_f) - 2 w r_f')
// smooths steps and velocity jumps before they reach Eq. (51); it is integrated once,
// before the simulation, on a fine grid (RK4, h = 1e-4 s, steps split at the raw
// reference's discontinuities) and then interpolated linearly.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace ninatune::controllers {

struct SinusoidReference {
  double offset = 0.0;             // rad
  double amplitude = 0.0;          // rad
  double angular_frequency = 0.0;  // rad/s
  double phase = 0.0;              // rad
};

struct StepReference {
  double initial = 0.0;  // rad
  double final = 0.0;    // rad
  double time = 0.0;     // s
};

struct RampSwingReference {
  double start = 0.0;            // rad, held until ramp_start_time
  double ramp_start_time = 0.0;  // s
  double rate = 0.0;             // rad/s (sign follows target - start)
  double target = 0.0;           // rad, the swing's centre
  double amplitude = 0.0;        // rad
  double frequency = 0.0;        // Hz
  double SwitchTime() const;     // end of the ramp, s
};

struct MultisineComponent {
  double amplitude = 0.0;  // rad
  double frequency = 0.0;  // Hz
  double phase = 0.0;      // rad
};

struct MultisineReference {
  double offset = 0.0;  // rad
  std::vector<MultisineComponent> components;
};

struct TableReference {
  std::string source;           // where the samples came from (for messages)
  std::vector<double> time;     // s, strictly increasing
  std::vector<double> value;    // rad
};

using ReferenceShape = std::variant<SinusoidReference, StepReference, RampSwingReference,
                                    MultisineReference, TableReference>;

struct ReferenceSpec {
  ReferenceShape shape;
  double prefilter_bandwidth = 0.0;  // rad/s; 0 = no prefilter
};

// r and its derivatives at one time: {r, r_dot, r_ddot, r_dddot}.
using ReferenceSample = std::array<double, 4>;

// An evaluable reference for one joint. Immutable after construction; safe to share
// between threads.
class Reference {
 public:
  // `duration` bounds the prefilter table (s).
  Reference(const ReferenceSpec& spec, double duration);

  ReferenceSample At(double t) const;
  // Times where the reference or a derivative jumps (for integrator restarts).
  std::vector<double> Breakpoints() const;

 private:
  ReferenceSample Raw(double t) const;
  std::vector<double> RawBreakpoints() const;

  ReferenceSpec spec_;
  // Prefiltered samples on a uniform grid (empty without prefilter).
  double table_step_ = 0.0;
  std::vector<ReferenceSample> filtered_;
  // Central-difference derivatives of a TableReference.
  std::vector<ReferenceSample> table_samples_;
};

}  // namespace ninatune::controllers
