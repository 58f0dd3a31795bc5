#include "identification/spec_log_checks.h"

#include <Eigen/Dense>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "identification/jackknife.h"
#include "identification/message_text.h"
#include "identification/validation.h"
#include "src/core/input_error.h"
#include "src/io/yaml_reader.h"

namespace ninatune::identification {
namespace {

// The time the log spans, first to last sample (not size x the median period: a log of
// 1.999 s sampled at 1 ms must refuse a delay of exactly 1.999 / 4 s).
double Duration(const ExperimentLog& log) {
  const std::vector<double>& t = log.at("t");
  return t.back() - t.front();
}

[[noreturn]] void FailAt(const ExperimentSpec& spec, const std::string& key,
                         const std::string& message) {
  const SpecKeyLocation at = LocateSpecKey(spec, key);
  throw core::InputError(at.file, at.line, at.key, message);
}

// How to let the data choose `key` again: drop the flag that set it, or leave the spec key out.
std::string LeaveOut(const ExperimentSpec& spec, const std::string& key) {
  const SpecKeyLocation at = LocateSpecKey(spec, key);
  return at.line == 0 && at.key == at.file ? "drop " + at.key : "leave " + at.key + " out";
}

// Samples at which `x` differs from the sample before.
int Changes(const std::vector<double>& x) {
  int changes = 0;
  for (std::size_t i = 1; i < x.size(); ++i) changes += x[i] != x[i - 1] ? 1 : 0;
  return changes;
}

double Span(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

constexpr std::array<const char*, 3> kLinkParameters = {"J_load", "b_load", "g_load"};

std::string ColumnOf(const ExperimentSpec& spec, const std::string& signal) {
  const auto it = spec.columns.find(signal);
  return it == spec.columns.end() ? signal : it->second.column;
}

}  // namespace

void CheckSpecAgainstLogs(const ExperimentSpec& spec, const std::vector<ExperimentLog>& logs) {
  for (const ExperimentLog& log : logs) {
    const double duration = Duration(log);
    if (spec.alignment == AlignmentMode::kGiven) {
      for (const auto& [channel, delay] : spec.given_delays) {
        if (!log.has(channel)) {
          FailAt(spec, "alignment." + channel,
                 fmt::format("a delay of {} s for {}, but the log {} has no {} channel; expected "
                             "delays only for logged channels (remove the key, or map the "
                             "column in identification.columns.{})",
                             Num(delay), channel, log.source, channel, channel));
        }
        if (std::abs(delay) < 0.25 * duration) continue;
        FailAt(spec, "alignment." + channel,
               fmt::format("a delay of {} s shifts {} by {:.0f} samples of the {}-sample log {} "
                           "({:.6g} s): expected |delay| below a quarter of the log ({:.6g} s); over "
                           "the rest the channel would be its edge sample (channel delays of "
                           "a rig are milliseconds; `alignment: auto` estimates them)",
                           Num(delay), channel, std::abs(delay) / log.sample_time, log.size(),
                           log.source, duration, 0.25 * duration));
      }
    }
    if (!spec.preprocessing.cutoff_hz) continue;
    const double cutoff = *spec.preprocessing.cutoff_hz;
    const double nyquist = 0.5 / log.sample_time;
    if (cutoff > nyquist) {
      FailAt(spec, "preprocessing.cutoff_hz",
             fmt::format("a low-pass cut-off of {} Hz is above the Nyquist frequency of {} "
                         "({:.6g} Hz at {:.6g} s sampling); expected a cut-off below it ({} to "
                         "choose it from the data)",
                         Num(cutoff), log.source, nyquist, log.sample_time,
                         LeaveOut(spec, "preprocessing.cutoff_hz")));
    }
    if (cutoff < 1.0 / duration) {
      FailAt(spec, "preprocessing.cutoff_hz",
             fmt::format("a low-pass cut-off of {} Hz is below the frequency resolution of {} "
                         "(1 / {:.6g} s = {:.6g} Hz): it leaves nothing of the log but its "
                         "mean; expected a cut-off above the joint's mode ({} to choose it "
                         "from the data)",
                         Num(cutoff), log.source, duration, 1.0 / duration,
                         LeaveOut(spec, "preprocessing.cutoff_hz")));
    }
  }
}

namespace {

// The correlation of `a` and `tau` after both are regressed on the columns of `others`.
double PartialCorrelation(const Eigen::MatrixXd& others, const std::vector<double>& a,
                          const std::vector<double>& tau) {
  Eigen::MatrixXd y(others.rows(), 2);
  for (Eigen::Index i = 0; i < others.rows(); ++i) {
    y(i, 0) = a[static_cast<std::size_t>(i)];
    y(i, 1) = tau[static_cast<std::size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(others);
  const Eigen::MatrixXd r = y - others * qr.solve(y);
  const double aa = r.col(0).squaredNorm(), tt = r.col(1).squaredNorm();
  if (!(aa > 0.0) || !(tt > 0.0)) return 0.0;
  const double c = r.col(0).dot(r.col(1)) / std::sqrt(aa * tt);
  return std::isfinite(c) ? c : 0.0;
}

// The warning for the torque `signal` of `source` that correlates negatively with the
// acceleration it drives (`what`), naming the scale that would invert it.
std::string InvertedWarning(const ExperimentSpec& spec, const std::string& source,
                            const std::string& signal, const std::string& what) {
  const auto it = spec.columns.find(signal);
  const double scale = it == spec.columns.end() ? 1.0 : it->second.scale;
  const std::string column = ColumnOf(spec, signal);
  const std::string key = "columns." + signal + ".scale";
  const auto line = spec.key_lines.find(key);
  const std::string set_by =
      line == spec.key_lines.end() ? "" : fmt::format(" (set at {}:{})", spec.source, line->second);
  return fmt::format(
      "{}: column '{}' ({} = {} x column{}) {}; a torque logged with the opposite sign does "
      "this, and so can a stretch of a closed-loop log where the feedback opposes a "
      "disturbance; if the fit fails, try identification.{}: {}",
      source, column, signal, Num(scale), set_by, what, key, Num(-scale));
}

}  // namespace

double TorqueAccelerationCorrelation(ModelKind kind, const PreprocessedLog& log,
                                     double gear_ratio) {
  const bool rig = kind == ModelKind::kRig;
  const std::string position = rig ? "q_motor" : "q";
  const std::vector<double>& v = log.at(position + "_dot");
  const Eigen::Index n = static_cast<Eigen::Index>(v.size());
  // The other terms: velocity, Coulomb column, a constant; rig: sin q_load, q_load_dot, the
  // deflection and its rate.
  Eigen::MatrixXd others(n, rig ? 7 : 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    others(i, 0) = v[k];
    others(i, 1) = rig ? log.at("q_motor_coulomb")[k] : (v[k] > 0.0) - (v[k] < 0.0);
    others(i, 2) = 1.0;
  }
  if (rig) {
    const std::vector<double>& q = log.at("q_load");
    const std::vector<double>& q_dot = log.at("q_load_dot");
    const std::vector<double>& m = log.at("q_motor");
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      others(i, 3) = std::sin(q[k]);
      others(i, 4) = q_dot[k];
      others(i, 5) = m[k] / gear_ratio - q[k];
      others(i, 6) = v[k] / gear_ratio - q_dot[k];
    }
  }
  return PartialCorrelation(others, log.at(position + "_ddot"), log.at(rig ? "tau_motor" : "tau"));
}

double LinkTorqueCorrelation(const PreprocessedLog& log) {
  const std::vector<double>& v = log.at("q_load_dot");
  const std::vector<double>& q = log.at("q_load");
  const Eigen::Index n = static_cast<Eigen::Index>(v.size());
  Eigen::MatrixXd others(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    others(i, 0) = v[k];
    others(i, 1) = std::sin(q[k]);
    others(i, 2) = 1.0;
  }
  return PartialCorrelation(others, log.at("q_load_ddot"), log.at("tau_load"));
}

std::vector<std::string> CheckMotorTorque(ModelKind kind, const ExperimentSpec& spec,
                                          const KnownConstants& constants, const ExperimentLog& raw,
                                          const PreprocessedLog& log) {
  const std::string signal = kind == ModelKind::kRig ? "tau_motor" : "tau";
  // Without motion there is no balance to read (MotionProblem names it later).
  if (!MotionProblem(kind, log).empty()) return {};
  if (const int changes = Changes(raw.at(signal)); changes == 0) {
    const std::string position = kind == ModelKind::kRig ? "q_motor" : "q";
    throw core::InputError(
        raw.source, 0, ColumnOf(spec, signal),
        fmt::format("a dead torque channel: column '{}' ({}) is constant over its {} samples "
                    "while {} moves; the motion of an unpowered joint shows only ratios of the "
                    "parameters; expected the drive's torque (check the channel and the column "
                    "mapped in identification.columns.{})",
                    ColumnOf(spec, signal), signal, raw.size(), position, signal));
  }
  std::vector<std::string> warnings;
  const double c = TorqueAccelerationCorrelation(kind, log, constants.gear_ratio);
  if (c < -kInvertedTorqueCorrelation) {
    warnings.push_back(InvertedWarning(
        spec, raw.source, signal,
        fmt::format("correlates with the motor acceleration at {:.3f} given friction{}",
                    c, kind == ModelKind::kRig ? ", gravity and the spring" : "")));
  }
  if (kind != ModelKind::kRig || !log.signals.count("tau_load")) return warnings;
  const double link = LinkTorqueCorrelation(log);
  if (link < -kInvertedTorqueCorrelation) {
    warnings.push_back(InvertedWarning(
        spec, raw.source, "tau_load",
        fmt::format("correlates with the link acceleration at {:.3f} given link friction and "
                    "gravity", link)));
  }
  return warnings;
}

void CheckTorqueChannels(ModelKind kind, const ExperimentSpec& spec, const KnownConstants& constants,
                         const std::vector<ExperimentLog>& estimation,
                         const std::vector<PreprocessedLog>& preprocessed,
                         const std::vector<ExperimentLog>& validation,
                         const std::vector<PreprocessedLog>& validation_preprocessed,
                         std::vector<std::string>* warnings) {
  auto add = [&](const ExperimentLog& raw, const PreprocessedLog& filtered) {
    for (std::string& w : CheckMotorTorque(kind, spec, constants, raw, filtered)) {
      warnings->push_back(std::move(w));
    }
  };
  for (std::size_t i = 0; i < estimation.size(); ++i) add(estimation[i], preprocessed[i]);
  for (std::size_t i = 0; i < validation.size(); ++i) add(validation[i], validation_preprocessed[i]);
}

namespace {

// A dead motor encoder in any of `logs`: a core::InputError.
void CheckMotorEncoders(const ExperimentSpec& spec, const KnownConstants& constants,
                        const std::vector<ExperimentLog>& logs) {
  for (const ExperimentLog& log : logs) {
    const int motor = Changes(log.at("q_motor"));
    if (motor >= kMinimumEncoderChanges || Changes(log.at("q_load")) < kMinimumEncoderChanges) {
      continue;
    }
    // A held motor lets the link move by the spring's deflection only.
    const double travel = Span(log.at("q_load"));
    if (!(travel > kDeadEncoderTravel)) continue;
    const std::string column = ColumnOf(spec, "q_motor");
    throw core::InputError(
        log.source, 0, column,
        fmt::format("a dead encoder: column '{}' (q_motor) changes in {} of {} samples while "
                    "q_load travels {:.3g} rad, more than a joint's spring deflects ({} rad; "
                    "gear ratio {}); expected at least {} changes of the driven motor's "
                    "encoder (check the wiring, the encoder and the column mapped in "
                    "identification.columns.q_motor)",
                    column, motor, log.size(), travel, Num(kDeadEncoderTravel),
                    Num(constants.gear_ratio), kMinimumEncoderChanges));
  }
}

}  // namespace

std::optional<IdentificationFault> CheckEncoders(ModelKind kind, const ExperimentSpec& spec,
                                                 const KnownConstants& constants,
                                                 const std::vector<ExperimentLog>& estimation,
                                                 const std::vector<ExperimentLog>& validation) {
  if (kind != ModelKind::kRig) return std::nullopt;
  CheckMotorEncoders(spec, constants, estimation);
  CheckMotorEncoders(spec, constants, validation);
  // A clamped link whose J_load, b_load and g_load the spec decides (fixed or a prior)
  // leaves the fit nothing to identify from q_load.
  const bool link_decided = std::all_of(kLinkParameters.begin(), kLinkParameters.end(), [&](const char* n) {
    const auto it = spec.parameters.find(n);
    return it != spec.parameters.end() && (it->second.fixed || it->second.prior);
  });
  if (link_decided) return std::nullopt;
  for (const ExperimentLog& log : estimation) {
    const int load = Changes(log.at("q_load"));
    const int motor = Changes(log.at("q_motor"));
    if (load >= kMinimumEncoderChanges || motor < kMinimumEncoderChanges) continue;
    const std::string column = ColumnOf(spec, "q_load");
    return IdentificationFault{
        FaultKind::kNotIdentifiable,
        {"J_load", "b_load", "g_load"},
        fmt::format("{}: column '{}' (q_load) changes in {} of {} samples while q_motor changes "
                    "in {}: a dead load encoder or a clamped link, and the link's J_load, "
                    "b_load and g_load cannot be identified from it; check the encoder, its "
                    "wiring and identification.columns.q_load, or fix J_load, b_load and "
                    "g_load (or give them priors) in the spec (identification.parameters) for "
                    "a clamped link",
                    log.source, column, load, log.size(), motor)};
  }
  return std::nullopt;
}

void CheckMethodSettings(const ExperimentSpec& spec, ModelKind kind, bool output_error) {
  const SpecKeyLocation starts = LocateSpecKey(spec, "starts");
  if (output_error) {
    if (spec.starts.count <= 1 || spec.loss == LossKind::kNone) return;
    throw core::InputError(starts.file, starts.line, starts.key,
                           "several starts are tested on the least-squares cost, and a robust "
                           "loss (identification.loss) reweights it: drop the starts or the loss");
  }
  if (spec.jackknife.blocks > 0) {
    const SpecKeyLocation jackknife = LocateSpecKey(spec, "jackknife");
    throw core::InputError(jackknife.file, jackknife.line, jackknife.key,
                           "the jackknife repeats the output error; the equation error's "
                           "intervals are its own (drop the jackknife or use the output error)");
  }
  for (const auto& [name, p] : spec.parameters) {
    if (p.prior) {
      const SpecKeyLocation at = LocateSpecKey(spec, "parameters." + name + ".prior");
      throw core::InputError(at.file, at.line, at.key,
                             "a prior acts in the output error only; --method equation_error "
                             "has no prior residual (drop the prior or use the output error)");
    }
    // The equation error's least squares ignored them (k_s 850 within [100, 200], exit 0).
    if (p.fixed || (!p.lower && !p.upper)) continue;
    // b_load: {lower: 0} is what the equation error's active set holds anyway (a negative lower
    // bound on a non-negative parameter is refused when the spec is read, so this is 0 or -0).
    const bool lower_held =
        p.lower && *p.lower <= 0.0 &&
        RequiredSign(kind, spec.gravity_sign, name) == ParameterSign::kNonNegative;
    if (lower_held && !p.upper) continue;
    const bool lower_refused = p.lower && !lower_held;
    const SpecKeyLocation at =
        LocateSpecKey(spec, "parameters." + name + (lower_refused ? ".lower" : ".upper"));
    throw core::InputError(at.file, at.line, at.key,
                           "bounds act in the output error only; the equation error is linear "
                           "least squares and does not hold them (drop the bound, fix the "
                           "parameter, or use the output error)");
  }
  if (spec.starts.count > 1) {
    throw core::InputError(starts.file, starts.line, starts.key,
                           "several starts are for the output error; the equation error is "
                           "linear least squares, with one solution (drop the starts or use "
                           "the output error)");
  }
}

void CheckJackknifeBlocks(const ExperimentSpec& spec, const std::vector<ExperimentLog>& logs,
                          const OutputErrorOptions& options) {
  if (spec.jackknife.blocks == 0) return;
  std::size_t total = 0, shortest = 0;
  for (const ExperimentLog& log : logs) {
    total += log.size();
    shortest = std::max(shortest, JackknifeMinSamples(log, options));
  }
  const std::size_t block = total / static_cast<std::size_t>(spec.jackknife.blocks);
  if (block >= shortest) return;
  const SpecKeyLocation key = LocateSpecKey(spec, "jackknife");
  if (total < 2 * shortest) {
    throw core::InputError(
        key.file, key.line, key.key,
        fmt::format("the {} estimation samples are too few for a jackknife: two blocks need "
                    "{} samples, one shooting segment each (identification.segment_duration)",
                    total, 2 * shortest));
  }
  throw core::InputError(
      key.file, key.line, key.key,
      fmt::format("{} blocks of the {} estimation samples are {} samples each, fewer than one "
                  "shooting segment ({} samples, identification.segment_duration): use at most "
                  "{} blocks",
                  spec.jackknife.blocks, total, block, shortest, total / shortest));
}

}  // namespace ninatune::identification
