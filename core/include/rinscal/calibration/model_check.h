#pragma once
// The model check (docs/design.md §5.13): whether the data show an effect
// that a run's error model leaves out. The same data are calibrated a second
// time with the model extended by what the run left out (the accelerometer
// delay, the biases' drift), and the two results compared:
// - the delay: the extended model's estimate against the run's fixed value,
//   in the extended sigma (a Wald test);
// - the drift: each bias of the extended model (at the end of the session)
//   against the run's constant one, in the sigma of their difference,
//   sqrt(sigma_ext^2 - sigma_run^2): under a matching model the run is the
//   efficient estimate, so the difference is uncorrelated with it (a
//   Hausman test).
// A unit that matches the run's model reads about N(0, 1) on each figure.

#include <array>
#include <cmath>
#include <string>

#include "rinscal/calibration/calibration_filter.h"

namespace rinscal {

// The bounds: the delay's |z|, and the drift's chi^2 over the six biases
// (its 0.1 % quantile at 6 degrees of freedom). Measured on clean sessions
// (docs/accuracy.md, "Model check"), both figures come out smaller than
// N(0, 1) would give (the reported sigmas are those of the first pass).
inline constexpr double kMaxDelayZ = 4.0;
inline constexpr double kMaxDriftChi2 = 22.46;
// The check's drift, as a share of the default strengths: a slow drift is
// found with the most power by a weak random walk (0.1 against 0.3 and 0.02,
// rinscal-bench model), and a weak walk costs the clean estimates nothing.
inline constexpr double kCheckDriftScale = 0.1;

struct ModelCheck {
  bool made = false;  // false: the run's model already has everything the check adds
  bool passed = true;
  std::string reason;  // failed: the check, its figure and its bound, for the user
  bool delay_tested = false;
  double delay_s = 0.0, delay_z = 0.0;  // the extended model's delay and its z
  bool drift_tested = false;
  // Per bias (gyro x, y, z, accelerometer x, y, z): extended minus run, SI, and its z.
  std::array<double, 6> drift_difference{}, drift_z{};
  double drift_chi2 = 0.0;  // the sum of the six z^2
  int drift_worst = -1;     // the bias of the largest |z|, 0-5
  // The drift left to the data was found: the result is the calibration
  // with the biases drifting at the default strengths (Calibrator::run).
  bool drift_found = false;
  bool delay_failed() const { return delay_tested && std::abs(delay_z) > kMaxDelayZ; }
  bool drift_failed() const { return drift_tested && drift_chi2 > kMaxDriftChi2; }
};

// Bias k (0-5: gyro x, y, z, accelerometer x, y, z) in state order (calib_param_names()).
int bias_parameter(int k);

// The settings of the check's calibration: fs with the delay estimated and
// the biases drifting (at kCheckDriftScale of the default strengths where fs
// gives none).
FilterSettings extended_model(const FilterSettings& fs);

// The check of a run (estimate, reported sigma) whose filter ran with `fs`,
// against the calibration with extended_model(fs) of the same data.
ModelCheck check_model(const FilterSettings& fs, const ImuErrors& estimate, const ImuErrors& sigma,
                       const ImuErrors& extended_estimate, const ImuErrors& extended_sigma);

// One line for the user: what was tested, the figures and the bounds, e.g.
// "passed: bias drift chi2 0.8 (bound 22.5), accelerometer delay 0.6 sigma
// (bound 4)"; "FAILED: " and the reason; "not made" and why.
std::string model_check_summary(const ModelCheck& c);

}  // namespace rinscal
