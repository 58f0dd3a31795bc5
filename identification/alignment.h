// Channel delays: real rigs sample their channels at different instants (the
// KUKA link encoder lags the motor encoder by about 3 ms). Every channel's delay is taken
// against q_motor (positive = the channel lags q_motor) and undone before any fit by
// advancing the channel: x'(t) = x(t + d), cubic (Catmull-Rom) interpolation for angles,
// linear for torques, the ends held.
//
// Estimation (`alignment: auto`, the default): the delay of q_load, tau_motor and (when
// logged) tau_load that makes the rig equations hold best. The equation error (equation_
// error.h) is solved on the aligned, filtered signals for every candidate; the objective is
// its profile log-likelihood with one unknown noise level per equation block,
//   L(d) = sum_b n_b log(rms_b(d)),
// minimised channel by channel (a grid of whole samples over +-8 samples, then a golden-
// section search to 2e-2 of a sample within +-1 sample of the best; then, since the
// channels' delays are coupled, golden-section searches within +-2 and then +-0.5 samples),
// on at most 1000 rows per log. The
// filtered signals are shifted (filtering commutes with the shift), so the filter runs once.
// A stiff joint (after the provisional shift that makes the deflection smallest, the residual
// deflection's RMS below the link's motion over one sample, RMS(q_load_dot) h: 0.09-0.19 of
// it on the KUKA axes; the 2 kg synthetic rig at 1 kHz, 22-24 times it, is not; measured
// after the shift, since before it the lag's own delay times q_load_dot is most of the
// deflection; the ratio scales with 1 / h and with the part of the deflection the excitation
// drives): a fraction of a sample of q_load delay changes the deflection the equation error's
// link row sees by as much as the deflection itself, the row trades the delay against b_load
// and its minimum is decided by model error (on the KUKA axes it runs to 28-32 ms), so
// q_load's delay is the one that minimises the deflection's variance instead. (The deflection
// against 0.5 % of the link motion's RMS, an earlier rule, depends on the excitation's
// amplitude: axis 2's recording C, the smallest link motion, measured 0.51 % and took the
// equation error's 30 ms.)
// An estimate at the end of the +-8-sample range is not resolved (at_limit) and not applied.
// The motor torque is a held command: in the equation error the torque acting at t_k is the
// mean of the commands before and after t_k (the logged sequence half a sample late), so a
// zero-order-hold log without delay has tau_motor delay 0, as the output error (which holds
// the torque) needs.
// Uncertainty: sigma_d from the curvature of L at the optimum, times sqrt(the equation error's
// row spacing / the residual's correlation length), a white-residual estimate widened for the
// filter's correlation; a rough figure, reported as such.
//
// The equation error's Coulomb column is the filtered tanh of the velocity, as the filtered
// torque holds it (preprocessing.h); with tanh of the filtered velocity instead, the
// mismatch at every velocity reversal moved the torque delay by +0.28 ms on the 2 kg
// synthetic rig (reports/identification_defects/README.md).
// Resolution: an estimated delay below half a sample period in magnitude is reported but not
// applied (applied = false, seconds = 0): on logs without delays the estimate is biased by
// a fraction of a sample (1 kHz synthetic logs with 16/12-bit encoders: q_load +0.04 ms, the
// trade of a q_load delay d against b_load, k_s d = b_load, and the encoders' quantisation
// move it; tau_motor +0.005 ms), and undoing such a bias cost the output error more than it
// gained (95 % coverage fell from 98 % to 14 % when applied, with the larger biases before
// the Coulomb column was filtered).
//
// `alignment: off`: no delays. `alignment: {q_load: 0.0027}`: the given delays (s), the
// others 0. Rigid axis: no alignment (one position channel).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

struct ChannelDelay {
  std::string channel;     // q_load, tau_motor, tau_load
  double seconds = 0.0;    // positive: the channel lags q_motor
  double sigma = 0.0;      // s, 1-sigma (estimated delays only; 0 otherwise)
  std::string origin;      // "estimated", "spec", "off"
  double estimated = 0.0;  // s, the estimate (estimated delays only)
  bool applied = true;     // false: an estimate below half a sample, not applied
  bool at_limit = false;   // the estimate is at the end of the search range: not applied
  std::string method;      // "equation error" or "smallest deflection" (estimated only)
};

// The channels whose delay the rig's alignment handles (tau_load only when every log has it).
std::vector<std::string> AlignedChannels(ModelKind kind, const std::vector<ExperimentLog>& logs);

// `log` with every channel in `delays` advanced by its delay.
ExperimentLog AdvanceChannels(const ExperimentLog& log, const std::vector<ChannelDelay>& delays);

// Estimates the delays (see the file comment). `pre` must have its cut-off set; `fixed` and
// `gravity` as the equation error takes them (the spec's fixed values and gravity_sign).
std::vector<ChannelDelay> EstimateDelays(ModelKind kind, const std::vector<ExperimentLog>& logs,
                                         const KnownConstants& constants,
                                         const PreprocessingSpec& pre,
                                         const std::map<std::string, double>& fixed, GravitySign gravity);

}  // namespace ninatune::identification
