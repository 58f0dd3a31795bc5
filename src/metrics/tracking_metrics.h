// Metrics of one simulated trace (paper Section 6.2 and DESIGN.md section 5), as pure
// functions of the trace. Angles are reported in degrees where the name says `_deg`; the
// paper's Tables 3-4 use degrees for SSP and N m for SSE.
//
//   SSP  [min e, max e] over t > t_M1 (deg)                                  (paper 6.2 a)
//   CTP  the first time after which e stays inside the SSP band enlarged by 10 % of its
//        width on each side (s); time.front() (0 for a run starting at 0) if e is inside
//        from the start                                                      (paper 6.2 b)
//   SSE  [min F_tilde, max F_tilde] over t > t_M2, F_tilde = F - F_hat (N m)  (paper 6.2 c)
//   CTE  like CTP, for F_tilde and the SSE band                              (paper 6.2 d)
//   RMS and max |e| (deg) over t > t_M1; IAE = int |e| dt, ISE = int e^2 dt, ITAE =
//   int t |e| dt over the whole run (rad, trapezoidal rule); peak |tau|; chattering =
//   total variation of tau per second, sum |tau_k+1 - tau_k| / duration (N m/s);
//   time in torque saturation (s).
//
// Conventions and pitfalls:
//  - Windows are strict: a sample at exactly t = t_M1 is not in the steady window.
//  - The paper says CTP is when e "first comes into" the SSP range; we use the stricter
//    "stays inside from then on" (DESIGN.md section 5), which does not depend on a lucky
//    early zero crossing. Because SSP is taken over t > t_M1 and the band is enlarged, e
//    never leaves it after t_M1, so CTP <= t_M1 whenever the window is not empty.
//  - Convergence times are linearly interpolated to the band-boundary crossing between the
//    last sample outside the band and the next sample, so they do not snap to the grid.
//  - RMS is the sample RMS over the window (equal to the time RMS on the uniform output
//    grid of a simulation).
//  - ITAE weights |e| by the trace's own time t (not t - time.front()).
//  - saturated_s counts sample k as saturated over [t_k, t_k+1) (zero-order hold, which is
//    how a sampled controller holds its clipped output), so the last sample adds nothing
//    and a trace saturated throughout gives exactly its time span.
//  - Signals of different lengths are used over their common prefix (with `time`); a
//    missing signal (e.g. no F_hat for a controller without an estimate) gives zeros for
//    the metrics that need it. Empty or one-sample traces give all zeros.
//  - NaN samples propagate: a NaN in a window makes that band, RMS, maximum or integral
//    NaN, and a NaN sample counts as outside every band. A finished simulation's status
//    says why; these functions never throw.
//
// Thread safety: pure functions of their arguments; safe to call concurrently.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "src/simulation/trace.h"

namespace ninatune::metrics {

struct MetricsOptions {
  double steady_state_start = 4.0;       // t_M1, s
  double estimation_steady_start = 4.0;  // t_M2, s
  double band_enlargement = 0.10;        // CTP/CTE band growth, fraction of the band width (>= 0)
};

struct SubsystemMetrics {
  std::pair<double, double> ssp_deg{0.0, 0.0};
  double ctp_s = 0.0;
  std::pair<double, double> sse{0.0, 0.0};  // N m
  double cte_s = 0.0;
  double rms_deg = 0.0;
  double max_abs_deg = 0.0;
  double iae = 0.0;   // rad s
  double ise = 0.0;   // rad^2 s
  double itae = 0.0;  // rad s^2
  double peak_tau = 0.0;       // N m
  double tau_tv_per_s = 0.0;   // N m/s
  double saturated_s = 0.0;    // s
};

struct TraceMetrics {
  std::string controller;  // "nina"
  std::string scenario;
  std::string status;      // simulation::StatusName
  // Keyed by subsystem name; std::map keeps the JSON key order deterministic.
  std::map<std::string, SubsystemMetrics> subsystems;
};

// [min, max] of `values` over samples with time > t_from (strict); {0, 0} when no sample
// qualifies; {NaN, NaN} when a qualifying sample is NaN.
std::pair<double, double> SteadyBand(const std::vector<double>& time,
                                     const std::vector<double>& values, double t_from);

// First time after which `values` stays inside `band` enlarged by `enlargement` of its width
// on each side (a zero-width band is enlarged by 1e-12 absolute):
//   [lo - enlargement (hi - lo), hi + enlargement (hi - lo)], band = {lo, hi}.
// With k the last sample outside, the result is the crossing of the boundary it was outside
// of, linearly interpolated between t_k and t_k+1. Returns time.front() when the signal is
// inside throughout, time.back() when it never settles (the last sample is outside), and 0
// for an empty signal. A band given as {hi, lo} is reordered.
double ConvergenceTime(const std::vector<double>& time, const std::vector<double>& values,
                       std::pair<double, double> band, double enlargement);

// Integral of f(t) dt by the trapezoidal rule,
//   sum_k (t_k+1 - t_k) (f_k + f_k+1) / 2;
// 0 for fewer than two samples.
double Integrate(const std::vector<double>& time, const std::vector<double>& f);

// Total variation of `values` divided by the time span (0 for fewer than two samples or a
// non-positive span):
//   sum_k |v_k+1 - v_k| / (t_last - t_first).
double TotalVariationPerSecond(const std::vector<double>& time, const std::vector<double>& values);

// All metrics of one subsystem; `time` is the trace's common time axis.
SubsystemMetrics ComputeSubsystemMetrics(const std::vector<double>& time,
                                         const simulation::SubsystemTrace& trace,
                                         const MetricsOptions& options);

// One SubsystemMetrics per SubsystemTrace, keyed by its name (names are unique in a valid
// trace; if one repeats, the later subsystem wins).
TraceMetrics ComputeTraceMetrics(const simulation::Trace& trace, const MetricsOptions& options,
                                 std::string controller, std::string scenario,
                                 std::string status);

}  // namespace ninatune::metrics
