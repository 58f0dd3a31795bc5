// The printed texts of an identification (identify.h): the priors, the faults and the
// parameter table, the starts.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "identification/identify.h"

namespace ninatune::identification {

namespace {

// A posterior sigma above the prior's (the HAC sandwich can give one): the data did not
// narrow the prior at all, so the interval is the prior's compromise, not a measurement.
std::string WiderThanPrior(double ratio) {
  return ratio > 1.0 ? ": WIDER than the prior, the data do not narrow it (the prior decides it)" : "";
}

}  // namespace

std::string FormatPriors(const IdentifyResult& result) {
  std::string out;
  for (const ParameterEstimate& e : result.parameters) {
    const auto it = result.spec.parameters.find(e.name);
    if (it == result.spec.parameters.end() || !it->second.prior || !std::isfinite(e.sigma))
      continue;
    const PriorSpec& prior = *it->second.prior;
    if (prior.kind == PriorKind::kLogNormal) {
      out += fmt::format(
          "prior {}: log-normal, median {:.6g}, factor {:.4g}; posterior {:.6g}, sigma {:.4g} "
          "(in log units {:.3g} of the prior's){}\n",
          e.name, prior.median, prior.factor, e.value, e.sigma,
          prior.PosteriorRatio(e.value, e.sigma), WiderThanPrior(prior.PosteriorRatio(e.value, e.sigma)));
      continue;
    }
    out += fmt::format(
        "prior {}: mean {:.6g}, sigma {:.4g}; posterior {:.6g}, sigma {:.4g} ({:.3g} of the "
        "prior's){}\n",
        e.name, prior.mean, prior.sigma, e.value, e.sigma, e.sigma / prior.sigma,
        WiderThanPrior(e.sigma / prior.sigma));
  }
  return out;
}

std::string FormatLogsNotEstimable(const IdentifyResult& result) {
  const OutputErrorResult& oe = result.output_error;
  std::string out;
  for (std::size_t i = 0; i < oe.logs_not_estimable.size(); ++i) {
    out += fmt::format(
        "notice: {}: {:.0f} % of its variance is informed by one log alone; its scatter over "
        "the logs covers the rest (logs_scatter_not_estimable)\n",
        oe.logs_not_estimable[i], 100.0 * oe.logs_not_estimable_share[i]);
  }
  return out;
}

std::string FormatStarts(const IdentifyResult& result) {
  if (!result.starts) return "";
  const StartsDecision& d = *result.starts;
  const auto passed = std::count_if(d.records.begin(), d.records.end(),
                                    [](const StartRecord& r) { return r.outcome == "plant"; });
  std::string out = fmt::format("starts: {} fitted, {} passed every gate", d.records.size(), passed);
  if (d.best < 0) return out + "; none is a plant: the result is start 1's\n";
  out += fmt::format("; the best is start {}", d.best + 1);
  if (d.dof > 0.0) {
    out += fmt::format("; in the 95 % set: QLR / c <= chi^2_{{0.95, {:.3g}}} = {:.4g} (c = {:.4g})",
                       d.dof, d.threshold, d.scale);
  } else {
    out += " (no covariance: no test, the best alone)";
  }
  out += fmt::format("\n{:>7} {:<22} {:>14} {:>10} {:>7} {}\n", "start", "outcome", "objective*",
                     "QLR / c", "in set", "");
  for (const StartRecord& r : d.records) {
    out += fmt::format("{:>7} {:<22} {:>14.7g} {:>10.4g} {:>7} {}\n", r.start + 1, r.outcome,
                       r.objective, r.statistic, r.in_set ? "yes" : "no",
                       r.start == d.best ? "(best)" : r.same_as_best ? "(the best's minimum)" : "");
  }
  out += "  * the cost at the data's noise levels; the best is the lowest at its own weights, "
         "on which QLR is taken\n";
  for (std::size_t i = 0; i < d.widened.size(); ++i) {
    out += fmt::format("starts: the {} interval widened {:.3g}x to [{:.6g}, {:.6g}] by the set's "
                       "other minima\n",
                       d.widened[i], d.widening[i], d.widened_lower[i], d.widened_upper[i]);
  }
  return out;
}

std::string FormatJackknife(const IdentifyResult& result) {
  if (!result.jackknife) return "";
  const JackknifeResult& j = *result.jackknife;
  const auto converged = std::count(j.outcomes.begin(), j.outcomes.end(), "converged");
  std::string out = fmt::format("jackknife: {} fits, each without one of {} blocks of the logs; "
                                "{} converged; t_{{0.975, {}}} = {:.4g}{}\n",
                                j.outcomes.size(), j.blocks, converged, j.blocks - 1, j.t_quantile,
                                j.complete ? "; each fit's estimates and the jackknife's 95 % interval:"
                                           : "; no interval:");
  if (!j.complete) {
    for (std::size_t b = 0; b < j.outcomes.size(); ++b) {
      out += fmt::format("  without block {}: {}\n", b + 1, j.outcomes[b]);
    }
    return out;
  }
  out += fmt::format("  {:<16}", "without block");
  for (int b = 1; b <= j.blocks; ++b) out += fmt::format(" {:>12}", b);
  out += "\n";
  for (std::size_t k = 0; k < result.parameters.size() && k < j.lower95.size(); ++k) {
    const ParameterEstimate& p = result.parameters[k];
    const bool listed = std::find(j.unbounded.begin(), j.unbounded.end(), p.name) != j.unbounded.end();
    if (!std::isfinite(j.lower95[k]) && !listed) continue;
    out += fmt::format("  {:<16}", p.name);
    for (const std::vector<double>& fit : j.values) out += fmt::format(" {:>12.5g}", fit[k]);
    out += listed ? "  interval not finite\n"
                  : fmt::format("  [{:.5g}, {:.5g}]\n", j.lower95[k], j.upper95[k]);
  }
  for (std::size_t i = 0; i < j.widened.size(); ++i) {
    out += fmt::format("jackknife: the {} interval widened {:.3g}x to [{:.6g}, {:.6g}]\n",
                       j.widened[i], j.widening[i], j.widened_lower[i], j.widened_upper[i]);
  }
  return out;
}

std::string FormatFaults(const std::vector<IdentificationFault>& faults) {
  std::string out;
  for (const IdentificationFault& f : faults) {
    out += fmt::format("{}: {}\n", FaultKindName(f.kind), f.message);
  }
  return out;
}

std::string FormatParameterTable(const std::vector<ParameterEstimate>& parameters) {
  std::string out = fmt::format("{:<18} {:>13} {:>12} {:>29}\n", "parameter", "value", "1-sigma",
                                "95 % interval");
  for (const ParameterEstimate& p : parameters) {
    std::string sigma, interval;
    if (p.fixed) {
      sigma = "fixed";
    } else if (p.at_zero) {
      sigma = "n/a";
      interval = "at zero (its lower limit)";
    } else if (!p.identifiable) {
      sigma = "n/a";
      interval = "not identifiable";
    } else {
      sigma = fmt::format("{:.4g}", p.sigma);
      interval = fmt::format("[{:.6g}, {:.6g}]", p.lower95, p.upper95);
    }
    out += fmt::format("{:<18} {:>13.6g} {:>12} {:>29}\n", p.name, p.value, sigma, interval);
  }
  return out;
}

}  // namespace ninatune::identification
