// The step-size control shared by the explicit embedded Runge-Kutta pairs of the sampled
// plant (Dormand-Prince 5(4), dormand_prince_integrator.h; RK4 with its third-order
// companion, rk43_integrator.h). A pair computes, from (t, x) and a step h, the solution of
// its higher order x_new and an estimate `error` of the local error of its lower order q;
// this class decides which steps are taken.
//
// Error control as CVODE's: the weighted RMS norm with weights 1/(rtol |x_i| + atol) (|x_i|
// the larger of the step's start and end), a step accepted when the norm is <= 1; the next
// step h (0.9 err^(-1/(q+1))), clamped to [0.2 h, 5 h] (at most h after a rejection). The
// first step tries the whole interval; steps land exactly on every output time (AdvanceTo
// ignores t_stop beyond t_out: it never steps past t_out), a step within 10 % of the rest
// being stretched to land. A recoverable right-hand-side failure (non-finite) counts as a
// rejection and quarters the step; a fatal one ends the call.
//
// The pairs are first same as last: the derivative at the end of an accepted step is the
// last stage, the first of the next step. A restart (a discontinuity) keeps the step size
// (the warm start) and drops that stage; ProvideDerivative hands the next one in.
//
// Counters: `steps` accepted steps, `error_test_failures` rejected ones (error test or
// right-hand side), `rhs_evaluations`, `restarts`; no Jacobians or linear setups.
// Thread safety: one instance per simulation.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include "src/simulation/integrator.h"

namespace ninatune::simulation {

class EmbeddedRungeKuttaIntegrator : public Integrator {
 public:
  IntegratorStatus AdvanceTo(double t_out, double t_stop, double* x) override;
  // Restarts at (t, x) after a discontinuity: the first stage is re-evaluated, the step
  // size is kept.
  void Restart(double t, const double* x) override;
  // Takes `x_dot` as the first stage at (t, x) (not counted among rhs_evaluations).
  void ProvideDerivative(const double* x_dot) override;
  SolverCounters counters() const override { return counters_; }
  std::string last_message() const override { return message_; }

 protected:
  // The pair's shape: `stages` derivatives a step (the last at the new solution), the order
  // q of the solution whose error is estimated (the step-size exponent is -1/(q+1)), and an
  // error norm at or below which 0.9 err^(-1/(q+1)) exceeds the growth cap 5 (so that no
  // power need be taken there): a little below (0.9 / 5)^(q+1).
  struct Pair {
    int stages;
    int estimate_order;
    double largest_growth_error;
  };
  EmbeddedRungeKuttaIntegrator(OdeSystem* system, const IntegratorOptions& options, double t0,
                               const double* x0, Pair pair);

  // One attempted step of size h from (t_, x_) to t_end (= t_ + h, or the output time a
  // landing step ends on): x_new_, error_ and every stage k_[s] (k_[0] evaluated only when
  // !first_stage_valid_; the last stage at (t_end, x_new_)). 0, or the right-hand side's
  // failure flag.
  virtual int Attempt(double h, double t_end) = 0;
  // body(std::integral_constant<int, N>) with N the state size where it is one of the
  // shipped plants' (4 per joint), else 0: for stage loops unrolled at compile time.
  template <typename Body>
  auto WithStateSize(Body&& body) const {
    switch (n_) {
      case 4: return body(std::integral_constant<int, 4>{});
      case 8: return body(std::integral_constant<int, 8>{});
      default: return body(std::integral_constant<int, 0>{});
    }
  }
  // The system's derivative, counted.
  int Rhs(double t, const double* x, double* x_dot) {
    ++counters_.rhs_evaluations;
    return system_->Derivative(t, x, x_dot);
  }
  // k_[0] at (t_, x_), unless already there.
  int FirstStage();

  OdeSystem* system_;
  const int n_;                   // system_->size()
  double t_;
  std::vector<double> x_, x_new_, error_, tmp_;
  std::vector<std::vector<double>> k_;

 private:
  // The n_ values of a state from `from` to `to`.
  void CopyState(const double* from, double* to) const;
  // Steps from t_ to t_out (AdvanceTo without the copy-out).
  IntegratorStatus Step(double t_out);
  double ErrorNorm() const;
  // ErrorNorm for a state of N components (0: n_).
  template <int N>
  double ErrorNormOfSize() const;
  // The factor of the next step after an accepted step of error norm `err` <= 1.
  double GrowthFactor(double err, bool rejected) const;

  IntegratorOptions options_;
  double exponent_;               // -1/(q+1)
  double largest_growth_error_;   // Pair::largest_growth_error
  double h_ = 0.0;                // the next step to try; 0: not yet chosen
  bool first_stage_valid_ = false;
  SolverCounters counters_;
  std::string message_;
};

// A pair whose attempted step is Derived::AttemptOfSize<N>(h, t_end), N the state size where
// WithStateSize fixes it at compile time (Derived befriends this class).
template <typename Derived>
class EmbeddedPairOfSize : public EmbeddedRungeKuttaIntegrator {
 protected:
  using EmbeddedRungeKuttaIntegrator::EmbeddedRungeKuttaIntegrator;

 private:
  int Attempt(double h, double t_end) final {
    return WithStateSize([&](auto size) {
      return static_cast<Derived*>(this)->template AttemptOfSize<decltype(size)::value>(h, t_end);
    });
  }
};

}  // namespace ninatune::simulation
