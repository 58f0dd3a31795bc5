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


// ---------------------------------------------------------------------------------------------
// Compiled kernels (IntegratorOptions::cvode_kernels == kCompiled).
//
// Debian 12's libsundials_cvode 6.4.1 is built without optimisation (its functions keep every
// local on the stack), so on an 18-state loop the serial N_Vector operations, the dense
// matrix operations and the dense LU spent more instructions than the right-hand side: for
// the Section 6 run 170M of the 322M instructions of the simulation (callgrind; dense solve
// 9.2k instructions for an 18x18 system, one linear sum of 18 doubles 450). The functions
// below replace those entries of the ops tables. Each performs the same floating-point
// operations in the same order as the serial/dense implementation it replaces, including
// its special cases (a linear sum with a coefficient of 1 or -1 is an add or a subtract,
// N_VScale by 1 is a copy, ...) and the fall-backs CVODE uses when fused operations are
// absent, so results are bit-identical (CvodeKernelsTest.CompiledKernelsGiveTheSameBits*). The file is compiled with
// -ffp-contract=off (src/CMakeLists.txt) so that no a * x + y becomes a fused multiply-add.
// Nothing is vectorised across a sum: every reduction adds in index order.

sunindextype Length(N_Vector v) { return NV_LENGTH_S(v); }
double* Data(N_Vector v) { return NV_DATA_S(v); }

// y <- a x + y, with a = 1 and a = -1 as an add and a subtract.
void Axpy(double a, const double* x, double* y, sunindextype n) {
  if (a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) y[i] += x[i];
  } else if (a == -1.0) {
    for (sunindextype i = 0; i < n; ++i) y[i] -= x[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) y[i] += a * x[i];
  }
}

void LinearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const sunindextype n = Length(x);
  const double* xd = Data(x);
  const double* yd = Data(y);
  double* zd = Data(z);
  if (b == 1.0 && z == y) return Axpy(a, xd, Data(y), n);
  if (a == 1.0 && z == x) return Axpy(b, yd, Data(x), n);
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const double* plus = a == 1.0 ? xd : yd;
    const double* minus = a == 1.0 ? yd : xd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = plus[i] - minus[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // z = c v + w, w the vector with coefficient 1
    const double c = a == 1.0 ? b : a;
    const double* v = a == 1.0 ? yd : xd;
    const double* w = a == 1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = (c * v[i]) + w[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // z = c v - w, w the vector with coefficient -1
    const double c = a == -1.0 ? b : a;
    const double* v = a == -1.0 ? yd : xd;
    const double* w = a == -1.0 ? xd : yd;
    for (sunindextype i = 0; i < n; ++i) zd[i] = (c * v[i]) - w[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

void Scale(double c, N_Vector x, N_Vector z) {
  const sunindextype n = Length(x);
  const double* xd = Data(x);
  double* zd = Data(z);
  if (z == x) {
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void Const(double c, N_Vector z) { std::fill(Data(z), Data(z) + Length(z), c); }

void Prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = Data(x), *yd = Data(y);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void Div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = Data(x), *yd = Data(y);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void Abs(N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}

void Inv(N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void AddConst(N_Vector x, double b, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(x); i < n; ++i) zd[i] = xd[i] + b;
}

double MaxNorm(N_Vector x) {
  const double* xd = Data(x);
  double max = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) {
    if (std::abs(xd[i]) > max) max = std::abs(xd[i]);
  }
  return max;
}

double WeightedSquareSum(N_Vector x, N_Vector w) {
  const double *xd = Data(x), *wd = Data(w);
  double sum = 0.0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) {
    const double product = xd[i] * wd[i];
    sum += product * product;
  }
  return sum;
}

double WrmsNorm(N_Vector x, N_Vector w) {
  const double mean = WeightedSquareSum(x, w) / static_cast<double>(Length(x));
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

double Min(N_Vector x) {
  const double* xd = Data(x);
  double min = xd[0];
  for (sunindextype i = 1, n = Length(x); i < n; ++i) {
    if (xd[i] < min) min = xd[i];
  }
  return min;
}

void Compare(double c, N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(x); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

sunbooleantype InvTest(N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  sunbooleantype no_zero = SUNTRUE;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) {
    if (xd[i] == 0.0) {
      no_zero = SUNFALSE;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return no_zero;
}

// Vectors cloned from this one (N_VClone copies the ops table) inherit these.
void UseCompiledKernels(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = &LinearSum;
  ops->nvscale = &Scale;
  ops->nvconst = &Const;
  ops->nvprod = &Prod;
  ops->nvdiv = &Div;
  ops->nvabs = &Abs;
  ops->nvinv = &Inv;
  ops->nvaddconst = &AddConst;
  ops->nvmaxnorm = &MaxNorm;
  ops->nvmaxnormlocal = &MaxNorm;
  ops->nvwrmsnorm = &WrmsNorm;
  ops->nvwsqrsumlocal = &WeightedSquareSum;
  ops->nvmin = &Min;
  ops->nvminlocal = &Min;
  ops->nvcompare = &Compare;
  ops->nvinvtest = &InvTest;
  ops->nvinvtestlocal = &InvTest;
}

int MatrixZero(SUNMatrix a) {
  std::fill(SM_DATA_D(a), SM_DATA_D(a) + SM_LDATA_D(a), 0.0);
  return SUNMAT_SUCCESS;
}

int MatrixCopy(SUNMatrix from, SUNMatrix to) {
  if (SM_ROWS_D(from) != SM_ROWS_D(to) || SM_COLUMNS_D(from) != SM_COLUMNS_D(to)) return SUNMAT_ILL_INPUT;
  std::copy(SM_DATA_D(from), SM_DATA_D(from) + SM_LDATA_D(from), SM_DATA_D(to));
  return SUNMAT_SUCCESS;
}

// A <- c A + I (the diagonal scaled, then 1 added: two roundings, as the library does).
int MatrixScaleAddIdentity(double c, SUNMatrix a) {
  const sunindextype rows = SM_ROWS_D(a);
  for (sunindextype j = 0; j < SM_COLUMNS_D(a); ++j) {
    double* column = SM_COLUMN_D(a, j);
    for (sunindextype i = 0; i < rows; ++i) column[i] *= c;
    if (j < rows) column[j] += 1.0;
  }
  return SUNMAT_SUCCESS;
}

void UseCompiledKernels(SUNMatrix a);

// CVODE clones the system matrix to keep the Jacobian; the clone gets the same kernels.
SUNMatrix MatrixClone(SUNMatrix a) {
  SUNMatrix b = SUNMatClone_Dense(a);
  if (b != nullptr) UseCompiledKernels(b);
  return b;
}

void UseCompiledKernels(SUNMatrix a) {
  a->ops->zero = &MatrixZero;
  a->ops->copy = &MatrixCopy;
  a->ops->scaleaddi = &MatrixScaleAddIdentity;
  a->ops->clone = &MatrixClone;
}

// LU factorisation with partial (row) pivoting in place, column-major columns `a`: the
// pivot is the first largest |a(i,k)|, rows are swapped across all columns, the column
// below the pivot is scaled by 1/pivot and each later column j updated by
// a(i,j) -= a(k,j) a(i,k) unless a(k,j) is 0. Returns 0, or k+1 at a zero pivot in step k.
sunindextype FactorLu(double** a, sunindextype m, sunindextype n, sunindextype* pivots) {
  for (sunindextype k = 0; k < n; ++k) {
    double* column_k = a[k];
    sunindextype pivot = k;
    for (sunindextype i = k + 1; i < m; ++i) {
      if (std::abs(column_k[i]) > std::abs(column_k[pivot])) pivot = i;
    }
    pivots[k] = pivot;
    if (column_k[pivot] == 0.0) return k + 1;
    if (pivot != k) {
      for (sunindextype j = 0; j < n; ++j) std::swap(a[j][pivot], a[j][k]);
    }
    const double inverse = 1.0 / column_k[k];
    for (sunindextype i = k + 1; i < m; ++i) column_k[i] *= inverse;
    for (sunindextype j = k + 1; j < n; ++j) {
      double* column_j = a[j];
      const double a_kj = column_j[k];
      if (a_kj == 0.0) continue;
      for (sunindextype i = k + 1; i < m; ++i) column_j[i] -= a_kj * column_k[i];
    }
  }
  return 0;
}

// Solves with the factors of FactorLu: the pivots applied to b in order, then L y = b
// (unit diagonal) forwards and U x = y backwards, each column's update after its division.
void SolveLu(double** a, sunindextype n, const sunindextype* pivots, double* b) {
  for (sunindextype k = 0; k < n; ++k) {
    if (pivots[k] != k) std::swap(b[k], b[pivots[k]]);
  }
  for (sunindextype k = 0; k + 1 < n; ++k) {
    const double* column_k = a[k];
    for (sunindextype i = k + 1; i < n; ++i) b[i] -= column_k[i] * b[k];
  }
  for (sunindextype k = n - 1; k > 0; --k) {
    const double* column_k = a[k];
    b[k] /= column_k[k];
    for (sunindextype i = 0; i < k; ++i) b[i] -= column_k[i] * b[k];
  }
  b[0] /= a[0][0];
}

SUNLinearSolverContent_Dense DenseContent(SUNLinearSolver s) {
  return static_cast<SUNLinearSolverContent_Dense>(s->content);
}

int LinearSetup(SUNLinearSolver s, SUNMatrix a) {
  SUNLinearSolverContent_Dense content = DenseContent(s);
  content->last_flag = FactorLu(SM_COLS_D(a), SM_ROWS_D(a), SM_COLUMNS_D(a), content->pivots);
  return content->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

int LinearSolve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, double /*tol*/) {
  SUNLinearSolverContent_Dense content = DenseContent(s);
  N_VScale(1.0, b, x);
  SolveLu(SM_COLS_D(a), SM_COLUMNS_D(a), content->pivots, Data(x));
  content->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

void UseCompiledKernels(SUNLinearSolver s) {
  s->ops->setup = &LinearSetup;
  s->ops->solve = &LinearSolve;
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
  const bool compiled = options.cvode_kernels == CvodeKernels::kCompiled;
  // Before CVodeInit: CVODE clones its work vectors from this one.
  if (compiled) UseCompiledKernels(s.state.get());
  s.memory.reset(CVodeCreate(CV_BDF, s.context.get()));
  NINATUNE_CHECK(s.memory != nullptr, "CVodeCreate failed");
  void* mem = s.memory.get();
  s.Check(CVodeSetErrHandlerFn(mem, &Impl::ErrorHandler, &s), "CVodeSetErrHandlerFn");
  s.Check(CVodeInit(mem, &Impl::Rhs, t0, s.state.get()), "CVodeInit");
  s.Check(CVodeSetUserData(mem, &s), "CVodeSetUserData");
  std::vector<double> scales(n, 1.0);
  if (system->AbsoluteToleranceScales(scales.data())) {
    VectorPtr tolerances(N_VClone(s.state.get()));
    NINATUNE_CHECK(tolerances != nullptr, "N_VClone failed");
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
  if (compiled) {
    UseCompiledKernels(s.matrix.get());
    UseCompiledKernels(s.solver.get());
  }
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
  long steps_since_restart = 0;
  s.Check(CVodeGetNumSteps(mem, &steps_since_restart), "CVodeGetNumSteps");
  const long remaining = s.options.max_steps - s.accumulated.steps - steps_since_restart;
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
