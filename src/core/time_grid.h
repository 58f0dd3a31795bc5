// The one check of every duration, period and step ninatune reads (scenario duration and
// output_period, a tuning problem's or compare config's sample_time and rk4_step, the
// --sample-time, --rk4-step and --budget flags, an excitation's duration and sampling time):
// finite and positive, a period shorter than the span it divides, and the number of samples
// or steps it implies within a stated limit. A degenerate value (an output_period of 5e-324
// that overflows the sample count, a sample time of 1e-300 or longer than the scenario, NaN)
// used to give an empty run reported as "ok"; now it is bad input (exit 2) naming the key or
// flag, found where it is loaded.
//
// The limits bound memory and time: a trace holds about 400 bytes per sample (two joints),
// so 2,000,000 samples stay under ~1 GB; 100,000,000 integrator steps or controller updates
// are minutes of work. Raise them with NINATUNE_MAX_SAMPLES and NINATUNE_MAX_STEPS.
#pragma once

#include <string>
#include <string_view>

namespace ninatune::core {

enum class GridKind {
  kSamples,  // output samples kept in memory (trace rows, log rows)
  kSteps,    // integrator steps or controller updates (time, not memory)
};

// The limit of a kind, from the environment variable or its default (throws core::InputError
// for a malformed variable).
double GridLimit(GridKind kind);

// "" when `seconds` is a finite number > 0, else "expected a finite duration > 0 s, found nan".
std::string DurationProblem(double seconds);

// "" when `period` is finite, > 0, shorter than `span` (strictly), and span / period is within
// GridLimit(kind); else what is wrong, naming the count and the limit, e.g.
// "the output period 1e-12 s over 10 s gives 1e+13 samples; the limit is 2000000 samples
// (raise the period, shorten the duration, or set NINATUNE_MAX_SAMPLES)".
// `what` names the period in the message ("output period", "RK4 step", "sample time").
std::string PeriodProblem(double period, double span, GridKind kind, std::string_view what);

}  // namespace ninatune::core
