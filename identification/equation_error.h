// Equation error (IDIM-LS style, DESIGN.md section 6.3): the model equations are linear in
// the parameters once the filtered angles, velocities, accelerations and torques are known.
//
// Rig, with delta = q_motor/eta - q_load (spring deflection on the link side), theta =
// [J_load, b_load, g_load, k_s, k_d, J_motor, b_motor, tau_c_motor, tau_sensor_offset,
// q_load_offset, tau_load_bias], and c = k_s q_load_offset (the measured deflection is the
// true one less the load encoder's zero offset):
//   link    0         = -J_load q_ddot - b_load q_dot - g_load sin q - tau_load_bias
//                       + k_s delta + k_d delta_dot + c
//   motor   tau_motor = J_motor qm_ddot + b_motor qm_dot + tau_c tanh(qm_dot/v_c)
//                       + (k_s delta + k_d delta_dot + c) / eta
//   sensor  tau_load  = k_s delta + k_d delta_dot + c + tau_sensor_offset     (when logged)
// (the tanh column is the low-passed tanh of the filtered velocity, q_motor_coulomb: the
// friction goes through the torque's filter, preprocessing.h)
// c is the regression's coefficient; q_load_offset = c / k_s is reported (sigma with k_s as
// known). A fixed q_load_offset is added to delta instead.
// The link equation alone fixes only ratios; the motor (and sensor) rows fix the scale.
// Without the sensor the offset does not enter and is reported as not identified.
// Rigid axis: tau = M q_ddot + F_v q_dot + F_c sign(q_dot) + offset.
//
// Rows are weighted per equation block by 1 / (the block's residual RMS of a first,
// unweighted-by-noise pass), so blocks in different units count by their noise. Fixed
// parameters move to the right-hand side. Standard deviations are the usual
// s^2 (A^T A)^-1 with s^2 = weighted RSS / (m - p); they assume white equation errors, which
// filtered data are not, so they are optimistic (the output-error covariance is the one that
// goes into the plant file).
//
// Signs: the parameters that may be 0 but not negative are constrained (an active set holds
// the most negative at 0 and re-solves until none is negative, listed in at_bound); a
// parameter that must be positive and comes out <= 0 is listed in not_positive (no
// constraint can make a log show a positive inertia: the caller rejects the estimate).
//
// Rank: the column-scaled Gram matrix is eigen-decomposed anyway (see the .cc); directions with
// an eigenvalue below kEquationErrorRankTolerance of the largest (singular value below 1e-4 of
// the largest, the output error's threshold too) are what the data do not see. Each becomes a
// RankDeficiency: a parameter whose regressor column is zero (a log without load acceleration
// has a zero J_load column), or the parameters of a collinear combination (a rigid axis whose
// velocity never changes sign: sign(q_dot) is the constant column of the offset). The least
// squares take the minimum-norm solution on the rest; the deficient parameters' values are
// meaningless and their sigma is reported as NaN.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "identification/experiment_log.h"
#include "identification/numerical_outcome.h"
#include "identification/output_error.h"
#include "identification/preprocessing.h"

namespace ninatune::identification {

struct EquationErrorResult {
  std::vector<std::string> names;  // ParameterNames(kind)
  std::vector<double> values;
  std::vector<double> sigma;       // 0 for fixed or unidentified parameters
  std::vector<bool> estimated;     // false: fixed or not in the regression
  bool used_torque_sensor = false;
  std::size_t num_equations = 0;
  std::map<std::string, double> block_rms;  // equation block -> residual RMS (its units)
  double condition_number = 0.0;  // of the column-scaled regressor
  std::vector<RankDeficiency> rank_deficiencies;  // empty: every estimated parameter is seen
  // Parameters that may be 0 but not negative (RequiredSign kNonNegative) which the
  // unconstrained least squares put below 0: held at 0 (sigma 0) and the rest re-solved.
  std::vector<std::string> at_bound;
  // Parameters that must be positive and came out <= 0: no physical rig; the caller fails.
  std::vector<std::string> not_positive;
};

// Eigenvalue ratio (smallest / largest of the column-scaled Gram matrix) below which a
// direction counts as not seen by the data.
inline constexpr double kEquationErrorRankTolerance = 1e-8;

// Whether the rig's torque-sensor rows (tau_load) enter the regression.
enum class TorqueSensorRows {
  kUse,     // when every log has tau_load (ignored for a rigid axis)
  kIgnore,  // the motor and link rows only (the fit without the sensor, for comparison)
};

// `fixed`: parameter name -> value held fixed. `gravity`: the spec's gravity_sign (g_load >= 0
// by the active set below, or of either sign).
EquationErrorResult FitEquationError(const std::vector<PreprocessedLog>& logs, ModelKind kind,
                                     const KnownConstants& constants, TorqueSensorRows sensor_rows,
                                     const std::map<std::string, double>& fixed, GravitySign gravity);

// The equation error's values as final estimates (the method's result when it is the
// method): 95 % intervals of +-1.96 sigma; a parameter held at 0 is at_zero, without an
// interval.
std::vector<ParameterEstimate> EquationErrorEstimates(const EquationErrorResult& ee);

}  // namespace ninatune::identification
