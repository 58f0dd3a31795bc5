#include "identification/equation_error.h"

#include <Eigen/Dense>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "src/core/check.h"

namespace ninatune::identification {
namespace {

constexpr int kStiffness = 3;   // k_s in ParameterNames(kRig)
constexpr int kLoadOffset = 9;  // q_load_offset

struct Rows {
  std::vector<std::vector<double>> regressors;  // one row per equation, full parameter width
  std::vector<double> rhs;
  std::vector<int> block;
};

// `sensor_rows`: kUse when every log has tau_load. `offset`: the load encoder's zero offset
// when it is fixed (folded into the deflection, column 9 zero); NaN: estimated, as the
// constant spring torque k_s q_load_offset (column 9).
void BuildRig(const PreprocessedLog& log, const KnownConstants& c, TorqueSensorRows sensor_rows,
              double offset, Rows* rows) {
  const double eta = c.gear_ratio;
  const bool estimate_offset = std::isnan(offset);
  const double folded = estimate_offset ? 0.0 : offset;
  const double one = estimate_offset ? 1.0 : 0.0;
  const auto& q = log.at("q_load");
  const auto& qd = log.at("q_load_dot");
  const auto& qdd = log.at("q_load_ddot");
  const auto& m = log.at("q_motor");
  const auto& md = log.at("q_motor_dot");
  const auto& mdd = log.at("q_motor_ddot");
  const auto& tau = log.at("tau_motor");
  const auto& coulomb = log.at("q_motor_coulomb");  // the filtered tanh(qm_dot / v_c)
  // Chebyshev decimation: sin(q_load) decimated as a column (preprocessing.h).
  const auto sin_it = log.signals.find("q_load_sin");
  const std::vector<double>* sin_q = sin_it == log.signals.end() ? nullptr : &sin_it->second;
  for (std::size_t i = 0; i < log.size(); ++i) {
    // The true deflection is the measured one plus the offset (measured q_load = q_load +
    // q_load_offset); the gravity term keeps the measured angle (the offset is mrad).
    const double delta = m[i] / eta - q[i] + folded;
    const double delta_dot = md[i] / eta - qd[i];
    const double gravity = sin_q != nullptr ? (*sin_q)[i] : std::sin(q[i]);
    rows->regressors.push_back({-qdd[i], -qd[i], -gravity, delta, delta_dot, 0, 0, 0, 0, one, -1});
    rows->rhs.push_back(0.0);
    rows->block.push_back(0);
    rows->regressors.push_back({0, 0, 0, delta / eta, delta_dot / eta, mdd[i], md[i],
                                coulomb[i], 0, one / eta, 0});
    rows->rhs.push_back(tau[i]);
    rows->block.push_back(1);
    if (sensor_rows == TorqueSensorRows::kUse) {
      rows->regressors.push_back({0, 0, 0, delta, delta_dot, 0, 0, 0, 1, one, 0});
      rows->rhs.push_back(log.at("tau_load")[i]);
      rows->block.push_back(2);
    }
  }
}

void BuildRigidAxis(const PreprocessedLog& log, Rows* rows) {
  const auto& qd = log.at("q_dot");
  const auto& qdd = log.at("q_ddot");
  const auto& tau = log.at("tau");
  // Chebyshev decimation: sign(q_dot) decimated as a column (preprocessing.h).
  const auto sign_it = log.signals.find("q_dot_sign");
  const auto constant_it = log.signals.find("constant");
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double one = constant_it != log.signals.end() ? constant_it->second[i] : 1.0;
    const double sign = sign_it != log.signals.end() ? sign_it->second[i]
                                                     : (qd[i] > 0.0 ? 1.0 : (qd[i] < 0.0 ? -1.0 : 0.0));
    rows->regressors.push_back({qdd[i], qd[i], sign, one});
    rows->rhs.push_back(tau[i]);
    rows->block.push_back(0);
  }
}

// What each parameter's regressor column is, for the "column is zero" message.
std::string RegressorName(ModelKind kind, int j) {
  static const char* const kRig[] = {
      "-q_load_ddot", "-q_load_dot", "-sin(q_load)", "the spring deflection q_motor/eta - q_load",
      "the deflection rate", "q_motor_ddot", "q_motor_dot", "tanh(q_motor_dot / v_c)",
      "the constant of the torque-sensor rows",
      "the constant spring torque k_s q_load_offset (1 in the link and sensor rows, 1/eta in "
      "the motor rows)",
      "the constant link torque (-1 in the link rows)"};
  static const char* const kRigid[] = {"q_ddot", "q_dot", "sign(q_dot)", "the constant 1"};
  return kind == ModelKind::kRig ? kRig[j] : kRigid[j];
}

constexpr int kNumBlocks = 3;  // equation blocks: link (force), motor, sensor

// The rows of every log; a fixed q_load_offset is folded into the deflection, an estimated one
// is column 9 (BuildRig).
Rows BuildRows(const std::vector<PreprocessedLog>& logs, ModelKind kind,
               const KnownConstants& constants, TorqueSensorRows sensor_rows,
               const std::map<std::string, double>& fixed) {
  Rows rows;
  const auto fixed_offset = fixed.find("q_load_offset");
  const double offset = fixed_offset == fixed.end() ? std::nan("") : fixed_offset->second;
  for (const PreprocessedLog& log : logs) {
    if (kind == ModelKind::kRig) {
      BuildRig(log, constants, sensor_rows, offset, &rows);
    } else {
      BuildRigidAxis(log, &rows);
    }
  }
  return rows;
}

// The fixed parameters' values and `estimated` flags into `result` (the rig's sensor offset
// is not in a regression without sensor rows); returns the indices of the free ones.
std::vector<int> FreeParameters(ModelKind kind, TorqueSensorRows sensor_rows,
                                const std::map<std::string, double>& fixed,
                                EquationErrorResult* result) {
  const int p = static_cast<int>(result->names.size());
  result->values.assign(p, 0.0);
  result->sigma.assign(p, 0.0);
  result->estimated.assign(p, true);
  std::vector<int> free;
  for (int j = 0; j < p; ++j) {
    const auto it = fixed.find(result->names[j]);
    if (it != fixed.end()) {
      result->values[j] = it->second;
      result->estimated[j] = false;
    } else if (kind == ModelKind::kRig && j == 8 && sensor_rows == TorqueSensorRows::kIgnore) {
      result->estimated[j] = false;  // the sensor offset is not in the regression
    } else {
      free.push_back(j);
    }
  }
  return free;
}

struct WeightedSystem {
  Eigen::MatrixXd a;  // the free columns, rows times their block's weight
  Eigen::VectorXd b;  // the right-hand side less the fixed parameters' terms, weighted
};

WeightedSystem Assemble(const Rows& rows, const std::vector<int>& free,
                        const std::vector<double>& weight, const EquationErrorResult& result) {
  const int m = static_cast<int>(rows.rhs.size());
  const int nf = static_cast<int>(free.size());
  const int p = static_cast<int>(result.names.size());
  WeightedSystem s{Eigen::MatrixXd(m, nf), Eigen::VectorXd(m)};
  for (int i = 0; i < m; ++i) {
    const double w = weight[rows.block[i]];
    double r = rows.rhs[i];
    for (int j = 0; j < p; ++j) {
      if (!result.estimated[j]) r -= rows.regressors[i][j] * result.values[j];
    }
    s.b[i] = w * r;
    for (int k = 0; k < nf; ++k) s.a(i, k) = w * rows.regressors[i][free[k]];
  }
  return s;
}

// The directions the data do not see: a zero regressor column (one parameter each), and each
// eigenvector of the scaled Gram matrix whose eigenvalue is below kEquationErrorRankTolerance
// of the largest (the parameters with a component of at least 0.1).
std::vector<RankDeficiency> Deficiencies(const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eig,
                                         const std::vector<bool>& zero_column,
                                         const std::vector<int>& free, ModelKind kind,
                                         const std::vector<std::string>& names) {
  const int nf = static_cast<int>(free.size());
  std::vector<RankDeficiency> deficiencies;
  for (int k = 0; k < nf; ++k) {
    if (zero_column[k]) {
      deficiencies.push_back({{names[free[k]]},
                              fmt::format("its equation-error regressor ({}) is zero throughout",
                                          RegressorName(kind, free[k]))});
    }
  }
  const double largest = eig.eigenvalues().maxCoeff();
  for (int k = 0; k < nf; ++k) {
    if (eig.eigenvalues()[k] > kEquationErrorRankTolerance * largest) continue;
    const Eigen::VectorXd v = eig.eigenvectors().col(k);
    RankDeficiency d;
    std::vector<std::pair<double, std::string>> terms;
    bool only_zero_columns = true;
    for (int i = 0; i < nf; ++i) {
      if (std::abs(v[i]) < 0.1) continue;
      d.parameters.push_back(names[free[i]]);
      terms.emplace_back(v[i], names[free[i]]);
      only_zero_columns = only_zero_columns && zero_column[i];
    }
    const std::string combination = FormatCombination(terms);
    if (only_zero_columns) continue;  // reported above, one parameter at a time
    d.reason = d.parameters.size() == 1
                   ? fmt::format(
                         "its equation-error regressor is (nearly) a combination of "
                         "the others (eigenvalue {:.2g} of the largest)",
                         eig.eigenvalues()[k] / largest)
                   : fmt::format(
                         "their equation-error regressors are collinear (the scaled "
                         "combination {} is not seen)",
                         combination);
    deficiencies.push_back(std::move(d));
  }
  return deficiencies;
}

// Every block's residual RMS in its own units (the weight undone) into result->block_rms, and
// the next pass's weights, 1 / RMS.
void UpdateBlockWeights(const Rows& rows, const Eigen::VectorXd& residual, ModelKind kind,
                        std::vector<double>* weight, EquationErrorResult* result) {
  std::vector<double> sum(kNumBlocks, 0.0);
  std::vector<int> count(kNumBlocks, 0);
  for (std::size_t i = 0; i < rows.rhs.size(); ++i) {
    const int row = static_cast<int>(i);
    sum[rows.block[i]] += std::pow(residual[row] / (*weight)[rows.block[i]], 2);
    ++count[rows.block[i]];
  }
  const char* block_names[] = {"link", "motor", "sensor"};
  if (kind == ModelKind::kRigidAxis) block_names[0] = "force";
  result->block_rms.clear();
  for (int k = 0; k < kNumBlocks; ++k) {
    if (count[k] == 0) continue;
    const double rms = std::sqrt(sum[k] / count[k]);
    result->block_rms[block_names[k]] = rms;
    if (rms > 0.0) (*weight)[k] = 1.0 / rms;
  }
}

struct PassResult {
  Eigen::VectorXd theta;  // the free parameters
  Eigen::MatrixXd cov;    // their covariance, s^2 (A^T A)^-1
};

// One weighted least-squares pass over the free columns: the condition number and the rank
// deficiencies into `result`, then the block weights for the next pass.
PassResult SolvePass(const Rows& rows, const std::vector<int>& free, ModelKind kind,
                     std::vector<double>* weight, EquationErrorResult* result) {
  const int m = static_cast<int>(rows.rhs.size());
  const int nf = static_cast<int>(free.size());
  const WeightedSystem system = Assemble(rows, free, *weight, *result);
  const Eigen::MatrixXd& a = system.a;
  const Eigen::VectorXd& b = system.b;
  Eigen::VectorXd scale = a.colwise().norm().transpose();
  std::vector<bool> zero_column(nf);
  for (int k = 0; k < nf; ++k) {
    zero_column[k] = !(scale[k] > 0.0);
    scale[k] = zero_column[k] ? 1.0 : scale[k];
  }
  const Eigen::MatrixXd as = a * scale.cwiseInverse().asDiagonal();
  // Least squares through the (column-scaled) normal equations: the SVD of as is
  // V diag(s) from the eigen-decomposition of as^T as (s = sqrt(eigenvalues)); with unit
  // columns the squared condition number stays far from double precision, and the tall
  // matrix is touched once (a JacobiSVD of 180000 x 9 took 0.4 s).
  const Eigen::MatrixXd gram = as.transpose() * as;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  Eigen::VectorXd s = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().reverse();
  const Eigen::MatrixXd v_sorted = eig.eigenvectors().rowwise().reverse();
  result->condition_number = s[nf - 1] > 0.0 ? s[0] / s[nf - 1] : INFINITY;
  result->rank_deficiencies = Deficiencies(eig, zero_column, free, kind, result->names);
  const Eigen::VectorXd atb = as.transpose() * b;
  Eigen::VectorXd theta_scaled = Eigen::VectorXd::Zero(nf);
  for (int k = 0; k < nf; ++k) {
    if (s[k] > 1e-12 * s[0])
      theta_scaled += v_sorted.col(k) * (v_sorted.col(k).dot(atb) / (s[k] * s[k]));
  }
  PassResult pass;
  pass.theta = theta_scaled.cwiseQuotient(scale);
  const Eigen::VectorXd residual = b - a * pass.theta;
  UpdateBlockWeights(rows, residual, kind, weight, result);
  const double s2 = residual.squaredNorm() / (m - nf);
  Eigen::VectorXd inv_s2(nf);
  for (int k = 0; k < nf; ++k) inv_s2[k] = s[k] > 1e-12 * s[0] ? 1.0 / (s[k] * s[k]) : 0.0;
  const Eigen::MatrixXd& v = v_sorted;
  pass.cov = s2 * scale.cwiseInverse().asDiagonal() * v * inv_s2.asDiagonal() * v.transpose() *
             scale.cwiseInverse().asDiagonal();
  return pass;
}

EquationErrorResult SolveEquationError(const std::vector<PreprocessedLog>& logs, ModelKind kind,
                                       const KnownConstants& constants,
                                       TorqueSensorRows sensor_rows,
                                       const std::map<std::string, double>& fixed) {
  EquationErrorResult result;
  result.names = ParameterNames(kind);
  bool sensor = kind == ModelKind::kRig && sensor_rows == TorqueSensorRows::kUse;
  for (const PreprocessedLog& log : logs) sensor = sensor && log.signals.count("tau_load") > 0;
  result.used_torque_sensor = sensor;
  const TorqueSensorRows used = sensor ? TorqueSensorRows::kUse : TorqueSensorRows::kIgnore;

  const Rows rows = BuildRows(logs, kind, constants, used, fixed);
  const std::vector<int> free = FreeParameters(kind, used, fixed, &result);
  const int m = static_cast<int>(rows.rhs.size());
  const int nf = static_cast<int>(free.size());
  result.num_equations = static_cast<std::size_t>(m);
  NINATUNE_CHECK(m > nf, "FitEquationError: fewer equations than parameters");

  // Nothing free (every parameter fixed, or only the sensor offset free and no sensor rows):
  // the fixed values are the result; a pass over no columns would index an empty spectrum.
  if (nf == 0) return result;
  std::vector<double> weight(kNumBlocks, 1.0);
  if (kind == ModelKind::kRig) weight[1] = constants.gear_ratio;  // motor rows in shaft units
  PassResult pass;
  for (int k = 0; k < 2; ++k) pass = SolvePass(rows, free, kind, &weight, &result);
  for (int k = 0; k < nf; ++k) {
    result.values[free[k]] = pass.theta[k];
    result.sigma[free[k]] = std::sqrt(std::max(pass.cov(k, k), 0.0));
  }
  if (kind == ModelKind::kRig && result.estimated[kLoadOffset]) {
    // Column 9 is k_s q_load_offset: the offset is that over k_s (its sigma with k_s taken
    // as known; no physical k_s, no offset).
    const double k_s = result.values[kStiffness];
    const bool physical = k_s > 0.0;
    result.values[kLoadOffset] = physical ? result.values[kLoadOffset] / k_s : std::nan("");
    result.sigma[kLoadOffset] = physical ? result.sigma[kLoadOffset] / k_s : std::nan("");
  }
  for (const RankDeficiency& d : result.rank_deficiencies) {
    for (const std::string& name : d.parameters) {
      const auto it = std::find(result.names.begin(), result.names.end(), name);
      result.sigma[it - result.names.begin()] = std::nan("");
    }
  }
  return result;
}

}  // namespace

EquationErrorResult FitEquationError(const std::vector<PreprocessedLog>& logs, ModelKind kind,
                                     const KnownConstants& constants, TorqueSensorRows sensor_rows,
                                     const std::map<std::string, double>& fixed, GravitySign gravity) {
  // Sign constraints by an active set: the most negative (in sigmas) of the parameters that
  // may be 0 but not negative is held at 0 and the rest re-solved, until none is negative.
  std::map<std::string, double> held = fixed;
  std::vector<std::string> at_bound;
  EquationErrorResult result;
  for (;;) {
    result = SolveEquationError(logs, kind, constants, sensor_rows, held);
    int worst = -1;
    double worst_score = 0.0;
    for (std::size_t j = 0; j < result.names.size(); ++j) {
      if (!result.estimated[j] || RequiredSign(kind, gravity, result.names[j]) != ParameterSign::kNonNegative) {
        continue;
      }
      if (!(result.values[j] < 0.0)) continue;
      const double score = result.sigma[j] > 0.0 && std::isfinite(result.sigma[j])
                               ? result.values[j] / result.sigma[j]
                               : -INFINITY;
      if (worst < 0 || score < worst_score) worst = static_cast<int>(j), worst_score = score;
    }
    if (worst < 0) break;
    held[result.names[worst]] = 0.0;
    at_bound.push_back(result.names[worst]);
  }
  result.at_bound = at_bound;
  for (const std::string& name : at_bound) {
    const auto it = std::find(result.names.begin(), result.names.end(), name);
    result.estimated[static_cast<std::size_t>(it - result.names.begin())] = true;
  }
  for (std::size_t j = 0; j < result.names.size(); ++j) {
    if (result.estimated[j] && RequiredSign(kind, gravity, result.names[j]) == ParameterSign::kPositive &&
        !(result.values[j] > 0.0)) {
      result.not_positive.push_back(result.names[j]);
    }
  }
  return result;
}

// The equation error's values as the final estimates (95 % intervals of +-1.96 sigma; a
// parameter held at 0 is at_zero, without an interval).
std::vector<ParameterEstimate> EquationErrorEstimates(const EquationErrorResult& ee) {
  std::vector<ParameterEstimate> estimates;
  for (std::size_t j = 0; j < ee.names.size(); ++j) {
    ParameterEstimate e;
    e.name = ee.names[j];
    e.value = ee.values[j];
    e.fixed = !ee.estimated[j];
    e.sigma = ee.sigma[j];
    e.lower95 = e.value - 1.96 * e.sigma;
    e.upper95 = e.value + 1.96 * e.sigma;
    e.identifiable = std::isfinite(e.sigma);
    if (!e.identifiable) e.lower95 = -INFINITY, e.upper95 = INFINITY;
    if (std::find(ee.at_bound.begin(), ee.at_bound.end(), e.name) != ee.at_bound.end()) {
      e.fixed = false;
      e.at_zero = true;
      e.identifiable = false;
      e.sigma = std::nan("");
      e.lower95 = 0.0;
      e.upper95 = INFINITY;
    }
    estimates.push_back(e);
  }
  return estimates;
}

}  // namespace ninatune::identification
