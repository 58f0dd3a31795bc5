// Classical fourth-order Runge-Kutta with an embedded third-order companion and step-size
// control: RK4(3), an error-controlled integrator of the sampled plant (simulator.h,
// `--sampled-integrator rk43`) for plants whose spectral radius is small against the sample
// rate, where a period-long step passes its error test (integrator.h, SampledPlantIntegrator).
//
// The stages are RK4's, k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1), k3 = f(t + h/2,
// x + h/2 k2), k4 = f(t + h, x + h k3), and the solution is RK4's,
//   x_new = x + h/6 (k1 + 2 k2 + 2 k3 + k4)                 (order 4),
// so an accepted step is, to the bit, the classical RK4 step of the same h (rk4_integrator.h).
// A fifth stage at the new solution, k5 = f(t + h, x_new), first same as last, makes the
// companion x^ = x + h/6 (k1 + 2 k2 + 2 k3 + k5), of order 3 (it meets the four conditions
// of order 3: sum b = 1, sum b c = 1/2, sum b c^2 = 1/3, sum b A c = 1/6); its local error
// is estimated by
//   x_new - x^ = h/6 (k4 - k5).
// On y' = lambda y, with z = h lambda, that is (z^4/72 - z^5/144) y: one step of a mode
// |z| is accepted, at relative tolerance rtol, while |z|^4 / 72 <= rtol (about).
//
// Why a 4(3) pair: classical RK4 has no third-order companion in its own four stages (the
// order-3 conditions on its nodes have RK4's weights as their only solution), so the fifth
// stage is the estimate's price. Within one step a period it costs 4 new evaluations (the
// first stage is the sample's derivative, handed in by ProvideDerivative), where
// Dormand-Prince 5(4) costs 6. A third-order pair (Bogacki-Shampine 3(2)) is too
// inaccurate for the rig at 1 ms (dormand_prince_test.cc).
//
// Step-size control, landing, rejections and non-finite right-hand sides:
// embedded_runge_kutta.h, with the estimate's order q = 3 (next step h 0.9 err^(-1/4)).
// Stability: RK4's region reaches 2.79 along the negative real axis and 2.83 along the
// imaginary one; the error estimate rejects steps beyond it.
//
// Thread safety: one instance per simulation.
#pragma once

#include "src/simulation/embedded_runge_kutta.h"

namespace ninatune::simulation {

class Rk43Integrator : public EmbeddedPairOfSize<Rk43Integrator> {
 public:
  static constexpr int kStages = 5;
  Rk43Integrator(OdeSystem* system, const IntegratorOptions& options, double t0, const double* x0);

 private:
  friend class EmbeddedPairOfSize<Rk43Integrator>;
  // The attempted step (EmbeddedRungeKuttaIntegrator::Attempt) for a state of N components
  // (0: the size known at run time only).
  template <int N>
  int AttemptOfSize(double h, double t_end);
};

}  // namespace ninatune::simulation
