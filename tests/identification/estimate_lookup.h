// Looking up one parameter's estimate in an identification result, for the tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "identification/identify.h"

namespace ninatune::identification {

// The estimate named `name` (a test failure and an empty estimate when there is none).
inline const ParameterEstimate& FindEstimate(const std::vector<ParameterEstimate>& p, const std::string& name) {
  const auto it = std::find_if(p.begin(), p.end(), [&](const ParameterEstimate& e) { return e.name == name; });
  if (it == p.end()) {
    ADD_FAILURE() << name;
    static const ParameterEstimate kMissing{};
    return kMissing;
  }
  return *it;
}

// estimate / truth - 1.
inline double RelativeError(const IdentifyResult& r, const std::string& name, double truth) {
  return FindEstimate(r.parameters, name).value / truth - 1.0;
}

}  // namespace ninatune::identification
