// Preprocessing for the equation-error fit and the shooting starts (DESIGN.md section 6.2).
//
//   low-pass   Butterworth of even order n as n/2 cascaded biquads (bilinear transform with
//              pre-warping), run forward then backward (zero phase, magnitude squared:
//              the effective order is 2n and the -3 dB point moves to about 0.9 f_c for n=4);
//              the ends are padded by odd reflection over 6 f_s / f_c samples;
//   cut-off    from the spec, or from the data: 2 x the frequency below which 95 % of the
//              energy of the motor-position increments lies (Goertzel bins up to f_s / 4),
//              clamped to [0.01 f_s, 0.1 f_s] (encoder quantisation is white, so a higher
//              cut-off lets acceleration noise bias the inertias of the equation error);
//              rig: raised to 2 x the joint mode seen in the deflection's spectrum (at most
//              0.2 f_s), so the filter passes the spring (the KUKA logs: 4 ms samples, a
//              2.5 Hz clamp far below their ~17 Hz mode);
//   derivative central differences on the filtered signal, one-sided at the ends;
//   parallel   every channel (torques too) goes through the same zero-phase filter, so the
//              linear equations stay consistent (IDIM-LS "parallel filtering"); so does the
//              rig's nonlinear Coulomb column: `q_motor_coulomb` = lowpass(tanh(q_motor_dot /
//              v_c)) of the filtered velocity, not tanh of the filtered velocity. The
//              filtered torque is the filtered friction, and tanh of a filtered velocity
//              switches sharply where the filtered friction turns smoothly: on the 2 kg rig
//              (tau_c_motor 0.012 N m) that mismatch biased the delay search's torque delay by
//              +0.28 ms (reports/identification_defects/README.md);
//   decimation keep every d-th sample after filtering (`decimation_filter: none`, the
//              default), or (`chebyshev`) MATLAB's decimate(x, d), as the IDIM-LS benchmarks'
//              scripts do it (EMPS, Janot et al. 2019): every signal (the low-passed angles,
//              their differences, the torques) goes through an 8th-order Chebyshev type I
//              low-pass (0.05 dB ripple, edge 0.8 of the decimated Nyquist frequency), run
//              forward and backward (ends padded by odd reflection over 24 samples, each pass
//              started at steady state, as MATLAB's filtfilt), and samples nbeg, nbeg + d, ...
//              are kept, nbeg chosen so that the last sample is one of them (MATLAB's
//              choice). The nonlinear regressor columns are decimated as columns, not
//              recomputed from decimated signals: `q_dot_sign` = decimate(sign(q_dot)) and
//              `constant` = decimate(1) (rigid axis: the offset's column; the filter's DC gain
//              is 10^(-0.05/20) per pass, so it is 0.9886, as in the benchmark's script), and
//              `q_load_sin` = decimate(sin(q_load)) (rig); the rig's q_motor_coulomb is
//              decimated like the torques, its constants stay 1.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "identification/experiment_log.h"

namespace ninatune::identification {

// Zero-phase Butterworth low-pass of `x` sampled every `sample_time` s.
std::vector<double> ZeroPhaseLowPass(const std::vector<double>& x, double sample_time,
                                     double cutoff_hz, int order);

// MATLAB's decimate(x, d) (see the file comment); d = 1 returns x.
std::vector<double> ChebyshevDecimate(const std::vector<double>& x, int decimation);

// Central differences (one-sided at both ends).
std::vector<double> CentralDifference(const std::vector<double>& x, double sample_time);

// 2 x the 95 % energy frequency of the increments of `x`, clamped (see the file comment).
double CutoffFromData(const std::vector<double>& x, double sample_time);

// The frequency of the clear peak (4 x the median, above 1 Hz) of the increment spectrum of
// the spring deflection q_motor/eta - q_load: the joint mode; 0 when there is no clear peak.
double JointModeFromData(const std::vector<double>& deflection, double sample_time);

struct PreprocessedLog {
  std::string source;
  double sample_time = 0.0;  // s, after decimation
  double cutoff_hz = 0.0;
  bool cutoff_from_data = false;
  double joint_mode_hz = 0.0;  // from the data (rig, cut-off from the data), 0: none seen
  int order = 4;
  int decimation = 1;
  // Filtered signals and their derivatives: for every position signal s: s, s_dot, s_ddot;
  // torques: filtered values. Rig: q_load*, q_motor*, tau_motor, tau_load (if logged),
  // q_motor_coulomb (the filtered tanh(q_motor_dot / v_c), see the file comment);
  // rigid axis: q*, tau.
  std::map<std::string, std::vector<double>> signals;
  // Noise level of every raw channel: RMS of (raw - filtered), before decimation.
  std::map<std::string, double> noise_rms;
  std::size_t size() const { return signals.begin()->second.size(); }
  const std::vector<double>& at(const std::string& s) const { return signals.at(s); }
};

// Preprocess drops this many samples at each end of a log (one-sided second differences):
// the undecimated filtered log's sample i is the log's sample i + kPreprocessingEdge.
inline constexpr std::size_t kPreprocessingEdge = 2;

// `constants`: the rig's gear ratio (for the deflection, whose joint mode the automatic
// cut-off passes) and Coulomb velocity (for the q_motor_coulomb column).
PreprocessedLog Preprocess(const ExperimentLog& log, ModelKind kind, const PreprocessingSpec& spec,
                           const KnownConstants& constants = {});

}  // namespace ninatune::identification
