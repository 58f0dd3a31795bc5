// Spec values checked against the logs before any fitting: values that are legal numbers
// but turn the logs into garbage that only the fit would find (and then name its own fault,
// not the key). Each failure is a core::InputError (exit 2) naming the spec file, line and
// key (or the command-line flag that set it) and the log:
//   - a given channel delay (alignment: {q_load: <s>}) of at least a quarter of a log: the
//     advanced channel would be its edge sample over that part of the log;
//   - a low-pass cut-off (preprocessing.cutoff_hz, --cutoff-hz) above the Nyquist frequency
//     of a log, or below its frequency resolution 1 / duration (nothing but the mean is
//     left);
//   - a dead motor encoder: q_motor changing in fewer than kMinimumEncoderChanges samples
//     while q_load travels more than kDeadEncoderTravel (rad), more than a joint's spring
//     deflects (a held motor lets the link move by the deflection only).
// A load encoder that does not change while the motor moves is a dead encoder or a clamped
// link, which the data cannot tell apart: CheckEncoders returns it as not_identifiable
// (J_load, b_load, g_load; exit 2) before the output error; the equation error names the same
// parameters by its zero columns. A log in which neither encoder moves is no_excitation.
// A motor torque column that stays constant while the motor moves (a dead channel, the wrong
// column: the motion of an unpowered joint shows only ratios of the parameters) is a
// core::InputError naming it (CheckMotorTorque) before the delays and fits. A motor torque,
// or a joint torque sensor (tau_load), that correlates negatively with the acceleration it
// drives (a scale of -1 too many or too few, a drive that logs the reaction torque) is a
// warning naming the column's scale key, not an error: correctly signed stretches of
// closed-loop logs do it too (kInvertedTorqueCorrelation).
// The size limit (max_samples, --max-samples) is checked while a log is read
// (experiment_log.h), before the rows are converted.
#pragma once

#include <optional>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/numerical_outcome.h"
#include "identification/output_error.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

inline constexpr int kMinimumEncoderChanges = 10;
inline constexpr double kDeadEncoderTravel = 0.2;  // rad, link side

// Given delays and the cut-off against every log (estimation and validation).
void CheckSpecAgainstLogs(const ExperimentSpec& spec, const std::vector<ExperimentLog>& logs);

// The spec's settings against the method chosen (the command line's or the spec's): with the
// equation error no prior (it has no prior residual), no starts (linear least squares has
// one solution) and no jackknife (it repeats the output error); with the output error no
// starts beside a robust loss (their test is of the least-squares cost,
// identification/multi_start.h). The equation error's bounds are refused too, but for a lower
// bound at or below 0 alone on a non-negative parameter (a friction, g_load by default), which the
// equation error's active set holds anyway. core::InputError at the key or flag.
void CheckMethodSettings(const ExperimentSpec& spec, ModelKind kind, bool output_error);

// The jackknife's blocks (spec jackknife.blocks) against the estimation logs: every block at
// least one shooting segment long (jackknife.h JackknifeMinSamples, the longest over the
// logs), else core::InputError naming the key and the largest count that fits.
void CheckJackknifeBlocks(const ExperimentSpec& spec, const std::vector<ExperimentLog>& logs,
                          const OutputErrorOptions& options);

// The partial correlation of the motor torque (rig: tau_motor, rigid axis: tau) with the
// motor acceleration, given the other terms of the motor's balance (DESIGN.md section 2):
// velocity, Coulomb column and a constant, and for the rig the spring deflection
// q_motor / eta - q_load and its rate (the joint torque), sin q_load and q_load_dot (what of
// the link's gravity and friction reaches the motor when the deflection is below the
// encoder's resolution). The motor inertia is positive, so a correctly signed log correlates
// positively, an inverted one by exactly the opposite amount (the balance is linear in the
// torque). In [-1, 1]; 0 when the acceleration is nothing beyond the other terms.
double TorqueAccelerationCorrelation(ModelKind kind, const PreprocessedLog& log,
                                     double gear_ratio);

// The same for the rig's joint torque sensor (tau_load = tau_e): its partial correlation
// with the link acceleration given q_load_dot, sin q_load and a constant (the link's balance
// J_load q_ddot + b_load q_dot + g_load sin q = tau_e). The example logs: +0.999 or more;
// the test suite's moving logs +0.968 or more; a clamped or still link about 0 (|c| < 0.003).
double LinkTorqueCorrelation(const PreprocessedLog& log);

// Below -kInvertedTorqueCorrelation the torque is suspected of being inverted: a warning
// naming the scale that would invert it, never a refusal. Correctly signed, the whole KUKA
// recordings correlate at +0.25 (axis 3, B) to +0.83 (axis 2, B), EMPS at +0.998, the example
// and synthetic-defect rig logs at +0.98 to +0.9996; inverted, each gives the opposite value.
// But stretches of correctly signed closed-loop logs correlate negatively too (the first 5 s
// of KUKA axis 3 A: -0.18; rows 1000-1300 of configs/examples/rig_2kg_estimation.csv: -0.99),
// where the feedback torque opposes a disturbance, so the sign alone cannot refuse a log.
inline constexpr double kInvertedTorqueCorrelation = 0.1;

// For a log whose motor moves (MotionProblem of `filtered` is empty): throws a
// core::InputError naming the torque column when it is constant over the log (a dead
// channel), and returns a warning for the motor torque or the rig's tau_load when it
// correlates below -kInvertedTorqueCorrelation (see above). `filtered` is `raw`
// preprocessed.
std::vector<std::string> CheckMotorTorque(ModelKind kind, const ExperimentSpec& spec,
                                          const KnownConstants& constants,
                                          const ExperimentLog& raw,
                                          const PreprocessedLog& filtered);
// CheckMotorTorque of every estimation log (`preprocessed`, in the same order) and every
// held-out validation log (`validation_preprocessed`, in the same order), its warnings
// appended to `warnings`.
void CheckTorqueChannels(ModelKind kind, const ExperimentSpec& spec, const KnownConstants& constants,
                         const std::vector<ExperimentLog>& estimation,
                         const std::vector<PreprocessedLog>& preprocessed,
                         const std::vector<ExperimentLog>& validation,
                         const std::vector<PreprocessedLog>& validation_preprocessed,
                         std::vector<std::string>* warnings);

// The encoders of every log (rig only): throws for a dead motor encoder in any log, and
// returns the first estimation log whose load encoder is still while its motor moves as a
// not_identifiable fault (the output error's; the equation error names the same by its
// zero columns); nothing when the spec fixes J_load, b_load and g_load or gives each a prior
// (then the link is the spec's, and a clamped link is a valid experiment).
std::optional<IdentificationFault> CheckEncoders(ModelKind kind, const ExperimentSpec& spec,
                                                 const KnownConstants& constants,
                                                 const std::vector<ExperimentLog>& estimation,
                                                 const std::vector<ExperimentLog>& validation);

}  // namespace ninatune::identification
