// SUNDIALS 6.4 CVODE adapter; see cvode_integrator.h.
#include "src/simulation/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <vector>
#include <fmt/format.h>

#include "src/core/check.h"
#include "src/simulation/rk4_integrator.h"

namespace ninatune::simulation {
namespace {

struct ContextDeleter {
  void operator()(SUNContext ctx) const { SUNContext_Free(&ctx); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct MemoryDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;
using MemoryPtr = std::unique_ptr<void, MemoryDeleter>;

std::string FlagName(long flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name != nullptr ? name : fmt::format("flag {}", flag);
  std::free(name);
  return result;
}

}  // namespace

struct CvodeIntegrator::Impl {
  OdeSystem* system = nullptr;
  IntegratorOptions options;
  ContextPtr context;
  VectorPtr state;
  MatrixPtr matrix;
  SolverPtr solver;
  MemoryPtr memory;
  SolverCounters accumulated;  // counters of runs before the last restart
  std::string message;
  std::vector<StepRecord> step_log;
  VectorPtr local_errors, weights;  // for the step log

  // Setup-time failures are bugs (bad options are validated before), so they throw.
  void Check(int flag, const char* call) const {
    NINATUNE_CHECK(flag >= 0, fmt::format("{} returned {}", call, FlagName(flag)));
  }

  static int Rhs(sunrealtype t, N_Vector y, N_Vector y_dot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    return self->system->Derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(y_dot));
  }

  static int Jac(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                 N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(user_data);
    return self->system->Jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(jac));
  }

  static void ErrorHandler(int code, const char* module, const char* function, char* msg,
                           void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    self->message = fmt::format("{} {} ({}): {}", module, function, FlagName(code), msg);
  }

  // CV_NORMAL to t_out, one step at a time with a StepRecord of each (the same steps: CV_NORMAL
  // also steps until it passes t_out, then interpolates).
  int StepToLogged(double t_out, sunrealtype* t_reached) {
    void* mem = memory.get();
    CVodeGetCurrentTime(mem, t_reached);
    long nst = 0;
    CVodeGetNumSteps(mem, &nst);
    if (nst > 0 && *t_reached >= t_out) {
      const int flag = CVodeGetDky(mem, t_out, 0, state.get());
      *t_reached = t_out;
      return flag;
    }
    const long max_steps = std::max(1L, options.max_steps - accumulated.steps - nst);
    for (long k = 0; k < max_steps; ++k) {
      long failures_before = 0;
      CVodeGetNumErrTestFails(mem, &failures_before);
      const int flag = CVode(mem, t_out, state.get(), t_reached, CV_ONE_STEP);
      if (flag < 0) return flag;
      Record(failures_before);
      if (flag == CV_TSTOP_RETURN || *t_reached >= t_out) {
        return *t_reached > t_out ? CVodeGetDky(mem, t_out, 0, state.get()) : flag;
      }
    }
    return CV_TOO_MUCH_WORK;
  }

  void Record(long failures_before) {
    void* mem = memory.get();
    StepRecord r;
    CVodeGetCurrentTime(mem, &r.t);
    CVodeGetLastStep(mem, &r.h);
    CVodeGetLastOrder(mem, &r.order);
    long failures = 0;
    CVodeGetNumErrTestFails(mem, &failures);
    r.error_test_failures = failures - failures_before;
    CVodeGetEstLocalErrors(mem, local_errors.get());
    CVodeGetErrWeights(mem, weights.get());
    const double* e = N_VGetArrayPointer(local_errors.get());
    const double* w = N_VGetArrayPointer(weights.get());
    for (int i = 0; i < system->size(); ++i) {
      const double weighted = std::abs(e[i] * w[i]);
      if (weighted > r.dominant_weighted_error) {
        r.dominant_weighted_error = weighted;
        r.dominant_state = i;
      }
    }
    step_log.push_back(r);
  }

  SolverCounters Current() const {
    SolverCounters c;
    void* mem = memory.get();
    CVodeGetNumSteps(mem, &c.steps);
    CVodeGetNumRhsEvals(mem, &c.rhs_evaluations);
    CVodeGetNumJacEvals(mem, &c.jacobian_evaluations);
    CVodeGetNumLinSolvSetups(mem, &c.linear_setups);
    CVodeGetNumErrTestFails(mem, &c.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(mem, &c.nonlinear_failures);
    long jac_rhs = 0;  // RHS calls spent on difference-quotient Jacobians
    CVodeGetNumLinRhsEvals(mem, &jac_rhs);
    c.rhs_evaluations += jac_rhs;
    return c;
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem* system, const IntegratorOptions& options, double t0,
                                 const double* x0)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.system = system;
  s.options = options;
  const sunindextype n = system->size();
  SUNContext raw_context = nullptr;
#if SUNDIALS_VERSION_MAJOR >= 7
  s.Check(SUNContext_Create(SUN_COMM_NULL, &raw_context), "SUNContext_Create");
#else
  s.Check(SUNContext_Create(nullptr, &raw_context), "SUNContext_Create");
#endif
  s.context.reset(raw_context);
  s.state.reset(N_VNew_Serial(n, s.context.get()));
  NINATUNE_CHECK(s.state != nullptr, "N_VNew_Serial failed");
  std::copy(x0, x0 + n, N_VGetArrayPointer(s.state.get()));
  s.memory.reset(CVodeCreate(CV_BDF, s.context.get()));
  NINATUNE_CHECK(s.memory != nullptr, "CVodeCreate failed");
  void* mem = s.memory.get();
  s.Check(CVodeSetErrHandlerFn(mem, &Impl::ErrorHandler, &s), "CVodeSetErrHandlerFn");
  s.Check(CVodeInit(mem, &Impl::Rhs, t0, s.state.get()), "CVodeInit");
  s.Check(CVodeSetUserData(mem, &s), "CVodeSetUserData");
  std::vector<double> scales(n, 1.0);
  if (system->AbsoluteToleranceScales(scales.data())) {
    VectorPtr tolerances(N_VNew_Serial(n, s.context.get()));
    NINATUNE_CHECK(tolerances != nullptr, "N_VNew_Serial failed");
    double* a = N_VGetArrayPointer(tolerances.get());
    for (sunindextype i = 0; i < n; ++i) a[i] = options.absolute_tolerance * scales[i];
    // CVODE keeps its own copy of the vector (and keeps it over CVodeReInit).
    s.Check(CVodeSVtolerances(mem, options.relative_tolerance, tolerances.get()), "CVodeSVtolerances");
  } else {
    s.Check(CVodeSStolerances(mem, options.relative_tolerance, options.absolute_tolerance),
            "CVodeSStolerances");
  }
  s.Check(CVodeSetNonlinConvCoef(mem, options.nonlinear_convergence_coefficient),
          "CVodeSetNonlinConvCoef");
  s.Check(CVodeSetMaxNumSteps(mem, std::max(1L, options.max_steps)), "CVodeSetMaxNumSteps");
  s.Check(CVodeSetMaxOrd(mem, std::clamp(options.max_order, 1, 5)), "CVodeSetMaxOrd");
  if (options.max_step_growth > 1.0) {
    s.Check(CVodeSetEtaMax(mem, options.max_step_growth), "CVodeSetEtaMax");
    // With the growth capped, a stiff candidate can need more than CVODE's 7 error-test
    // failures in one step to get through a fast transient (seed-5 LHS point 8: 7 failures at
    // h = 1.3e-7 s ended the run as solver_failed; with 20 it finishes, as it did before).
    s.Check(CVodeSetMaxErrTestFails(mem, 20), "CVodeSetMaxErrTestFails");
  }
  s.matrix.reset(SUNDenseMatrix(n, n, s.context.get()));
  s.solver.reset(SUNLinSol_Dense(s.state.get(), s.matrix.get(), s.context.get()));
  NINATUNE_CHECK(s.matrix != nullptr && s.solver != nullptr, "dense linear solver setup failed");
  s.Check(CVodeSetLinearSolver(mem, s.solver.get(), s.matrix.get()), "CVodeSetLinearSolver");
  if (options.analytic_jacobian && system->HasJacobian()) {
    s.Check(CVodeSetJacFn(mem, &Impl::Jac), "CVodeSetJacFn");
  }
  if (options.record_steps) {
    s.local_errors.reset(N_VNew_Serial(n, s.context.get()));
    s.weights.reset(N_VNew_Serial(n, s.context.get()));
    NINATUNE_CHECK(s.local_errors != nullptr && s.weights != nullptr, "N_VNew_Serial failed");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

IntegratorStatus CvodeIntegrator::AdvanceTo(double t_out, double t_stop, double* x) {
  Impl& s = *impl_;
  void* mem = s.memory.get();
  s.Check(CVodeSetStopTime(mem, std::max(t_stop, t_out)), "CVodeSetStopTime");
  // options.max_steps bounds the whole run; CVODE's own limit is per call.
  const long remaining = s.options.max_steps - counters().steps;
  if (remaining <= 0) {
    s.message = fmt::format("more than {} integrator steps", s.options.max_steps);
    return IntegratorStatus::kTooMuchWork;
  }
  s.Check(CVodeSetMaxNumSteps(mem, remaining), "CVodeSetMaxNumSteps");
  sunrealtype t_reached = 0.0;
  const int flag = s.options.record_steps ? s.StepToLogged(t_out, &t_reached)
                                          : CVode(mem, t_out, s.state.get(), &t_reached, CV_NORMAL);
  const double* y = N_VGetArrayPointer(s.state.get());
  std::copy(y, y + s.system->size(), x);
  if (flag >= 0) return IntegratorStatus::kOk;
  if (s.message.empty()) s.message = FlagName(flag);
  s.message = fmt::format("at t = {:.6g} s: {}", t_reached, s.message);
  switch (flag) {
    case CV_TOO_MUCH_WORK:
      return IntegratorStatus::kTooMuchWork;
    case CV_RHSFUNC_FAIL:
    case CV_UNREC_RHSFUNC_ERR:
      return IntegratorStatus::kRhsFatal;
    case CV_FIRST_RHSFUNC_ERR:
    case CV_REPTD_RHSFUNC_ERR:
      return IntegratorStatus::kRhsFailed;
    default:
      return IntegratorStatus::kSolverFailed;
  }
}

void CvodeIntegrator::Restart(double t, const double* x) {
  Impl& s = *impl_;
  const SolverCounters c = s.Current();
  s.accumulated.steps += c.steps;
  s.accumulated.rhs_evaluations += c.rhs_evaluations;
  s.accumulated.jacobian_evaluations += c.jacobian_evaluations;
  s.accumulated.linear_setups += c.linear_setups;
  s.accumulated.error_test_failures += c.error_test_failures;
  s.accumulated.nonlinear_failures += c.nonlinear_failures;
  ++s.accumulated.restarts;
  std::copy(x, x + s.system->size(), N_VGetArrayPointer(s.state.get()));
  s.Check(CVodeReInit(s.memory.get(), t, s.state.get()), "CVodeReInit");
}

SolverCounters CvodeIntegrator::counters() const {
  SolverCounters c = impl_->Current();
  const SolverCounters& a = impl_->accumulated;
  c.steps += a.steps;
  c.rhs_evaluations += a.rhs_evaluations;
  c.jacobian_evaluations += a.jacobian_evaluations;
  c.linear_setups += a.linear_setups;
  c.error_test_failures += a.error_test_failures;
  c.nonlinear_failures += a.nonlinear_failures;
  c.restarts = a.restarts;
  return c;
}

std::string CvodeIntegrator::last_message() const { return impl_->message; }

std::vector<StepRecord> CvodeIntegrator::TakeStepLog() { return std::move(impl_->step_log); }

std::unique_ptr<Integrator> MakeIntegrator(OdeSystem* system, const IntegratorOptions& options,
                                           double t0, const double* x0) {
  if (options.kind == IntegratorKind::kRk4) {
    return std::make_unique<Rk4Integrator>(system, options.rk4_step, t0, x0);
  }
  return std::make_unique<CvodeIntegrator>(system, options, t0, x0);
}

}  // namespace ninatune::simulation
