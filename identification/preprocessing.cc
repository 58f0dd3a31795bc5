#include "identification/preprocessing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "src/core/check.h"

namespace ninatune::identification {
namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

std::vector<Biquad> ButterworthSections(double sample_time, double cutoff_hz, int order) {
  const double k = std::tan(std::numbers::pi * cutoff_hz * sample_time);
  std::vector<Biquad> sections;
  for (int i = 0; i < order / 2; ++i) {
    const double q = 1.0 / (2.0 * std::cos(std::numbers::pi * (2 * i + 1) / (2.0 * order)));
    const double norm = 1.0 / (1.0 + k / q + k * k);
    Biquad s;
    s.b0 = k * k * norm;
    s.b1 = 2.0 * s.b0;
    s.b2 = s.b0;
    s.a1 = 2.0 * (k * k - 1.0) * norm;
    s.a2 = (1.0 - k / q + k * k) * norm;
    sections.push_back(s);
  }
  return sections;
}

// One pass, starting each section at the steady state of the first sample.
void RunSections(const std::vector<Biquad>& sections, std::vector<double>* x) {
  for (const Biquad& s : sections) {
    const double x0 = (*x)[0];
    // Direct form II transposed, initialised at steady state for a constant input x0.
    double z1 = x0 * (1.0 - s.b0), z2 = x0 * (s.b2 - s.a2);
    for (double& v : *x) {
      const double in = v;
      const double out = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * out + z2;
      z2 = s.b2 * in - s.a2 * out;
      v = out;
    }
  }
}

// Zero-phase run of unit-DC-gain `sections` (times `gain` per pass) over x padded by odd
// reflection over `pad` samples at each end.
std::vector<double> ZeroPhase(const std::vector<Biquad>& sections, double gain, std::size_t pad,
                              const std::vector<double>& x) {
  const std::size_t n = x.size();
  pad = std::min(pad, n - 1);
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x[0] - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
  RunSections(sections, &y);
  std::reverse(y.begin(), y.end());
  RunSections(sections, &y);
  std::reverse(y.begin(), y.end());
  const double g = gain * gain;
  std::vector<double> out(y.begin() + static_cast<long>(pad), y.begin() + static_cast<long>(pad + n));
  if (g != 1.0) {
    for (double& v : out) v *= g;
  }
  return out;
}

// Chebyshev type I low-pass of even `order`, `ripple_db` passband ripple, passband edge
// `edge` (fraction of the Nyquist frequency): the analog prototype's conjugate pole pairs,
// pre-warped, through the bilinear transform, one unit-DC-gain biquad per pair; the overall
// gain 10^(-ripple/20) (an even order starts at the bottom of the ripple) is returned apart.
std::vector<Biquad> ChebyshevSections(int order, double ripple_db, double edge, double* gain) {
  const double epsilon = std::sqrt(std::pow(10.0, ripple_db / 10.0) - 1.0);
  const double mu = std::asinh(1.0 / epsilon) / order;
  const double warped = 2.0 * std::tan(std::numbers::pi * edge / 2.0);  // s = 2 (z - 1) / (z + 1)
  std::vector<Biquad> sections;
  for (int k = 1; k <= order / 2; ++k) {
    const double theta = (2 * k - 1) * std::numbers::pi / (2.0 * order);
    const double re = -std::sinh(mu) * std::sin(theta) * warped;
    const double im = std::cosh(mu) * std::cos(theta) * warped;
    const double sigma = -re, w2 = re * re + im * im;  // s^2 + 2 sigma s + w2
    const double a0 = 4.0 + 4.0 * sigma + w2;
    sections.push_back({w2 / a0, 2.0 * w2 / a0, w2 / a0, (2.0 * w2 - 8.0) / a0, (4.0 - 4.0 * sigma + w2) / a0});
  }
  *gain = std::pow(10.0, -ripple_db / 20.0);
  return sections;
}

}  // namespace

std::vector<double> ChebyshevDecimate(const std::vector<double>& x, int decimation) {
  if (decimation <= 1 || x.size() < 2) return x;
  double gain = 1.0;
  const std::vector<Biquad> sections = ChebyshevSections(8, 0.05, 0.8 / decimation, &gain);
  const std::vector<double> y = ZeroPhase(sections, gain, 24, x);  // 3 x (filter length - 1)
  const std::size_t n = x.size(), d = static_cast<std::size_t>(decimation);
  const std::size_t kept = (n + d - 1) / d;
  const std::size_t first = d - (d * kept - n) - 1;  // MATLAB's nbeg, 0-based
  std::vector<double> out;
  out.reserve(kept);
  for (std::size_t i = first; i < n; i += d) out.push_back(y[i]);
  return out;
}

std::vector<double> ZeroPhaseLowPass(const std::vector<double>& x, double sample_time,
                                     double cutoff_hz, int order) {
  NINATUNE_CHECK(x.size() >= 2 && cutoff_hz > 0.0 && cutoff_hz < 0.5 / sample_time,
                 "ZeroPhaseLowPass: bad signal or cut-off");
  const std::vector<Biquad> sections = ButterworthSections(sample_time, cutoff_hz, order);
  const auto pad = static_cast<std::size_t>(std::ceil(6.0 / (cutoff_hz * sample_time)));
  return ZeroPhase(sections, 1.0, pad, x);
}

std::vector<double> CentralDifference(const std::vector<double>& x, double sample_time) {
  const std::size_t n = x.size();
  std::vector<double> d(n);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (x[i + 1] - x[i - 1]) / (2.0 * sample_time);
  d[0] = (x[1] - x[0]) / sample_time;
  d[n - 1] = (x[n - 1] - x[n - 2]) / sample_time;
  return d;
}

namespace {

constexpr int kBins = 200;

// Goertzel power of the increments of x in kBins bins up to fs / 4.
std::vector<double> IncrementPower(const std::vector<double>& x, double sample_time) {
  const double fs = 1.0 / sample_time;
  const std::size_t n = x.size();
  std::vector<double> dx(n - 1);
  for (std::size_t i = 1; i < n; ++i) dx[i - 1] = x[i] - x[i - 1];
  std::vector<double> power(kBins);
  for (int b = 0; b < kBins; ++b) {
    const double f = (b + 0.5) / kBins * 0.25 * fs;
    const double w = 2.0 * std::numbers::pi * f * sample_time;
    const double coeff = 2.0 * std::cos(w);
    double s1 = 0.0, s2 = 0.0;
    for (const double v : dx) {
      const double s0 = v + coeff * s1 - s2;
      s2 = s1;
      s1 = s0;
    }
    power[b] = s1 * s1 + s2 * s2 - coeff * s1 * s2;
  }
  return power;
}

}  // namespace

double JointModeFromData(const std::vector<double>& deflection, double sample_time) {
  const double fs = 1.0 / sample_time;
  const std::vector<double> power = IncrementPower(deflection, sample_time);
  std::vector<double> smooth(kBins, 0.0);
  for (int b = 0; b < kBins; ++b) {
    int count = 0;
    for (int k = std::max(0, b - 2); k <= std::min(kBins - 1, b + 2); ++k) smooth[b] += power[k], ++count;
    smooth[b] /= count;
  }
  std::vector<double> sorted = smooth;
  std::nth_element(sorted.begin(), sorted.begin() + kBins / 2, sorted.end());
  const double median = sorted[kBins / 2];
  int best = -1;
  for (int b = 0; b < kBins; ++b) {
    const double f = (b + 0.5) / kBins * 0.25 * fs;
    if (f < 1.0) continue;  // the quasi-static deflection (gravity, slow motion)
    if (best < 0 || smooth[b] > smooth[best]) best = b;
  }
  if (best < 0 || !(smooth[best] > 4.0 * median)) return 0.0;
  return (best + 0.5) / kBins * 0.25 * fs;
}

double CutoffFromData(const std::vector<double>& x, double sample_time) {
  const double fs = 1.0 / sample_time;
  const std::vector<double> power = IncrementPower(x, sample_time);
  double total = 0.0;
  for (const double p : power) total += p;
  double cumulative = 0.0, f99 = 0.25 * fs;
  for (int b = 0; b < kBins; ++b) {
    cumulative += power[b];
    if (cumulative >= 0.95 * total) {
      f99 = (b + 1.0) / kBins * 0.25 * fs;
      break;
    }
  }
  return std::clamp(2.0 * f99, 0.01 * fs, 0.1 * fs);
}

namespace {

std::vector<double> Deflection(const ExperimentLog& log, double gear_ratio) {
  const std::vector<double>& q = log.at("q_load");
  const std::vector<double>& m = log.at("q_motor");
  std::vector<double> d(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) d[i] = m[i] / gear_ratio - q[i];
  return d;
}

}  // namespace

PreprocessedLog Preprocess(const ExperimentLog& log, ModelKind kind, const PreprocessingSpec& spec,
                           const KnownConstants& constants) {
  PreprocessedLog out;
  out.source = log.source;
  out.order = spec.order;
  out.decimation = spec.decimation;
  const double h = log.sample_time;
  const std::string position = kind == ModelKind::kRig ? "q_motor" : "q";
  if (spec.cutoff_hz) {
    out.cutoff_hz = *spec.cutoff_hz;
  } else {
    out.cutoff_hz = CutoffFromData(log.at(position), h);
    if (kind == ModelKind::kRig) {
      // The filter must pass the joint mode, or the equation error sees no spring.
      out.joint_mode_hz = JointModeFromData(Deflection(log, constants.gear_ratio), h);
      out.cutoff_hz = std::max(out.cutoff_hz, std::min(2.0 * out.joint_mode_hz, 0.2 / h));
    }
    out.cutoff_from_data = true;
  }
  out.cutoff_hz = std::min(out.cutoff_hz, 0.45 / h);
  std::map<std::string, std::vector<double>> full;
  auto filter = [&](const std::string& name) {
    std::vector<double> f = ZeroPhaseLowPass(log.at(name), h, out.cutoff_hz, spec.order);
    double sum = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) sum += std::pow(log.at(name)[i] - f[i], 2);
    out.noise_rms[name] = std::sqrt(sum / static_cast<double>(f.size()));
    return f;
  };
  auto position_signal = [&](const std::string& name) {
    std::vector<double> q = filter(name);
    std::vector<double> q_dot = CentralDifference(q, h);
    full[name + "_ddot"] = CentralDifference(q_dot, h);
    full[name + "_dot"] = std::move(q_dot);
    full[name] = std::move(q);
  };
  if (kind == ModelKind::kRig) {
    position_signal("q_load");
    position_signal("q_motor");
    full["tau_motor"] = filter("tau_motor");
    if (log.has("tau_load")) full["tau_load"] = filter("tau_load");
    // The Coulomb column through the same filter as the torque (see the file comment).
    std::vector<double> coulomb;
    for (const double v : full.at("q_motor_dot")) coulomb.push_back(std::tanh(v / constants.coulomb_velocity));
    full["q_motor_coulomb"] = ZeroPhaseLowPass(coulomb, h, out.cutoff_hz, spec.order);
  } else {
    position_signal("q");
    full["tau"] = filter("tau");
  }
  full["t"] = log.at("t");
  const std::size_t n = log.size();
  if (spec.decimation_filter == DecimationFilter::kChebyshev && spec.decimation > 1 && n > 2 * kPreprocessingEdge) {
    // The nonlinear regressor columns, decimated as columns (see the file comment).
    if (kind == ModelKind::kRig) {
      std::vector<double>& v = full["q_load_sin"];
      for (const double q : full.at("q_load")) v.push_back(std::sin(q));
    } else {
      std::vector<double>& v = full["q_dot_sign"];
      for (const double q : full.at("q_dot")) v.push_back(q > 0.0 ? 1.0 : (q < 0.0 ? -1.0 : 0.0));
      full["constant"].assign(n, 1.0);
    }
    // Drop two samples at each end (one-sided second differences), then decimate; t is
    // picked at the same samples, not filtered.
    const std::size_t d = static_cast<std::size_t>(spec.decimation);
    for (auto& [name, values] : full) {
      const auto edge = static_cast<std::ptrdiff_t>(kPreprocessingEdge);
      const std::vector<double> inner(values.begin() + edge, values.end() - edge);
      if (name != "t") {
        out.signals[name] = ChebyshevDecimate(inner, spec.decimation);
        continue;
      }
      const std::size_t kept = (inner.size() + d - 1) / d;
      for (std::size_t i = d - (d * kept - inner.size()) - 1; i < inner.size(); i += d) {
        out.signals[name].push_back(inner[i]);
      }
    }
  } else {
    // Drop two samples at each end (one-sided second differences), then decimate.
    for (auto& [name, values] : full) {
      std::vector<double> kept;
      for (std::size_t i = kPreprocessingEdge; i + kPreprocessingEdge < n;
           i += static_cast<std::size_t>(spec.decimation)) {
        kept.push_back(values[i]);
      }
      out.signals[name] = std::move(kept);
    }
  }
  out.sample_time = h * spec.decimation;
  return out;
}

}  // namespace ninatune::identification
