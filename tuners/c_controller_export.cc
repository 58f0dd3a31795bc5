#include "tuners/c_controller_export.h"

#include <fmt/format.h>

#include <cmath>

#include "src/core/input_error.h"

namespace ninatune::tuners {
namespace {

// The header after its comment. @p@ / @P@ are the symbol prefix in lower / upper case.
constexpr const char* kHeaderTemplate = R"(#ifndef @P@_NINATUNE_CONTROLLER_H_
#define @P@_NINATUNE_CONTROLLER_H_

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define @P@_NUM_JOINTS @joints@
#define @P@_SAMPLE_TIME @sample_time@ /* s: the period it was verified at */
/* The opaque state is this many doubles. Any buffer of @p@_state_size() bytes will do: it is
 * copied with memcpy, so it need not be aligned (a `double state[@P@_STATE_DOUBLES]`, malloc or
 * an offset into a char array all work). Call @p@_reset on it before the first step. */
#define @P@_STATE_DOUBLES (2 + 8 * @P@_NUM_JOINTS)

/* What @p@_step returns. On anything but @P@_STEP_OK the step is refused: tau_motor is set to
 * the torques of the last accepted step (0 before the first one), the estimates, beta_r and the
 * previous positions stay as they were, and the next accepted step differences the positions
 * over the whole gap (and is still the first if no step was accepted since @p@_reset). The
 * controller holds; when to give up (a lost encoder, a broken trajectory) is the caller's
 * decision, e.g. its safe stop after a few refused periods in a row. */
#define @P@_STEP_OK 0
#define @P@_STEP_INPUT_NOT_FINITE 1  /* NaN/inf in q_load, q_motor, ref, ref_dot (or a velocity) */
#define @P@_STEP_RESULT_NOT_FINITE 2 /* finite inputs overflowed (torque or estimate not finite) */

/* Reentrant: all mutable state is in the caller's buffer (one buffer per controller); two
 * threads may step two buffers at once, not one. */
size_t @p@_state_size(void);             /* bytes of the opaque state */
void   @p@_reset(void *state);           /* estimates to their initial values */
/* One call per sample period; arrays of @P@_NUM_JOINTS. Velocities are backward differences
 * of the positions over @P@_SAMPLE_TIME (zero on the first call after @p@_reset). ref_ddot is
 * not used by NINA (nor checked). Returns @P@_STEP_OK or why the step was refused. */
int    @p@_step(void *state,
                const double *q_load,    /* measured link angles, rad */
                const double *q_motor,   /* measured motor-shaft angles, rad (before the gear) */
                const double *ref,       /* link reference alpha_r, rad */
                const double *ref_dot,   /* its first and second derivatives */
                const double *ref_ddot,
                double *tau_motor);      /* motor-shaft torques to hold, N m (limited) */
/* The same step with measured velocities (rad/s, motor shaft for q_motor_dot) instead of
 * position differences. */
int    @p@_step_with_velocity(void *state,
                const double *q_load, const double *q_motor,
                const double *q_load_dot, const double *q_motor_dot,
                const double *ref, const double *ref_dot, const double *ref_ddot,
                double *tau_motor);

#ifdef __cplusplus
}
#endif

#endif /* @P@_NINATUNE_CONTROLLER_H_ */
)";

// The source after its banner. The arithmetic mirrors src/controllers/nina_law.h,
// nina_side.h, motor_reference.h and cascade_controller.h operation by operation: keep it so.
constexpr const char* kSourceTemplate = R"(#include "ninatune_controller.h"

#include <math.h>
#include <string.h> /* memcpy only: GCC and clang need it even freestanding */

typedef struct {
  double theta_s;      /* rad/s */
  double K;
  double A;
  double B;
  double Lambda;       /* 1/s */
  double W_hat0;       /* N m */
  double F_hat0;       /* N m */
  double torque_limit; /* N m; 0 = none */
} NinaLaw;

typedef struct {
  NinaLaw load;        /* link side: outputs tau_alpha, N m */
  NinaLaw motor;       /* motor shaft: outputs the motor torque, N m */
  double k_s;          /* N m/rad, Eq. (51) */
  double k_d;          /* N m s/rad */
  double gear_ratio;   /* eta: q_motor = eta * theta */
} NinaJoint;

static const int kConditionalIntegration = @conditional@;
static const double kSampleTime = @P@_SAMPLE_TIME;
static const NinaJoint kJoints[@P@_NUM_JOINTS] = {
@joint_table@};

/* State layout (doubles): [0] 0 before the first accepted step, 1 after; [1] the sample
 * periods refused since the last accepted step; per joint j from 2 + 8 j: W_hat, F_hat_s of
 * the load law, W_hat, F_hat_s of the motor law, beta_r (rad, link side), the previous q_load,
 * q_motor (for the velocity differences), the last torque given out (held on a refusal).
 * The caller's buffer is only ever memcpy'd, so it needs no alignment. */
enum { kStarted = 0, kRefused = 1, kJointBase = 2, kPerJoint = 8 };
enum {
  kLoadW = 0, kLoadF = 1, kMotorW = 2, kMotorF = 3, kBetaR = 4, kPrevLoad = 5, kPrevMotor = 6,
  kLastTorque = 7
};
enum { kStateDoubles = kJointBase + kPerJoint * @P@_NUM_JOINTS };

typedef struct {
  double torque;      /* after the limit, N m */
  double w_hat_dot;   /* dW_hat/dt, held by conditional integration */
  double fs_hat_dot;  /* dF_hat_s/dt */
} LawOutput;

static int AllFinite(const double *v, int n) {
  int i;
  for (i = 0; i < n; ++i) {
    if (!isfinite(v[i])) return 0;
  }
  return 1;
}

/* Eq. (7), (18), (36), (29)-(30); conditional integration while the output is clipped. */
static LawOutput EvaluateLaw(const NinaLaw *g, double e, double e_dot, double w_hat,
                             double fs_hat) {
  LawOutput out;
  const double xi = g->Lambda * e + e_dot;
  const double sigma = xi / (g->theta_s + (xi < 0.0 ? -xi : xi));
  const double f_hat = fs_hat + w_hat * sigma;
  const double torque = g->K * xi + f_hat;
  const double leak = g->A * xi * xi;
  const double limit = g->torque_limit;
  int direction = 0;
  out.w_hat_dot = -leak * w_hat + g->B * sigma * xi;
  out.fs_hat_dot = -leak * fs_hat + g->B * xi;
  out.torque = torque;
  if (limit > 0.0) {
    if (torque > limit) {
      out.torque = limit;
      direction = 1;
    } else if (torque < -limit) {
      out.torque = -limit;
      direction = -1;
    }
  }
  if (kConditionalIntegration && direction != 0) {
    const double d = (double)direction;
    if (d * out.fs_hat_dot > 0.0) out.fs_hat_dot = 0.0;
    if (d * out.w_hat_dot * sigma > 0.0) out.w_hat_dot = 0.0;
  }
  return out;
}

size_t @p@_state_size(void) { return sizeof(double) * (size_t)@P@_STATE_DOUBLES; }

void @p@_reset(void *state) {
  double s[kStateDoubles];
  int j;
  s[kStarted] = 0.0;
  s[kRefused] = 0.0;
  for (j = 0; j < @P@_NUM_JOINTS; ++j) {
    double *x = s + kJointBase + kPerJoint * j;
    x[kLoadW] = kJoints[j].load.W_hat0;
    x[kLoadF] = kJoints[j].load.F_hat0;
    x[kMotorW] = kJoints[j].motor.W_hat0;
    x[kMotorF] = kJoints[j].motor.F_hat0;
    x[kBetaR] = 0.0;
    x[kPrevLoad] = 0.0;
    x[kPrevMotor] = 0.0;
    x[kLastTorque] = 0.0;
  }
  memcpy(state, s, sizeof s);
}

/* One period of every joint on the state copy s; the torques go to tau. */
static void StepJoints(double *s, const double *q_load, const double *q_motor,
                       const double *q_load_dot, const double *q_motor_dot, const double *ref,
                       const double *ref_dot, double *tau) {
  const int first = s[kStarted] == 0.0;
  int j;
  for (j = 0; j < @P@_NUM_JOINTS; ++j) {
    const NinaJoint *joint = &kJoints[j];
    double *x = s + kJointBase + kPerJoint * j;
    const LawOutput load = EvaluateLaw(&joint->load, ref[j] - q_load[j],
                                       ref_dot[j] - q_load_dot[j], x[kLoadW], x[kLoadF]);
    double beta_r, input, beta_r_dot, a, decay;
    LawOutput motor;
    if (first) x[kBetaR] = q_load[j] + load.torque / joint->k_s; /* beta_r(0) */
    beta_r = x[kBetaR];
    /* Eq. (51): beta_r_dot = -(k_s/k_d) beta_r + c, c = (tau_alpha + k_s alpha)/k_d + alpha_dot */
    input = (load.torque + joint->k_s * q_load[j]) / joint->k_d + q_load_dot[j];
    beta_r_dot = -(joint->k_s / joint->k_d) * beta_r + input;
    motor = EvaluateLaw(&joint->motor, joint->gear_ratio * beta_r - q_motor[j],
                        joint->gear_ratio * beta_r_dot - q_motor_dot[j], x[kMotorW], x[kMotorF]);
    tau[j] = motor.torque;
    /* Advance one period: forward Euler for the estimates, exact ZOH for Eq. (51). */
    x[kLoadW] += kSampleTime * load.w_hat_dot;
    x[kLoadF] += kSampleTime * load.fs_hat_dot;
    x[kMotorW] += kSampleTime * motor.w_hat_dot;
    x[kMotorF] += kSampleTime * motor.fs_hat_dot;
    a = joint->k_s / joint->k_d;
    decay = exp(-a * kSampleTime);
    x[kBetaR] = decay * beta_r + (1.0 - decay) * input / a;
    x[kPrevLoad] = q_load[j];
    x[kPrevMotor] = q_motor[j];
    x[kLastTorque] = tau[j];
  }
  s[kStarted] = 1.0;
  s[kRefused] = 0.0;
}

/* Steps the state s (the caller's, as a copy) unless the step must be refused; writes the new
 * torques, or on a refusal the held ones, to tau_motor and the state back to the buffer. */
static int StepOrHold(void *state, double *s, int status, const double *q_load,
                      const double *q_motor, const double *q_load_dot, const double *q_motor_dot,
                      const double *ref, const double *ref_dot, double *tau_motor) {
  double tau[@P@_NUM_JOINTS];
  int j;
  if (status == @P@_STEP_OK) {
    StepJoints(s, q_load, q_motor, q_load_dot, q_motor_dot, ref, ref_dot, tau);
    if (!AllFinite(tau, @P@_NUM_JOINTS) || !AllFinite(s, kStateDoubles)) {
      status = @P@_STEP_RESULT_NOT_FINITE;
    }
  }
  if (status != @P@_STEP_OK) {
    memcpy(s, state, sizeof(double) * kStateDoubles); /* as it was */
    s[kRefused] += 1.0;
    for (j = 0; j < @P@_NUM_JOINTS; ++j) tau[j] = s[kJointBase + kPerJoint * j + kLastTorque];
  }
  for (j = 0; j < @P@_NUM_JOINTS; ++j) tau_motor[j] = tau[j];
  memcpy(state, s, sizeof(double) * kStateDoubles);
  return status;
}

int @p@_step_with_velocity(void *state, const double *q_load, const double *q_motor,
                           const double *q_load_dot, const double *q_motor_dot,
                           const double *ref, const double *ref_dot, const double *ref_ddot,
                           double *tau_motor) {
  double s[kStateDoubles];
  const int n = @P@_NUM_JOINTS;
  const int finite = AllFinite(q_load, n) && AllFinite(q_motor, n) && AllFinite(q_load_dot, n) &&
                     AllFinite(q_motor_dot, n) && AllFinite(ref, n) && AllFinite(ref_dot, n);
  (void)ref_ddot; /* NINA's laws do not use the reference acceleration */
  memcpy(s, state, sizeof s);
  return StepOrHold(state, s, finite ? @P@_STEP_OK : @P@_STEP_INPUT_NOT_FINITE, q_load, q_motor,
                    q_load_dot, q_motor_dot, ref, ref_dot, tau_motor);
}

int @p@_step(void *state, const double *q_load, const double *q_motor, const double *ref,
             const double *ref_dot, const double *ref_ddot, double *tau_motor) {
  double s[kStateDoubles];
  double q_load_dot[@P@_NUM_JOINTS], q_motor_dot[@P@_NUM_JOINTS];
  const int n = @P@_NUM_JOINTS;
  const int finite = AllFinite(q_load, n) && AllFinite(q_motor, n) && AllFinite(ref, n) &&
                     AllFinite(ref_dot, n);
  int first, j;
  double span;
  (void)ref_ddot;
  memcpy(s, state, sizeof s);
  first = s[kStarted] == 0.0;
  span = (1.0 + s[kRefused]) * kSampleTime; /* back to the last accepted sample */
  for (j = 0; j < @P@_NUM_JOINTS; ++j) {
    const double *x = s + kJointBase + kPerJoint * j;
    q_load_dot[j] = first ? 0.0 : (q_load[j] - x[kPrevLoad]) / span;
    q_motor_dot[j] = first ? 0.0 : (q_motor[j] - x[kPrevMotor]) / span;
  }
  return StepOrHold(state, s, finite ? @P@_STEP_OK : @P@_STEP_INPUT_NOT_FINITE, q_load, q_motor,
                    q_load_dot, q_motor_dot, ref, ref_dot, tau_motor);
}
)";

// A C double literal that reads back to the same double: 17 significant digits, and always
// a '.' or an exponent (`2` would make `1 / NINA_SAMPLE_TIME` integer division). Only finite
// values reach here (CheckNumbers).
std::string C17(double v) {
  std::string text = fmt::format("{:.17g}", v);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

// What the generated code divides by must be > 0, and everything it compiles in must be
// finite (`inf` and `nan` are not C literals). The gains loader checks the same; this
// guards callers that build a GainsFile themselves.
void CheckNumbers(const controllers::ControllerConfig& c, const std::string& file) {
  enum class Range { kPositive, kAnyFinite };
  const auto require = [&](double v, Range range, const std::string& key) {
    const bool positive = range == Range::kPositive;
    if (!std::isfinite(v) || (positive && !(v > 0.0))) {
      throw core::InputError(file, 0, key,
                             fmt::format("the c-controller export needs a finite number{}, found {}",
                                         positive ? " > 0" : "", v));
    }
  };
  require(*c.sample_time, Range::kPositive, "controller.sample_time");
  for (int j = 0; j < c.num_joints(); ++j) {
    const std::string map = c.num_joints() > 1 ? fmt::format("controller.inverse_map[{}]", j)
                                               : std::string("controller.inverse_map");
    require(c.inverse_map[j].k_s, Range::kPositive, map + ".k_s");
    require(c.inverse_map[j].k_d, Range::kPositive, map + ".k_d");
    for (const auto& [side, s] : {std::pair{"load", &c.load[j]}, std::pair{"motor", &c.motor[j]}}) {
      const std::string key = fmt::format("controller.subsystems[{}_{}].", side, j + 1);
      require(s->gains.theta_s, Range::kPositive, key + "theta_s");
      require(s->gains.K, Range::kAnyFinite, key + "K");
      require(s->gains.A, Range::kAnyFinite, key + "A");
      require(s->gains.B, Range::kAnyFinite, key + "B");
      require(s->gains.Lambda, Range::kAnyFinite, key + "Lambda");
      require(s->w_hat0, Range::kAnyFinite, key + "W_hat0");
      require(s->fs_hat0, Range::kAnyFinite, key + "F_hat0");
    }
  }
}

void ReplaceAll(std::string* text, const std::string& from, const std::string& to) {
  for (std::size_t p = text->find(from); p != std::string::npos; p = text->find(from, p + to.size())) {
    text->replace(p, from.size(), to);
  }
}

// A lower-case C identifier whose derived names (`<s>_step`, `<S>_NUM_JOINTS`) are not
// reserved: no double underscore, no trailing underscore.
bool IsCIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 32 || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  if (s.back() == '_' || s.find("__") != std::string::npos) return false;
  for (char ch : s) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  }
  return true;
}

double LimitOf(const std::vector<double>& limits, int joint) {
  const double v = joint < static_cast<int>(limits.size()) ? limits[joint] : 0.0;
  // core::Saturate: <= 0 or infinite means no limit, written as 0.
  return v > 0.0 && std::isfinite(v) ? v : 0.0;
}

std::string LawInitializer(const controllers::NinaSubsystem& s, double limit) {
  return fmt::format("{{{}, {}, {}, {}, {}, {}, {}, {}}}", C17(s.gains.theta_s), C17(s.gains.K),
                     C17(s.gains.A), C17(s.gains.B), C17(s.gains.Lambda), C17(s.w_hat0),
                     C17(s.fs_hat0), C17(limit));
}

std::string JointTable(const controllers::ControllerConfig& c, const std::vector<double>& eta) {
  std::string out;
  for (int j = 0; j < c.num_joints(); ++j) {
    out += fmt::format("  {{ /* joint {}: load_{}, motor_{} */\n    {},\n    {},\n    {}, {}, {}}}{}\n",
                       j + 1, j + 1, j + 1, LawInitializer(c.load[j], LimitOf(c.load_torque_limit, j)),
                       LawInitializer(c.motor[j], LimitOf(c.motor_torque_limit, j)),
                       C17(c.inverse_map[j].k_s), C17(c.inverse_map[j].k_d), C17(eta[j]),
                       j + 1 < c.num_joints() ? "," : "");
  }
  return out;
}

std::string Upper(std::string s) {
  for (char& ch : s) {
    if (ch >= 'a' && ch <= 'z') ch = static_cast<char>(ch - 'a' + 'A');
  }
  return s;
}

std::string HeaderComment(const io::GainsFile& g, const CControllerOptions& options,
                          const ExportInfo& info) {
  const std::string& p = options.symbol_prefix;
  std::string out = "/* The NINA cascade controller these gains were verified with, exported by\n";
  out += " * ninatune (do not edit): the same digital controller as `ninatune simulate --mode\n";
  out += " * sampled`, in C99 with libm (and memcpy) only, no allocation, no mutable globals.\n *\n";
  out += " * Per sample period, per joint: the load law (paper Eq. (7), (18), (36)) on the link\n";
  out += " * angle gives tau_alpha; Eq. (51), updated by its exact zero-order-hold solution, turns it\n";
  out += " * into the motor reference beta_r (beta_r(0) = alpha(0) + tau_alpha(0)/k_s on the first\n";
  out += " * call); the motor law tracks gear_ratio * beta_r on the motor shaft; the estimates advance\n";
  out += " * by forward Euler, with conditional integration while an output is limited.\n *\n";
  out += " * Keep identical to what was verified: the sample period (" + p + "_step once every\n";
  out += " * " + Upper(p) + "_SAMPLE_TIME s), the encoder frames (q_load the link angle, 0 = hanging\n";
  out += " * down on the rig; q_motor the motor-shaft angle before the gear, same direction), and\n";
  out += " * the reference derivatives (ref_dot, ref_ddot the exact derivatives of ref).\n *\n";
  out += " * Velocities: " + p + "_step differences the positions, " + p + "_step_with_velocity takes\n";
  out += " * measured ones. The verification below holds for the velocity source its scenarios used\n";
  out += " * (measured velocities unless they say `velocity_source: difference`): on an encoder-only\n";
  out += " * rig, verify with such a scenario before deploying " + p + "_step.\n *\n";
  out += " * gear ratio per joint:";
  for (double eta : options.gear_ratio) out += " " + C17(eta);
  out += "\n *\n * provenance:\n" + CComment(ExportProvenanceYaml(g, info, kCControllerFormatName));
  if (!g.stability_yaml.empty()) out += " * stability:\n" + CComment(g.stability_yaml);
  return out + " */\n";
}

}  // namespace

CControllerFiles FormatCController(const io::GainsFile& gains, const CControllerOptions& options,
                                   const ExportInfo& info) {
  const controllers::ControllerConfig& c = gains.controller;
  const std::string& file = info.source_path;
  if (c.type != controllers::ControllerType::kNina) {
    throw core::InputError(file, 0, "controller.type",
                           fmt::format("the c-controller export is for NINA gains, found '{}'",
                                       controllers::ControllerTypeName(c.type)));
  }
  if (!c.sample_time) {
    throw core::InputError(file, 0, "controller.sample_time",
                           "the c-controller export needs the sample period the gains were "
                           "verified at; these are continuous-only gains (no sample_time)");
  }
  CheckNumbers(c, file);
  // The gear ratios come from the command line or a plant file (the caller names which).
  if (static_cast<int>(options.gear_ratio.size()) != c.num_joints()) {
    throw core::InputError("", 0, "--gear-ratio",
                           fmt::format("expected one gear ratio per joint ({}), found {}",
                                       c.num_joints(), options.gear_ratio.size()));
  }
  for (double eta : options.gear_ratio) {
    if (!(eta > 0.0) || !std::isfinite(eta)) {
      throw core::InputError("", 0, "--gear-ratio",
                             fmt::format("expected positive finite gear ratios, found {}", eta));
    }
  }
  if (!IsCIdentifier(options.symbol_prefix)) {
    throw core::InputError("", 0, "--symbol-prefix",
                           "expected a lower-case C identifier ([a-z][a-z0-9_]*, at most 32 "
                           "characters, no double or trailing underscore), found '" + options.symbol_prefix + "'");
  }
  const std::string comment = HeaderComment(gains, options, info);
  CControllerFiles files;
  files.header = comment + "\n" + kHeaderTemplate;
  files.source = "/* " + std::string(kCControllerSourceName) + ": see " + kCControllerHeaderName +
                 " (exported by ninatune, do not edit). */\n" + kSourceTemplate;
  for (std::string* text : {&files.header, &files.source}) {
    ReplaceAll(text, "@joints@", fmt::format("{}", c.num_joints()));
    ReplaceAll(text, "@sample_time@", C17(*c.sample_time));
    ReplaceAll(text, "@conditional@", c.conditional_integration ? "1" : "0");
    ReplaceAll(text, "@joint_table@", JointTable(c, options.gear_ratio));
    ReplaceAll(text, "@p@", options.symbol_prefix);
    ReplaceAll(text, "@P@", Upper(options.symbol_prefix));
  }
  return files;
}

}  // namespace ninatune::tuners
