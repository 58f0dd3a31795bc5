// Step-response metrics (paper Section 6.3, Figure 8) of one subsystem's tracked position
// against a step of its reference from `initial` to `final` at `step_time`.
// With the normalised response y(t) = (q(t) - initial) / (final - initial), over the samples
// with t >= step_time:
//   rise time      10 % -> 90 % of the step: t(y first reaches 0.9) - t(y first reaches 0.1)
//                  (s), NaN if either level is never reached
//   settling time  last time |q - final| leaves settling_fraction (2 %) of |final - initial|
//                  (s, from step_time): 0 if inside from step_time on, NaN if the last
//                  sample is still outside (never settles within the record)
//   overshoot      max excursion beyond `final`, percent of the step size:
//                  100 max(0, max_t y(t) - 1)
//
// Conventions: level crossings (rise) and the band entry (settling) are linearly
// interpolated between samples; if the first sample at or after step_time is already past
// a level, that sample's time is the crossing. The overshoot is the sampled maximum. The
// metrics do not depend on the step's sign. A zero-size step (final == initial) or no sample
// at or after step_time gives NaN rise and settling times and 0 overshoot; a NaN position
// sample counts as outside the settling band and makes the overshoot NaN. `time` is
// increasing; vectors of different lengths are used over their common prefix.
//
// Thread safety: a pure function; safe to call concurrently.
#pragma once

#include <optional>
#include <vector>

#include "src/simulation/scenario.h"
#include "src/simulation/trace.h"

namespace ninatune::metrics {

struct StepMetrics {
  double rise_time_s = 0.0;
  double settling_time_s = 0.0;
  double overshoot_percent = 0.0;
};

StepMetrics ComputeStepMetrics(const std::vector<double>& time, const std::vector<double>& position,
                               double initial, double final, double step_time,
                               double settling_fraction = 0.02);

// Disturbance recovery (Figure 8): the time after `edge` (a disturbance switching on or off)
// until |error| stays within `tolerance` (same unit as error) up to `until`, over the samples
// with edge <= t < until: (the last such sample outside) - edge, 0 when none is outside.
// NaN ("not reached") when no sample lies in [edge, until) or the last sample outside is
// within 1e-9 s of `until` (`compare` passes the next edge, or the end of the run + 1e-9 s so
// that a run still outside at its last sample never recovered). `time` is increasing.
double RecoveryTime(const std::vector<double>& time, const std::vector<double>& error, double edge,
                    double until, double tolerance);

// Holding error: max |error| over the samples with from <= t < to (0 when there are none).
double HoldingError(const std::vector<double>& time, const std::vector<double>& error, double from,
                    double to);

// The disturbance edges of `scenario`: every disturbance's start and finite stop, increasing,
// each time once.
std::vector<double> DisturbanceEdges(const simulation::Scenario& scenario);

// Figure 8 for one joint of a run whose reference is a step: the step metrics of the load
// position, the holding error over the second before the first disturbance edge (before the
// end of the run when there is none), and the recovery after each edge of DisturbanceEdges,
// until the next edge or the end of the run (RecoveryTime with `until` = the next edge, or
// the duration + 1e-9 s for the last edge).
struct DisturbanceStepResponse {
  StepMetrics step;
  double holding_error = 0.0;          // max |e| in [first edge - 1 s, first edge), rad
  std::vector<double> recovery_times;  // s, one per edge (NaN: not reached)
};

// Of joint `joint` (0-based) of `trace`, a run of `scenario`; `tolerance` is in rad. Nothing
// when the joint's reference is not a step, the trace has no samples or no load subsystem
// of that joint.
std::optional<DisturbanceStepResponse> ComputeDisturbanceStepResponse(
    const simulation::Trace& trace, const simulation::Scenario& scenario, int joint,
    double tolerance);

}  // namespace ninatune::metrics
