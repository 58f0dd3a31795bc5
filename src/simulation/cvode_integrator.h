// The one adapter to SUNDIALS CVODE (no SUNDIALS type leaves cvode_integrator.cc).
//
// Solver setup: BDF (CV_BDF) with Newton iteration and the dense direct linear solver
// (SUNDenseMatrix + SUNLinSol_Dense); a scalar relative tolerance and the absolute one
// scalar or per state (OdeSystem::AbsoluteToleranceScales); the Newton convergence
// coefficient of IntegratorOptions; the system's
// analytic Jacobian when it has one (OdeSystem::HasJacobian), else CVODE's difference
// quotients. Output by interpolation (CV_NORMAL to each output time); a stop time only at
// discontinuities, where the caller restarts the solver (CVodeReInit keeps the linear
// solver). Every SUNDIALS return code goes through one check; diagnostics go into
// last_message(), never to stderr. The serial vector, dense-matrix and dense-LU kernels are
// by default the adapter's own compiled copies, bit-identical to the library's
// (IntegratorOptions::cvode_kernels; Debian's library is built without optimisation).
//
// Thread safety: one CvodeIntegrator per simulation; instances share nothing.
#pragma once

#include <memory>

#include "src/simulation/integrator.h"

namespace ninatune::simulation {

class CvodeIntegrator : public Integrator {
 public:
  CvodeIntegrator(OdeSystem* system, const IntegratorOptions& options, double t0, const double* x0);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  IntegratorStatus AdvanceTo(double t_out, double t_stop, double* x) override;
  void Restart(double t, const double* x) override;
  SolverCounters counters() const override;
  std::string last_message() const override;
  std::vector<StepRecord> TakeStepLog() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ninatune::simulation
