#include "identification/synthetic_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "identification/shooting_model.h"
#include "src/io/yaml_reader.h"

namespace ninatune::identification {
namespace {

ExcitationSpec FromRoot(const io::YamlNode& root) {
  ExcitationSpec e;
  root.ExpectKeys({"excitation"});
  const io::YamlNode x = root.Get("excitation");
  x.ExpectKeys({"duration", "sample_time", "substeps", "set_point", "ramp_time", "controller",
                "signal", "sensors", "unmodelled"});
  e.duration = x.GetDoubleOr("duration", e.duration, io::NumberRule::Positive());
  e.sample_time = x.GetDoubleOr("sample_time", e.sample_time, io::NumberRule::Positive());
  if (const auto s = x.Find("substeps")) e.substeps = s->AsInt(1, 1000);
  e.set_point = x.GetDoubleOr("set_point", e.set_point, io::NumberRule::Between(-3.2, 3.2));
  e.ramp_time = x.GetDoubleOr("ramp_time", e.ramp_time, io::NumberRule::NonNegative());
  if (const auto c = x.Find("controller")) {
    c->ExpectKeys({"kp", "kd"});
    e.kp = c->GetDoubleOr("kp", e.kp, io::NumberRule::NonNegative());
    e.kd = c->GetDoubleOr("kd", e.kd, io::NumberRule::NonNegative());
  }
  if (const auto s = x.Find("signal")) {
    s->ExpectKeys({"type", "amplitude", "f_min", "f_max", "num_tones"});
    e.chirp = s->Get("type").AsChoice({"multisine", "chirp"}) == "chirp";
    e.amplitude = s->GetDoubleOr("amplitude", e.amplitude, io::NumberRule::NonNegative());
    e.f_min = s->GetDoubleOr("f_min", e.f_min, io::NumberRule::Positive());
    e.f_max = s->GetDoubleOr("f_max", e.f_max, io::NumberRule::Positive());
    if (const auto n = s->Find("num_tones")) e.num_tones = n->AsInt(1, 10000);
    if (!(e.f_min < e.f_max)) s->Fail("expected f_min < f_max");
  }
  if (e.f_max >= 0.5 / e.sample_time) {
    // Named where the value comes from: f_max when given, else the sample time that makes
    // the default f_max alias.
    const auto s = x.Find("signal");
    const auto f_max = s ? s->Find("f_max") : std::nullopt;
    const io::YamlNode at = f_max ? *f_max : x.Get("sample_time");
    at.Fail(fmt::format("expected the signal's f_max ({:g} Hz{}) below the Nyquist frequency "
                        "{:g} Hz of sample_time {:g} s",
                        e.f_max, f_max ? "" : ", the default", 0.5 / e.sample_time,
                        e.sample_time));
  }
  if (const auto s = x.Find("sensors")) {
    s->ExpectKeys({"load_encoder_counts", "motor_encoder_counts", "position_noise_std",
                   "torque_sensor", "torque_sensor_std", "torque_sensor_offset", "q_load_delay",
                   "q_motor_delay", "tau_motor_delay", "tau_load_delay", "q_load_offset"});
    if (const auto n = s->Find("load_encoder_counts")) e.load_encoder_counts = n->AsInt(0);
    if (const auto n = s->Find("motor_encoder_counts")) e.motor_encoder_counts = n->AsInt(0);
    e.position_noise_std = s->GetDoubleOr("position_noise_std", 0.0, io::NumberRule::NonNegative());
    e.torque_sensor = s->GetBoolOr("torque_sensor", e.torque_sensor);
    e.torque_sensor_std = s->GetDoubleOr("torque_sensor_std", 0.0, io::NumberRule::NonNegative());
    e.torque_sensor_offset = s->GetDoubleOr("torque_sensor_offset", 0.0);
    const io::NumberRule delay = io::NumberRule::Between(0.0, 1.0);
    e.q_load_delay = s->GetDoubleOr("q_load_delay", 0.0, delay);
    e.q_motor_delay = s->GetDoubleOr("q_motor_delay", 0.0, delay);
    e.tau_motor_delay = s->GetDoubleOr("tau_motor_delay", 0.0, delay);
    e.tau_load_delay = s->GetDoubleOr("tau_load_delay", 0.0, delay);
    e.q_load_offset = s->GetDoubleOr("q_load_offset", 0.0, io::NumberRule::Between(-1.0, 1.0));
  }
  if (const auto u = x.Find("unmodelled")) {
    u->ExpectKeys({"load_coulomb", "cogging_amplitude", "cogging_periods", "q_load_ripple",
                   "q_load_ripple_periods", "load_bias"});
    e.load_bias = u->GetDoubleOr("load_bias", 0.0, io::NumberRule::Between(-1e6, 1e6));
    e.q_load_ripple = u->GetDoubleOr("q_load_ripple", 0.0, io::NumberRule::Between(0.0, 0.1));
    if (const auto n = u->Find("q_load_ripple_periods")) e.q_load_ripple_periods = n->AsInt(1, 1000000);
    e.load_coulomb = u->GetDoubleOr("load_coulomb", 0.0, io::NumberRule::NonNegative());
    e.cogging_amplitude = u->GetDoubleOr("cogging_amplitude", 0.0, io::NumberRule::NonNegative());
    if (const auto n = u->Find("cogging_periods")) e.cogging_periods = n->AsInt(1, 10000);
  }
  return e;
}

// The simulated plant: the rig plus the unmodelled effects of the spec (see the header).
struct UnmodelledPlant {
  const models::FlexibleJointRig<double>* rig = nullptr;
  double load_coulomb = 0.0, coulomb_velocity = 0.05;
  double load_bias = 0.0;  // N m, link side
  double cogging_amplitude = 0.0, cogging_periods = 6.0, cogging_phase = 0.0;
};

struct UnmodelledModel {
  static constexpr int kStateSize = 4;
  static void Derivative(const UnmodelledPlant& plant, const double* x, double input, double* x_dot) {
    models::JointVector<double> torque(1), disturbance(1);
    torque[0] = input + plant.cogging_amplitude * std::sin(plant.cogging_periods * x[1] + plant.cogging_phase);
    disturbance[0] = -plant.load_coulomb * std::tanh(x[2] / plant.coulomb_velocity) - plant.load_bias;
    models::FlexibleJointDerivative(*plant.rig, x, torque, disturbance, x_dot);
  }
};

double Quantise(double value, int counts) {
  if (counts <= 0) return value;
  const double step = 2.0 * std::numbers::pi / counts;
  return std::round(value / step) * step;
}

// A fixed-step RK4 that is too coarse for the closed loop (an excitation controller or an
// unmodelled friction too stiff for the substep) grows without bound instead of failing: the
// log would hold angles of 1e290 rad or NaN. No experiment turns a rig's link or motor shaft
// by more than kMaxExperimentAngle rad (1,600 turns), so beyond it the run has diverged.
constexpr double kMaxExperimentAngle = 1.0e4;

void CheckBounded(const double (&x)[4], double eta, double t, double substep) {
  const bool finite = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]) &&
                      std::isfinite(x[3]);
  if (finite && std::abs(x[0]) <= kMaxExperimentAngle &&
      std::abs(x[1] / eta) <= kMaxExperimentAngle) {
    return;
  }
  throw ExperimentDiverged(fmt::format(
      "the experiment's simulation diverged by t = {:g} s (link angle {:g} rad, motor angle {:g} "
      "rad at the load side): the RK4 substep of {:g} s is too coarse for the closed loop; raise "
      "excitation.substeps or lower excitation.controller's gains or excitation.unmodelled's "
      "forces; no log written",
      t, x[0], x[1] / eta, substep));
}

// The excitation torque and the set-point reference of a spec (see the header): a multisine
// with Schroeder phases or a chirp, scaled to the requested peak over the log's `n` samples and
// faded in over 0.5 s after the ramp; the reference a smooth ramp from 0 to the set point.
class ExcitationSignal {
 public:
  ExcitationSignal(const ExcitationSpec& e, long n)
      : e_(e), excite_span_(std::max(e.duration - e.ramp_time, e.sample_time)) {
    for (int i = 0; i < e.num_tones; ++i) {
      freqs_.push_back(e.num_tones == 1 ? e.f_min
                                        : e.f_min + (e.f_max - e.f_min) * i / (e.num_tones - 1.0));
    }
    const double h = e.sample_time;
    double peak = 0.0;
    for (long k = 0; k < n; ++k) peak = std::max(peak, std::abs(Raw(k * h)));
    gain_ = peak > 0.0 ? e.amplitude / peak : 0.0;
  }

  double Torque(double t) const {
    if (t < e_.ramp_time) return 0.0;
    // 0.5 s fade-in after the ramp, so the excitation does not start with a step.
    const double fade = std::min(1.0, (t - e_.ramp_time) / 0.5);
    return fade * gain_ * Raw(t - e_.ramp_time);
  }

  double Reference(double t) const {
    if (e_.ramp_time <= 0.0 || t >= e_.ramp_time) return e_.set_point;
    const double s = t / e_.ramp_time;
    return e_.set_point * s * s * (3.0 - 2.0 * s);
  }

 private:
  // The unscaled signal, peak about 1 (chirp) or num_tones (multisine).
  double Raw(double t) const {
    if (e_.chirp) {
      const double rate = (e_.f_max - e_.f_min) / excite_span_;
      return std::sin(2.0 * std::numbers::pi * (e_.f_min * t + 0.5 * rate * t * t));
    }
    double u = 0.0;
    for (int i = 0; i < e_.num_tones; ++i) {
      u += std::sin(2.0 * std::numbers::pi * freqs_[i] * t -
                    std::numbers::pi * i * (i + 1.0) / e_.num_tones);
    }
    return u;
  }

  const ExcitationSpec& e_;
  double excite_span_;
  std::vector<double> freqs_;
  double gain_ = 0.0;
};

// The true state at the RK4 substeps of the last DelayWindowSubsteps(e), for the delayed
// encoder channels (the older ones are dropped, so memory does not grow with the log); kept
// only when an encoder is delayed. history_[0] is substep dropped_.
class SubstepHistory {
 public:
  explicit SubstepHistory(const ExcitationSpec& e)
      : sub_(e.sample_time / e.substeps),
        keep_(e.q_load_delay > 0.0 || e.q_motor_delay > 0.0),
        window_(static_cast<std::size_t>(DelayWindowSubsteps(e))) {}

  void Record(const double (&x)[4]) {
    if (keep_) history_.push_back({x[0], x[1], x[2], x[3]});
  }

  // Drops all but the window once twice the window is held.
  void Trim() {
    if (history_.size() <= 2 * window_) return;
    const std::size_t drop = history_.size() - window_;
    history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(drop));
    dropped_ += drop;
  }

  // Angle `i` (0 load, 1 motor) at time t <= now, by cubic Hermite between substeps.
  double AngleAt(int i, double t) const {
    if (t <= 0.0) return kInitial[i];
    const double u = t / sub_;
    const std::size_t j = std::min(static_cast<std::size_t>(u), dropped_ + history_.size() - 2);
    const double s = u - j;
    const auto& a = history_[j - dropped_];
    const auto& b = history_[j - dropped_ + 1];
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * a[i] + h10 * sub_ * a[i + 2] + h01 * b[i] + h11 * sub_ * b[i + 2];
  }

 private:
  static constexpr std::array<double, 4> kInitial = {0.0, 0.0, 0.0, 0.0};
  double sub_;
  bool keep_;
  std::size_t window_;
  std::vector<std::array<double, 4>> history_ = {kInitial};
  std::size_t dropped_ = 0;
};

// The metadata comment lines and the column header.
void WriteHeader(const models::FlexibleJointRig<double>& rig, const ExcitationSpec& e,
                 std::uint64_t seed, const std::string& header_comment, std::ostringstream* out) {
  if (!header_comment.empty()) {
    std::istringstream lines(header_comment);
    std::string line;
    while (std::getline(lines, line)) *out << "# " << line << "\n";
  }
  *out << "# gear_ratio: " << fmt::format("{}", rig.constants().gear_ratio) << "\n";
  *out << "# coulomb_velocity: " << fmt::format("{}", rig.constants().coulomb_velocity) << "\n";
  *out << "# seed: " << seed << "\n";
  *out << "t,q_load,q_motor,tau_motor" << (e.torque_sensor ? ",tau_load" : "") << "\n";
}

struct EncoderReadings {
  double q_load = 0.0;
  double q_motor = 0.0;
};

// The encoders at sample time t: the true angles (at t - delay for a delayed channel), the
// load encoder's ripple, both quantised, the load encoder's zero offset and the noise (load
// first, from `rng`).
EncoderReadings ReadEncoders(const ExcitationSpec& e, double t, const double (&x)[4],
                             const SubstepHistory& history, double ripple_phase,
                             std::mt19937_64* rng, std::normal_distribution<double>* normal) {
  const double q_true = e.q_load_delay > 0.0 ? history.AngleAt(0, t - e.q_load_delay) : x[0];
  const double motor_true = e.q_motor_delay > 0.0 ? history.AngleAt(1, t - e.q_motor_delay) : x[1];
  const double ripple =
      e.q_load_ripple > 0.0
          ? e.q_load_ripple * std::sin(e.q_load_ripple_periods * q_true + ripple_phase)
          : 0.0;
  EncoderReadings r;
  r.q_load = Quantise(q_true + ripple, e.load_encoder_counts) + e.q_load_offset +
             e.position_noise_std * (*normal)(*rng);
  r.q_motor = Quantise(motor_true, e.motor_encoder_counts) + e.position_noise_std * (*normal)(*rng);
  return r;
}

// The excitation controller's command at t (see the header): PD on the measured motor angle
// towards the reference, with gravity and spring-deflection feedforward, plus the excitation.
double Command(const ExcitationSpec& e, const models::FlexibleJointRig<double>& rig,
               const ExcitationSignal& signal, double t, double motor_meas, double velocity) {
  const models::RigParameters<double>& p = rig.parameters();
  const double eta = rig.constants().gear_ratio;
  const double ref = signal.Reference(t);
  const double gravity = p.g_load * std::sin(ref);
  const double motor_ref = eta * (ref + gravity / p.k_s);
  return e.kp * (motor_ref - motor_meas) - e.kd * velocity + gravity / eta + signal.Torque(t);
}

// One sample period of the plant: the motor applies the new command `tau` `latency` after
// the sample (the previous one, `applied_before`, acts until then; the substep that holds the
// switch is split there); every substep's state into `history`.
void AdvancePeriod(const UnmodelledPlant& plant, const ExcitationSpec& e, double latency,
                   double applied_before, double tau, double (&x)[4], SubstepHistory* history) {
  const double sub = e.sample_time / e.substeps;
  for (int s = 0; s < e.substeps; ++s) {
    const double start = s * sub, end = (s + 1) * sub;
    if (latency >= end) {
      Rk4Step<UnmodelledModel>(plant, applied_before, sub, x);
    } else if (latency > start) {
      Rk4Step<UnmodelledModel>(plant, applied_before, latency - start, x);
      Rk4Step<UnmodelledModel>(plant, tau, end - latency, x);
    } else {
      Rk4Step<UnmodelledModel>(plant, tau, sub, x);
    }
    history->Record(x);
  }
}

}  // namespace

long DelayWindowSubsteps(const ExcitationSpec& e) {
  // A delayed sample at t reads substep floor((t - d) / sub), at least (d / sub + 1) before
  // the newest; the margin covers the rounding of t / sub against k * substeps.
  const double sub = e.sample_time / e.substeps;
  const double longest = std::max(e.q_load_delay, e.q_motor_delay);
  return static_cast<long>(std::ceil(longest / sub)) + e.substeps + 4;
}

ExcitationSpec LoadExcitationSpec(const std::string& path) {
  return FromRoot(io::YamlNode::LoadFile(path));
}

ExcitationSpec ParseExcitationSpec(const std::string& text, const std::string& source_name) {
  return FromRoot(io::YamlNode::Parse(text, source_name));
}

std::string SynthesizeRigLog(const models::FlexibleJointRig<double>& rig, const ExcitationSpec& e,
                             std::uint64_t seed, const std::string& header_comment) {
  const models::RigParameters<double>& p = rig.parameters();
  const double eta = rig.constants().gear_ratio;
  const double h = e.sample_time;
  const long n = std::lround(e.duration / h) + 1;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  UnmodelledPlant plant{&rig, e.load_coulomb, rig.constants().coulomb_velocity, e.load_bias,
                        e.cogging_amplitude, static_cast<double>(e.cogging_periods), 0.0};
  // The phases of the cogging and the encoder ripple, from their own stream (the noise of a
  // log stays as without them).
  std::mt19937_64 phase_rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * std::numbers::pi);
  plant.cogging_phase = phase(phase_rng);
  const double ripple_phase = phase(phase_rng);
  const ExcitationSignal signal(e, n);

  std::ostringstream out;
  WriteHeader(rig, e, seed, header_comment, &out);
  double x[4] = {0.0, 0.0, 0.0, 0.0};
  double previous_motor = 0.0;
  SubstepHistory history(e);
  std::vector<double> commands;  // every sample's computed command
  // A tau_motor delay d logs each command ceil(d / h) periods late and the motor applies it
  // ceil(d / h) h - d after it is computed (0 for whole periods): the logged channel lags the
  // applied torque by d (see the header).
  const long held_periods = std::lround(std::ceil(e.tau_motor_delay / h - 1e-9));
  const double latency = std::max(0.0, held_periods * h - e.tau_motor_delay);
  std::vector<double> elastic;  // true elastic torque at every sample
  for (long k = 0; k < n; ++k) {
    const double t = k * h;
    const EncoderReadings meas = ReadEncoders(e, t, x, history, ripple_phase, &rng, &normal);
    const double velocity = k == 0 ? 0.0 : (meas.q_motor - previous_motor) / h;
    previous_motor = meas.q_motor;
    const double tau = Command(e, rig, signal, t, meas.q_motor, velocity);
    elastic.push_back(p.k_s * (x[1] / eta - x[0]) + p.k_d * (x[3] / eta - x[2]));
    commands.push_back(tau);
    // The command computed held_periods before (0 before the start).
    const double tau_logged =
        k >= held_periods ? commands[static_cast<std::size_t>(k - held_periods)] : 0.0;
    out << fmt::format("{:.10g},{:.8g},{:.8g},{:.8g}", t, meas.q_load, meas.q_motor, tau_logged);
    if (e.torque_sensor) {
      const long back = std::lround(e.tau_load_delay / h);  // whole samples
      const double tau_e =
          k - back >= 0 ? elastic[static_cast<std::size_t>(k - back)] : elastic.front();
      const double sensor = tau_e + e.torque_sensor_offset + e.torque_sensor_std * normal(rng);
      out << fmt::format(",{:.8g}", sensor);
    }
    out << "\n";
    const double applied_before = k > 0 ? commands[commands.size() - 2] : 0.0;
    AdvancePeriod(plant, e, latency, applied_before, tau, x, &history);
    CheckBounded(x, eta, t + h, h / e.substeps);
    history.Trim();
  }
  return out.str();
}

}  // namespace ninatune::identification
