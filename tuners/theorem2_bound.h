// The Theorem-2 bound of the paper's Section 5 (Eq. (37)-(47)), per NINA subsystem j:
//
//   K_j > K_min,j = A_j (W_sj^2 + F_sj^2) / (4 B_j)                                  (37)
//   G_j = K_j - K_min,j       (the margin)
//   |xi_j|^2 <= W_sj theta_sj / G_j   once G_j > 0   (ultimate bound on the synthetic error)
//
// W_sj and F_sj bound the alternating and the steady part of the lumped nonlinearity F_j
// (Eq. (16)-(17)). The paper assumes they are known; ninatune estimates them from simulated
// F_j(t) (DESIGN.md section 7): the whole run, transients included (the bound must hold
// wherever the loop goes), is split into consecutive windows of `window` seconds (mu T_c,
// default 0.1 s), then
//
//   F_sj = safety * max over windows |mean of F_j in the window|
//   W_sj = safety * max over samples |F_j(t) - mean of its window|
//
// Windows are taken by sample time from the first sample: window k holds the samples with
// k w <= t - t_0 < (k+1) w (up to 1e-9 w, so grid times that round-off puts just below a
// boundary count as on it). A trailing window shorter than half a window is merged into the
// one before it, so a lone last sample cannot pose as a whole window. Several runs (a
// scenario set) give one bound each; MergeBounds keeps the largest.
//
// Pitfalls: B_j = 0 makes K_min infinite unless A_j = 0 (then 0); a non-finite F sample
// makes both bounds infinite (the check fails, never passes by accident). With G_j <= 0 the
// bound does not exist and `ultimate_xi_bound` is +inf.
//
// Thread safety: pure functions; safe to call concurrently.
#pragma once

#include <vector>

#include "src/controllers/nina_law.h"

namespace ninatune::tuners {

struct NonlinearityBounds {
  double steady = 0.0;       // F_s, N m
  double alternating = 0.0;  // W_s, N m
};

struct Theorem2Options {
  double window = 0.1;         // mu T_c, s (> 0)
  double safety_factor = 1.0;  // multiplies both bounds (>= 1 in practice)
};

// F_s and W_s of one simulated F(t). Fewer than one sample gives zeros.
NonlinearityBounds EstimateNonlinearityBounds(const std::vector<double>& time,
                                              const std::vector<double>& f,
                                              const Theorem2Options& options);

// The larger of each bound.
NonlinearityBounds MergeBounds(const NonlinearityBounds& a, const NonlinearityBounds& b);

struct Theorem2Check {
  double k = 0.0;                  // K_j
  double k_min = 0.0;              // A (W^2 + F^2) / (4 B)
  double margin = 0.0;             // G = K - K_min
  double ultimate_xi_bound = 0.0;  // sqrt(W theta_s / G), rad/s; +inf when G <= 0
  NonlinearityBounds bounds;
  // K > (1 + required_margin) K_min, i.e. the relative margin G / K_min is at least
  // `required_margin` (K_min = 0 holds for any K > 0).
  bool holds = false;
  // The search constraint, <= 0 when it holds: ((1 + required_margin) K_min - K) / K.
  double constraint = 0.0;
};

Theorem2Check CheckTheorem2(const controllers::NinaGains<double>& gains,
                            const NonlinearityBounds& bounds, double required_margin);

}  // namespace ninatune::tuners
