// The faults of a finished fit (identify.cc appends them to IdentifyResult::faults): the
// output error's own (AddOutputErrorFaults), and the two acceptance gates on the identified
// plant, each a validation_rejected fault that keeps the plant from being the result
// (it is written beside, as rejected): CheckValidationFit (the free-run fit against
// min_fit_percent) and CheckResidualRms (the output error's residual RMS in the data's
// noise levels against max_residual_rms).
#pragma once

#include <string>

#include <cstddef>
#include <vector>

#include "identification/identify.h"
#include "identification/numerical_outcome.h"
#include "identification/output_error.h"

namespace ninatune::identification {

// The fit's own faults, appended to `faults`: a failed (or non-finite), unconverged fit,
// each rank deficiency (not_identifiable, over `num_logs` logs), a failed covariance.
void AddOutputErrorFaults(const OutputErrorResult& oe, std::size_t num_logs,
                          std::vector<IdentificationFault>* faults);

// "; g_load is <g> < 0, so the free-running rig is unstable ...: validate over windows
// (identification.validation_horizon ...)" when the result's g_load is negative (gravity_sign:
// any) and the spec validates in one free run over the whole log; "" otherwise. Appended to
// the messages of a free run that fails (CheckValidationFit, a non-finite simulation).
std::string UnstableFreeRunHint(const IdentifyResult& result);

// The free-run fit of every position channel of the validation logs (the estimation logs
// when there are none) against min_fit_percent: one validation_rejected fault for the lot.
void CheckValidationFit(IdentifyResult* result);

// The output error's residual_rms_sigma against max_residual_rms (nothing for the equation
// error): a validation_rejected fault naming the RMS, the data's noise levels, the limit,
// the spec key and the likely causes (the solves that stopped short, when any did).
void CheckResidualRms(IdentifyResult* result);

}  // namespace ninatune::identification
