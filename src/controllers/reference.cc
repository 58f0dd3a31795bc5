#include "src/controllers/reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "src/core/check.h"

namespace ninatune::controllers {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kPrefilterStep = 1e-4;  // s

ReferenceSample Sinusoid(const SinusoidReference& s, double t) {
  const double w = s.angular_frequency;
  const double arg = w * t + s.phase;
  const double a = s.amplitude;
  return {s.offset + a * std::sin(arg), a * w * std::cos(arg), -a * w * w * std::sin(arg),
          -a * w * w * w * std::cos(arg)};
}

ReferenceSample Interpolate(const std::vector<double>& time,
                            const std::vector<ReferenceSample>& samples, double t) {
  if (t <= time.front()) return samples.front();
  if (t >= time.back()) return samples.back();
  const auto it = std::upper_bound(time.begin(), time.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - time.begin()) - 1;
  const double w = (t - time[k]) / (time[k + 1] - time[k]);
  ReferenceSample r{};
  for (int i = 0; i < 4; ++i) r[i] = (1.0 - w) * samples[k][i] + w * samples[k + 1][i];
  return r;
}

}  // namespace

double RampSwingReference::SwitchTime() const {
  const double distance = std::abs(target - start);
  const double speed = std::abs(rate);
  return ramp_start_time + (speed > 0.0 ? distance / speed : 0.0);
}

Reference::Reference(const ReferenceSpec& spec, double duration) : spec_(spec) {
  if (const auto* table = std::get_if<TableReference>(&spec_.shape)) {
    const std::size_t n = table->time.size();
    NINATUNE_CHECK(n >= 2, "a table reference needs at least two samples");
    table_samples_.resize(n);
    std::vector<double> d1(n), d2(n);
    auto diff = [&](const std::vector<double>& f, std::size_t k) {
      if (k == 0) return (f[1] - f[0]) / (table->time[1] - table->time[0]);
      if (k == n - 1) return (f[n - 1] - f[n - 2]) / (table->time[n - 1] - table->time[n - 2]);
      return (f[k + 1] - f[k - 1]) / (table->time[k + 1] - table->time[k - 1]);
    };
    for (std::size_t k = 0; k < n; ++k) d1[k] = diff(table->value, k);
    for (std::size_t k = 0; k < n; ++k) d2[k] = diff(d1, k);
    for (std::size_t k = 0; k < n; ++k) table_samples_[k] = {table->value[k], d1[k], d2[k], 0.0};
  }
  if (spec_.prefilter_bandwidth > 0.0) {
    // Integrate r_f'' = w^2 (r - r_f) - 2 w r_f' with RK4, from rest at the value the
    // reference has just before t = 0 (so that a step at t = 0 is filtered too).
    const double w = spec_.prefilter_bandwidth;
    const std::size_t steps = static_cast<std::size_t>(std::ceil(duration / kPrefilterStep)) + 2;
    table_step_ = kPrefilterStep;
    filtered_.resize(steps + 1);
    double x = Raw(-std::numeric_limits<double>::min())[0];
    double v = 0.0;
    // RK4 over [t0, t1]; every stage reads the raw reference at or before t1's left limit,
    // so a piece that ends on a discontinuity never sees the value after it.
    auto piece = [&](double t0, double t1) {
      const double left_of_end = std::nextafter(t1, -std::numeric_limits<double>::infinity());
      auto accel = [&](double t, double xx, double vv) {
        return w * w * (Raw(std::min(t, left_of_end))[0] - xx) - 2.0 * w * vv;
      };
      const double h = t1 - t0;
      const double k1x = v, k1v = accel(t0, x, v);
      const double k2x = v + 0.5 * h * k1v, k2v = accel(t0 + 0.5 * h, x + 0.5 * h * k1x, k2x);
      const double k3x = v + 0.5 * h * k2v, k3v = accel(t0 + 0.5 * h, x + 0.5 * h * k2x, k3x);
      const double k4x = v + h * k3v, k4v = accel(t1, x + h * k3x, k4x);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    };
    const std::vector<double> jumps = RawBreakpoints();
    std::size_t next_jump = 0;
    for (std::size_t k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) * kPrefilterStep;
      const ReferenceSample raw = Raw(t);
      const double a = w * w * (raw[0] - x) - 2.0 * w * v;
      // Third derivative: d/dt of the filter equation, with the raw reference's rate.
      const double jerk = w * w * (raw[1] - v) - 2.0 * w * a;
      filtered_[k] = {x, v, a, jerk};
      // Integrate to the next grid point, split at the raw reference's discontinuities.
      const double t_next = static_cast<double>(k + 1) * kPrefilterStep;
      double t_from = t;
      while (next_jump < jumps.size() && jumps[next_jump] <= t_from) ++next_jump;
      while (next_jump < jumps.size() && jumps[next_jump] < t_next) {
        piece(t_from, jumps[next_jump]);
        t_from = jumps[next_jump++];
      }
      piece(t_from, t_next);
    }
  }
}

ReferenceSample Reference::Raw(double t) const {
  return std::visit(
      [&](const auto& shape) -> ReferenceSample {
        using S = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<S, SinusoidReference>) {
          return Sinusoid(shape, t);
        } else if constexpr (std::is_same_v<S, StepReference>) {
          return {t < shape.time ? shape.initial : shape.final, 0.0, 0.0, 0.0};
        } else if constexpr (std::is_same_v<S, RampSwingReference>) {
          const double t_switch = shape.SwitchTime();
          if (t < shape.ramp_start_time) return {shape.start, 0.0, 0.0, 0.0};
          if (t < t_switch) {
            const double v = shape.target >= shape.start ? std::abs(shape.rate) : -std::abs(shape.rate);
            return {shape.start + v * (t - shape.ramp_start_time), v, 0.0, 0.0};
          }
          const SinusoidReference swing{shape.target, shape.amplitude, kTwoPi * shape.frequency, 0.0};
          return Sinusoid(swing, t - t_switch);
        } else if constexpr (std::is_same_v<S, MultisineReference>) {
          ReferenceSample r{shape.offset, 0.0, 0.0, 0.0};
          for (const MultisineComponent& c : shape.components) {
            const ReferenceSample s =
                Sinusoid(SinusoidReference{0.0, c.amplitude, kTwoPi * c.frequency, c.phase}, t);
            for (int i = 0; i < 4; ++i) r[i] += s[i];
          }
          return r;
        } else {
          return Interpolate(shape.time, table_samples_, t);
        }
      },
      spec_.shape);
}

ReferenceSample Reference::At(double t) const {
  if (filtered_.empty()) return Raw(t);
  const double position = std::max(0.0, t) / table_step_;
  const std::size_t k = std::min(static_cast<std::size_t>(position), filtered_.size() - 2);
  const double w = std::min(1.0, position - static_cast<double>(k));
  ReferenceSample r{};
  for (int i = 0; i < 4; ++i) r[i] = (1.0 - w) * filtered_[k][i] + w * filtered_[k + 1][i];
  return r;
}

std::vector<double> Reference::Breakpoints() const {
  if (!filtered_.empty()) return {};
  return RawBreakpoints();
}

std::vector<double> Reference::RawBreakpoints() const {
  if (const auto* step = std::get_if<StepReference>(&spec_.shape)) return {step->time};
  if (const auto* ramp = std::get_if<RampSwingReference>(&spec_.shape)) {
    return {ramp->ramp_start_time, ramp->SwitchTime()};
  }
  return {};
}

}  // namespace ninatune::controllers
