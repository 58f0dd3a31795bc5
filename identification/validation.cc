#include "identification/validation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "identification/shooting_model.h"
#include "src/core/check.h"

namespace ninatune::identification {

ChannelValidation CompareChannel(const std::string& name, std::vector<double> measured,
                                 std::vector<double> simulated, const std::vector<double>& reference) {
  ChannelValidation c;
  c.name = name;
  const std::size_t n = measured.size();
  double mean = 0.0;
  for (const double v : measured) mean += v;
  mean /= static_cast<double>(n);
  double err2 = 0.0, var2 = 0.0;
  std::vector<double> e(n);
  for (std::size_t i = 0; i < n; ++i) {
    e[i] = measured[i] - simulated[i];
    err2 += e[i] * e[i];
    const double ref = reference.empty() ? mean : reference[i];
    var2 += (measured[i] - ref) * (measured[i] - ref);
  }
  c.fit_percent = var2 > 0.0 ? 100.0 * (1.0 - std::sqrt(err2 / var2)) : 0.0;
  c.rmse = std::sqrt(err2 / static_cast<double>(n));
  // Whiteness is not measured for a residual whose sum of squares is not finite (a diverged
  // run: RMSE inf), nor for one in which a single sample holds more than half of the sum of
  // squares about the mean (a free run that diverges within a few samples: the
  // autocorrelation is then that sample's, and an explosive growth, 1e10 a sample, reads as
  // white), nor for a constant one (its variation within 1e-12 of its size, the rounding of
  // its mean). Otherwise every sum below is at most err2.
  double e_mean = 0.0;
  for (const double v : e) e_mean += v;
  e_mean /= static_cast<double>(n);
  double r0 = 0.0, largest_square = 0.0;
  for (double& v : e) {
    v -= e_mean;
    r0 += v * v;
    largest_square = std::max(largest_square, v * v);
  }
  c.whiteness_measured = std::isfinite(err2) && r0 > 1e-24 * err2 && largest_square <= 0.5 * r0;
  if (!c.whiteness_measured) {
    c.measured = std::move(measured);
    c.simulated = std::move(simulated);
    return c;
  }
  const double band = 1.96 / std::sqrt(static_cast<double>(n));
  for (int lag = 1; lag <= 20; ++lag) {
    double r = 0.0;
    for (std::size_t i = static_cast<std::size_t>(lag); i < n; ++i) r += e[i] * e[i - lag];
    if (std::abs(r / r0) > band) ++c.lags_outside;
  }
  c.white = c.lags_outside <= 1;
  c.measured = std::move(measured);
  c.simulated = std::move(simulated);
  return c;
}

int ValidationSubsteps(ModelKind kind, int given, const KnownConstants& constants,
                       const std::vector<double>& parameters, double sample_time) {
  if (kind != ModelKind::kRig) return 1;
  if (given > 0) return given;
  const ShootingConstants c{constants.gear_ratio, constants.coulomb_velocity};
  return StableSubsteps<RigShootingModel>(parameters.data(), c, sample_time);
}

ValidationResult Validate(ModelKind kind, const ExperimentLog& log, const PreprocessedLog& f,
                          const KnownConstants& constants, const std::vector<double>& p,
                          double horizon, int substeps) {
  ValidationResult result;
  result.source = log.source;
  result.horizon = horizon;
  result.substeps = substeps;
  const ShootingConstants c{constants.gear_ratio, constants.coulomb_velocity};
  if (kind == ModelKind::kRig) {
    const auto rig = RigShootingModel::Rig(p.data(), c);
    // Preprocessing drops two samples at each end: simulate from raw sample 2, where the
    // (undecimated) filtered log's index 0 is.
    const std::size_t begin = kPreprocessingEdge, end = log.size() - kPreprocessingEdge;
    NINATUNE_CHECK(f.size() == end - begin, "validation needs the undecimated filtered log");
    // A horizon as long as the log or longer (1e300 s) is the one window over the whole log.
    const double samples = horizon / log.sample_time;
    const std::size_t window =
        horizon > 0.0 && samples < static_cast<double>(end - begin)
            ? std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(samples)))
            : end - begin;
    double x[4];
    std::size_t start = begin;
    std::vector<std::vector<double>> sim(3), meas(3), ref(2);
    const bool sensor = log.has("tau_load");
    for (std::size_t k = begin; k < end; ++k) {
      if ((k - begin) % window == 0) {  // (re)start from the filtered state
        start = k;
        const std::size_t i = k - begin;  // the filtered log starts at raw sample `begin`
        // The state is the true load angle: the measured one less the encoder's zero offset.
        x[0] = f.at("q_load")[i] - p[RigShootingModel::kLoadEncoderOffset];
        x[1] = f.at("q_motor")[i];
        x[2] = f.at("q_load_dot")[i];
        x[3] = f.at("q_motor_dot")[i];
      }
      if (horizon > 0.0) {  // the constant-velocity extrapolation from the window's start
        const std::size_t i = start - begin;
        const double dt = log.at("t")[k] - log.at("t")[start];
        ref[0].push_back(f.at("q_load")[i] + f.at("q_load_dot")[i] * dt);
        ref[1].push_back(f.at("q_motor")[i] + f.at("q_motor_dot")[i] * dt);
      }
      double y[3];
      RigShootingModel::Outputs(p.data(), c, x, y);
      result.time.push_back(log.at("t")[k]);
      meas[0].push_back(log.at("q_load")[k]);
      meas[1].push_back(log.at("q_motor")[k]);
      if (sensor) meas[2].push_back(log.at("tau_load")[k]);
      for (int i = 0; i < 3; ++i) sim[i].push_back(y[i]);
      Rk4Substeps<RigShootingModel>(rig, log.at("tau_motor")[k], log.sample_time, substeps, x);
    }
    result.channels.push_back(CompareChannel("q_load", meas[0], sim[0], ref[0]));
    result.channels.push_back(CompareChannel("q_motor", meas[1], sim[1], ref[1]));
    if (sensor) result.channels.push_back(CompareChannel("tau_load", meas[2], sim[2]));
  } else {
    std::vector<double> meas, sim;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double v = f.at("q_dot")[i];
      const double sign = v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
      sim.push_back(p[0] * f.at("q_ddot")[i] + p[1] * v + p[2] * sign + p[3]);
      meas.push_back(f.at("tau")[i]);
      result.time.push_back(f.at("t")[i]);
    }
    result.channels.push_back(CompareChannel("tau", meas, sim));
  }
  return result;
}

namespace {

double StandardDeviation(const std::vector<double>& x) {
  double mean = 0.0, sum = 0.0;
  for (const double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (const double v : x) sum += (v - mean) * (v - mean);
  return std::sqrt(sum / static_cast<double>(x.size()));
}

}  // namespace

std::string MotionProblem(ModelKind kind, const PreprocessedLog& log) {
  const std::string position = kind == ModelKind::kRig ? "q_motor" : "q";
  const double motion = StandardDeviation(log.at(position));
  const double noise = log.noise_rms.at(position);
  if (motion > 20.0 * noise && motion >= 1e-9) return "";
  return fmt::format("{}: no motion ({} varies by {:.3g}, its noise is {:.3g})", log.source,
                     position, motion, noise);
}

std::vector<std::string> ExcitationWarnings(ModelKind kind, const PreprocessedLog& log,
                                            const KnownConstants& constants) {
  std::vector<std::string> warnings;
  auto stddev = [](const std::vector<double>& x) { return StandardDeviation(x); };
  auto reversals = [](const std::vector<double>& v, double threshold) {
    int count = 0, sign = 0;
    for (const double x : v) {
      const int s = x > threshold ? 1 : (x < -threshold ? -1 : 0);
      if (s != 0 && sign != 0 && s != sign) ++count;
      if (s != 0) sign = s;
    }
    return count;
  };
  const std::string position = kind == ModelKind::kRig ? "q_motor" : "q";
  if (const std::string still = MotionProblem(kind, log); !still.empty()) {
    warnings.push_back(still + ": no parameter can be identified");
    return warnings;
  }
  const double speed = stddev(log.at(position + "_dot"));
  const int sign_changes = reversals(log.at(position + "_dot"), 0.05 * speed);
  const char* coulomb = kind == ModelKind::kRig ? "tau_c_motor" : "F_c";
  if (sign_changes == 0) {
    warnings.push_back(fmt::format(
        "{}: the velocity does not change sign: {} cannot be separated from the offset and "
        "viscous friction",
        log.source, coulomb));
  } else if (sign_changes == 1) {
    warnings.push_back(fmt::format(
        "{}: the velocity changes sign only once: {} is seen at a single reversal, so it is "
        "poorly separated from the offset and viscous friction",
        log.source, coulomb));
  }
  if (kind == ModelKind::kRig) {
    const auto& q = log.at("q_load");
    std::vector<double> s(q.size()), delta(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) {
      s[i] = std::sin(q[i]);
      delta[i] = log.at("q_motor")[i] / constants.gear_ratio - q[i];
    }
    if (stddev(s) < 0.01) {
      warnings.push_back(fmt::format(
          "{}: sin(q_load) hardly varies ({:.3g}): g_load is only seen as a constant torque",
          log.source, stddev(s)));
    }
    if (stddev(log.at("q_load_ddot")) < 1e-3) {
      warnings.push_back(fmt::format("{}: no load acceleration: J_load cannot be identified",
                                     log.source));
    }
    if (stddev(delta) < 20.0 * log.noise_rms.at("q_load")) {
      warnings.push_back(fmt::format(
          "{}: the spring deflection is below the encoder noise: k_s and k_d cannot be identified",
          log.source));
    }
  } else if (stddev(log.at("q_ddot")) < 1e-6) {
    warnings.push_back(fmt::format("{}: no acceleration: M cannot be identified", log.source));
  }
  return warnings;
}

std::string FitPercentText(double percent) {
  return std::abs(percent) < 1e6 ? fmt::format("{:.2f}", percent) : fmt::format("{:.4g}", percent);
}

std::string ValidationCsv(const ValidationResult& result) {
  std::string out = "t";
  for (const ChannelValidation& c : result.channels) {
    out += fmt::format(",{}_measured,{}_simulated", c.name, c.name);
  }
  out += "\n";
  for (std::size_t i = 0; i < result.time.size(); ++i) {
    out += fmt::format("{:.10g}", result.time[i]);
    for (const ChannelValidation& c : result.channels) {
      out += fmt::format(",{:.10g},{:.10g}", c.measured[i], c.simulated[i]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace ninatune::identification
