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
// The size limit (max_samples, --max-samples) is checked while a log is read
// (experiment_log.h), before the rows are converted.
#pragma once

#include <optional>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/experiment_spec.h"
#include "identification/numerical_outcome.h"

namespace ninatune::identification {

inline constexpr int kMinimumEncoderChanges = 10;
inline constexpr double kDeadEncoderTravel = 0.2;  // rad, link side

// Given delays and the cut-off against every log (estimation and validation).
void CheckSpecAgainstLogs(const ExperimentSpec& spec, const std::vector<ExperimentLog>& logs);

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
