#include "src/core/time_grid.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "src/core/input_error.h"

namespace ninatune::core {
namespace {

const char* Variable(GridKind kind) {
  return kind == GridKind::kSamples ? "NINATUNE_MAX_SAMPLES" : "NINATUNE_MAX_STEPS";
}
const char* Unit(GridKind kind) { return kind == GridKind::kSamples ? "samples" : "steps"; }

}  // namespace

double GridLimit(GridKind kind) {
  const double fallback = kind == GridKind::kSamples ? 2e6 : 1e8;
  const char* text = std::getenv(Variable(kind));
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(value) || value < 1.0) {
    throw InputError("", 0, Variable(kind),
                     fmt::format("expected a number of {} >= 1, found '{}'", Unit(kind), text));
  }
  return value;
}

std::string DurationProblem(double seconds) {
  if (std::isfinite(seconds) && seconds > 0.0) return "";
  return fmt::format("expected a finite duration > 0 s, found {}", seconds);
}

std::string PeriodProblem(double period, double span, GridKind kind, std::string_view what) {
  if (!std::isfinite(period) || period <= 0.0) {
    return fmt::format("expected a finite {} > 0 s, found {}", what, period);
  }
  if (!(period < span)) {
    return fmt::format("expected the {} to be shorter than the {:g} s it divides, found {:g} s "
                       "(that run would hold no {})",
                       what, span, period, Unit(kind));
  }
  const double count = span / period;
  const double limit = GridLimit(kind);
  if (!(count <= limit)) {
    return fmt::format("the {} {:g} s over {:g} s gives {:.3g} {}; the limit is {:.0f} {} (raise "
                       "the {}, shorten the run, or set {}=<count>)",
                       what, period, span, count, Unit(kind), limit, Unit(kind), what,
                       Variable(kind));
  }
  return "";
}

}  // namespace ninatune::core
