#include "identification/alignment.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "identification/equation_error.h"

namespace ninatune::identification {
namespace {

constexpr int kGridSamples = 8;     // the search range: +-8 samples
constexpr int kMaxRowsPerLog = 1000;  // equation-error rows per log while searching
constexpr int kMargin = kGridSamples + 4;

enum class Interpolation { kLinear, kCubic };

// The angles (q_*) are interpolated by cubics, the torques by lines.
Interpolation InterpolationOf(const std::string& channel) {
  return channel.rfind("q_", 0) == 0 ? Interpolation::kCubic : Interpolation::kLinear;
}

// x at fractional index u (clamped to the ends): Catmull-Rom or linear.
double At(const std::vector<double>& x, double u, Interpolation interpolation) {
  const long n = static_cast<long>(x.size());
  if (u <= 0.0) return x.front();
  if (u >= n - 1) return x.back();
  const long i = static_cast<long>(std::floor(u));
  const double s = u - i;
  auto v = [&](long k) { return x[static_cast<std::size_t>(std::clamp(k, 0L, n - 1))]; };
  if (interpolation == Interpolation::kLinear) return (1.0 - s) * v(i) + s * v(i + 1);
  const double p0 = v(i - 1), p1 = v(i), p2 = v(i + 1), p3 = v(i + 2);
  return p1 + 0.5 * s * (p2 - p0 + s * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + s * (3.0 * (p1 - p2) + p3 - p0)));
}

// The equation error's profile log-likelihood sum_b n_b log(rms_b) for the given delays (in
// samples) on the filtered logs.
double Objective(const std::vector<PreprocessedLog>& filtered, const KnownConstants& constants,
                 const std::map<std::string, double>& fixed, GravitySign gravity,
                 const std::map<std::string, double>& shift) {
  std::vector<PreprocessedLog> rows;
  for (const PreprocessedLog& f : filtered) {
    const long n = static_cast<long>(f.size());
    const long stride = std::max(1L, (n - 2 * kMargin) / kMaxRowsPerLog);
    PreprocessedLog s;
    s.source = f.source;
    s.sample_time = f.sample_time * stride;
    for (const auto& [name, values] : f.signals) {
      std::string channel = name;
      for (const char* suffix : {"_ddot", "_dot"}) {
        const std::string sfx = suffix;
        if (channel.size() > sfx.size() && channel.compare(channel.size() - sfx.size(), sfx.size(), sfx) == 0) {
          channel = channel.substr(0, channel.size() - sfx.size());
          break;
        }
      }
      const auto it = shift.find(channel);
      double d = it == shift.end() ? 0.0 : it->second;
      // The motor torque is held over each period (zero-order hold): the torque acting at
      // t_k, which the accelerations there see, is the mean of the commands before and after
      // t_k, i.e. the logged sequence half a sample later.
      if (channel == "tau_motor") d -= 0.5;
      std::vector<double> kept;
      for (long i = kMargin; i < n - kMargin; i += stride) {
        kept.push_back(d == 0.0 ? values[static_cast<std::size_t>(i)]
                                : At(values, static_cast<double>(i) + d, InterpolationOf(channel)));
      }
      s.signals[name] = std::move(kept);
    }
    rows.push_back(std::move(s));
  }
  const EquationErrorResult r = FitEquationError(rows, ModelKind::kRig, constants, TorqueSensorRows::kUse, fixed, gravity);
  double objective = 0.0;
  for (const auto& [block, rms] : r.block_rms) {
    objective += static_cast<double>(r.num_equations) * std::log(std::max(rms, 1e-300));
  }
  return objective;
}

// Golden-section minimum of f on [a, b].
double GoldenSection(const std::function<double(double)>& f, double a, double b, double tol) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// Variance of the deflection q_motor/eta - q_load(t + d), d in samples, over the logs.
double DeflectionObjective(const std::vector<PreprocessedLog>& filtered, double gear_ratio, double d) {
  double total = 0.0;
  for (const PreprocessedLog& f : filtered) {
    const std::vector<double>& q = f.at("q_load");
    const std::vector<double>& m = f.at("q_motor");
    const long n = static_cast<long>(q.size());
    double sum = 0.0, sum2 = 0.0;
    long count = 0;
    for (long i = kMargin; i < n - kMargin; ++i) {
      const double delta = m[static_cast<std::size_t>(i)] / gear_ratio -
                           At(q, static_cast<double>(i) + d, Interpolation::kCubic);
      sum += delta, sum2 += delta * delta, ++count;
    }
    total += count * std::log(std::max(sum2 / count - (sum / count) * (sum / count), 1e-300));
  }
  return 0.5 * total;
}

// The shift (in samples, within +-8) that makes the deflection's variance smallest: a grid of
// whole samples, then a golden-section search within +-1 sample of the best.
double SmallestDeflectionShift(const std::vector<PreprocessedLog>& filtered, double gear_ratio) {
  double best = 0.0, best_value = INFINITY;
  for (int k = -kGridSamples; k <= kGridSamples; ++k) {
    const double v = DeflectionObjective(filtered, gear_ratio, k);
    if (v < best_value) best_value = v, best = k;
  }
  const double lo = std::max(best - 1.0, -static_cast<double>(kGridSamples));
  const double hi = std::min(best + 1.0, static_cast<double>(kGridSamples));
  return GoldenSection([&](double d) { return DeflectionObjective(filtered, gear_ratio, d); }, lo, hi, 2e-2);
}

// A stiff joint: after the provisional shift d* that makes the deflection smallest, the
// residual deflection's RMS (q_motor/eta - q_load(t + d*), about its mean) is below
// kStiffRatio times the link's motion over one sample period (h RMS(q_load_dot), about its
// mean). A q_load delay of d samples adds about d h q_load_dot to the deflection the equation
// error's link row sees, so on such a joint a fraction of a sample changes the spring column
// by as much as the spring's own deflection: the row trades the delay against its damping
// (k_s d h = b_load) and, where the link row is mostly model error (the KUKA axes: the
// coupling to the other axes), its profile likelihood falls towards the end of the search
// range. q_load's delay is then d*. The deflection is measured after the shift because
// before it the lag's own d h q_load_dot is most of it (on the KUKA logs 3.06 ms of a 4 ms
// sample), which made the decision depend on the lag and the sample time. The ratio still
// depends on the sample time (h in the denominator) and on what part of the deflection the
// excitation drives (inertial, friction, coupling), not only on the joint. kStiffRatio 1,
// measured: the KUKA axes 0.09-0.19 at 4 ms (0.24 on axis 2 C resampled to 2 ms), the 2 kg
// synthetic rig's defect logs at 1 kHz 22.1-23.8 (reports/identification_defects): a margin
// of 5x on the stiff side and 22x on the flexible one.
bool Stiff(const std::vector<PreprocessedLog>& filtered, double gear_ratio) {
  constexpr double kStiffRatio = 1.0;
  const double d = SmallestDeflectionShift(filtered, gear_ratio);
  double motion = 0.0, deflection = 0.0;
  for (const PreprocessedLog& f : filtered) {
    const std::vector<double>& q = f.at("q_load");
    const std::vector<double>& v = f.at("q_load_dot");
    const std::vector<double>& m = f.at("q_motor");
    const long n = static_cast<long>(q.size());
    std::vector<double> delta;
    double mv = 0.0, md = 0.0;
    for (long i = kMargin; i < n - kMargin; ++i) {
      const std::size_t u = static_cast<std::size_t>(i);
      delta.push_back(m[u] / gear_ratio - At(q, static_cast<double>(i) + d, Interpolation::kCubic));
      mv += v[u], md += delta.back();
    }
    mv /= delta.size(), md /= delta.size();
    for (std::size_t k = 0; k < delta.size(); ++k) {
      motion += std::pow((v[k + kMargin] - mv) * f.sample_time, 2);
      deflection += std::pow(delta[k] - md, 2);
    }
  }
  return deflection < kStiffRatio * kStiffRatio * motion;
}

}  // namespace

std::vector<std::string> AlignedChannels(ModelKind kind, const std::vector<ExperimentLog>& logs) {
  if (kind != ModelKind::kRig) return {};
  std::vector<std::string> channels = {"q_load", "tau_motor"};
  bool sensor = !logs.empty();
  for (const ExperimentLog& log : logs) sensor = sensor && log.has("tau_load");
  if (sensor) channels.push_back("tau_load");
  return channels;
}

ExperimentLog AdvanceChannels(const ExperimentLog& log, const std::vector<ChannelDelay>& delays) {
  ExperimentLog out = log;
  for (const ChannelDelay& d : delays) {
    if (d.seconds == 0.0 || !log.has(d.channel)) continue;
    const std::vector<double>& x = log.at(d.channel);
    std::vector<double>& y = out.signals[d.channel];
    const double shift = d.seconds / log.sample_time;
    for (std::size_t i = 0; i < x.size(); ++i) {
      y[i] = At(x, static_cast<double>(i) + shift, InterpolationOf(d.channel));
    }
  }
  return out;
}

std::vector<ChannelDelay> EstimateDelays(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                         const KnownConstants& constants,
                                         const PreprocessingSpec& pre,
                                         const std::map<std::string, double>& fixed, GravitySign gravity) {
  const std::vector<std::string> channels = AlignedChannels(kind, logs);
  std::vector<ChannelDelay> result;
  if (channels.empty()) return result;
  PreprocessingSpec undecimated = pre;
  undecimated.decimation = 1;
  std::vector<PreprocessedLog> filtered;
  for (const ExperimentLog& log : logs) {
    filtered.push_back(Preprocess(log, kind, undecimated, constants));
  }
  std::map<std::string, double> shift;  // samples
  for (const std::string& c : channels) shift[c] = 0.0;
  const bool stiff = Stiff(filtered, constants.gear_ratio);
  auto objective_of = [&](const std::string& channel, double d) {
    if (stiff && channel == "q_load") return DeflectionObjective(filtered, constants.gear_ratio, d);
    std::map<std::string, double> trial = shift;
    trial[channel] = d;
    return Objective(filtered, constants, fixed, gravity, trial);
  };
  for (int round = 0; round < 3; ++round) {
    for (const std::string& c : channels) {
      double best = shift[c];
      if (round == 0) {
        double best_value = INFINITY;
        for (int k = -kGridSamples; k <= kGridSamples; ++k) {
          const double v = objective_of(c, k);
          if (v < best_value) best_value = v, best = k;
        }
      }
      const double half = round == 0 ? 1.0 : (round == 1 ? 2.0 : 0.5);
      const double lo = std::max(best - half, -static_cast<double>(kGridSamples));
      const double hi = std::min(best + half, static_cast<double>(kGridSamples));
      shift[c] = GoldenSection([&](double d) { return objective_of(c, d); }, lo, hi, 2e-2);
    }
  }
  const double h = logs.front().sample_time;
  const long n = static_cast<long>(filtered.front().size());
  const double stride = std::max(1L, (n - 2 * kMargin) / kMaxRowsPerLog);
  const double correlation_samples = std::max(1.0, 1.0 / (2.0 * filtered.front().cutoff_hz * h));
  for (const std::string& c : channels) {
    constexpr double kStep = 0.25;  // samples
    const double l0 = objective_of(c, shift[c]);
    const double curvature =
        (objective_of(c, shift[c] + kStep) - 2.0 * l0 + objective_of(c, shift[c] - kStep)) /
        (kStep * kStep);
    ChannelDelay d;
    d.channel = c;
    d.estimated = shift[c] * h;
    // At the end of the search range: not resolved (model error, not a delay, decides it).
    d.at_limit = std::abs(shift[c]) > kGridSamples - 0.05;
    d.applied = std::abs(shift[c]) >= 0.5 && !d.at_limit;
    d.method = stiff && c == "q_load" ? "smallest deflection" : "equation error";
    d.seconds = d.applied ? d.estimated : 0.0;
    d.sigma = curvature > 0.0
                  ? h * std::sqrt(1.0 / curvature * std::max(1.0, correlation_samples / stride))
                  : INFINITY;
    d.origin = "estimated";
    result.push_back(d);
  }
  return result;
}

}  // namespace ninatune::identification
