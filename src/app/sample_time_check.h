// The controller period `verify` and `export` run the gains at (--sample-time, else the gains'
// own sample_time) against every scenario of the set, naming the flag or key it came from.
#pragma once

#include "src/io/gains_file.h"
#include "tuners/verification.h"

namespace ninatune::app {

inline void CheckSampleTimeFits(const tuners::VerificationSet& set, double flag,
                                const io::GainsFile& gains) {
  if (flag > 0.0) {
    tuners::CheckSampleTimeFitsScenarios(set.scenarios, flag, "--sample-time");
  } else if (gains.controller.sample_time) {
    tuners::CheckSampleTimeFitsScenarios(set.scenarios, *gains.controller.sample_time,
                                         "controller.sample_time");
  }
}

}  // namespace ninatune::app
