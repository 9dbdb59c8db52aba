#pragma once
// Observability of the 39-state model along a rotation path, from the path
// alone (paper Section 3.3, Table 3): a piecewise-constant-system SVD and a
// noise-only covariance study.

#include <memory>
#include <utility>
#include <vector>

#include "rinscal/calibration/calibration_filter.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/gimbal/path.h"

namespace rinscal {

struct ObservabilitySettings {
  FilterSettings filter = default_filter_settings();
  Mat3 C_n_b = Mat3::Identity();  // base attitude
  double initial_outer_rad = 0.0, initial_inner_rad = 0.0;
  double static_step_s = 1.0;  // piecewise-constant steps in dwells
  double moving_step_s = 0.1;  // and while the gimbal turns
  // A direction is unobservable when the path tells less about it than this
  // fraction of what the prior knew (singular value of the scaled SVD).
  double unobservable_below = 1.0;
  // The temperature rise over the path (degC, a steady ramp): above 0 the
  // bias-temperature coefficients (states 40-45) are studied too; 0 leaves
  // them out of the unobservable directions and the lists below (their
  // sigma ratio is then 1).
  double temperature_span_c = 0.0;
};

struct ObservabilityResult {
  // SVD (PWCS): for each state, the singular value of the direction that
  // state dominates, with states scaled by their prior sigma and
  // measurements by their noise: about sqrt(information / prior information),
  // so 1 means the path tells as much as the prior, 100 a hundred times more.
  StateVector degree;
  // Covariance study: posterior / prior sigma after the path (1: nothing learnt).
  StateVector sigma_ratio;
  // Posterior correlation coefficients of the covariance study.
  StateMatrix correlation;
  // Unobservable directions: the states with a component above 0.2 in each
  // (state index, component of the unit direction in scaled states).
  std::vector<std::vector<std::pair<int, double>>> unobservable;
  // Pairs of calibration states the path leaves unseparated: posterior
  // |correlation| above 0.99 while neither is individually determined
  // (both sigma ratios above 0.1). State indices, i < j.
  std::vector<std::pair<int, int>> coupled;
  // Calibration states the path does not excite: sigma ratio above 0.5.
  std::vector<int> not_excited;
  // The bias-temperature coefficients were studied (a temperature rise was
  // given); otherwise their entries above mean nothing.
  bool temperature_studied = false;
  // What a backtracking calibration of a session on the path (from home) with
  // these filter settings will report as its 1-sigma: predict_calibration_sigma.
  ImuErrors predicted_sigma;
};

ObservabilityResult analyse_observability(const RotationPath& path, const Site& site,
                                          const ObservabilitySettings& settings = {});

// The 1-sigma a calibration of a session on `path` will report
// (CalibrationResult::sigma: the covariance after the first complete pass,
// the reverse pass for backtracking), predicted from the path alone: the
// calibrator's own covariance equations (propagate_covariance,
// update_covariance) along the error-free motion, at its filter and
// measurement rates, from its prior and the alignment sigmas of the dwell it
// aligns on, with calibration.filter's noise (no identification: the data do
// not exist yet) and the lever arm of calibration.initial_estimate.
struct SigmaPredictionSettings {
  CalibrationSettings calibration;
  Mat3 C_n_b = Mat3::Identity();  // base attitude
  // In a dwell nothing moves, so F is constant and the covariance is
  // propagated in steps of this length with the measurements over a step
  // lumped into one of noise R / n (n measurements). 0.1 s (the measurement
  // interval) is the calibrator's cadence; the designer scores with coarser
  // steps (a test bounds what that changes). While the gimbal turns the
  // prediction always steps at the filter rate, as the calibrator does.
  double dwell_step_s = 0.1;
};
ImuErrors predict_calibration_sigma(const RotationPath& path, const Site& site,
                                    const SigmaPredictionSettings& settings = {});

// The same prediction for many paths of one site and settings. The
// calibrator's covariance recursion over a stretch of the path, from any
// covariance, is a map P -> A (I + P G)^-1 P A^T + W (G: the information the
// stretch's measurements add, W: the noise it adds, A: its transition), and
// two stretches' maps compose into one of the same form. A dwell's steps are
// all alike, so its map comes from repeated squaring; a rotation's map
// depends only on the gimbal's angles where it starts and on the rotation.
// The predictor keeps the maps it built: paths that share dwells and
// rotations (a designer's candidates) are scored from a few map
// applications each.
class SigmaPredictor {
 public:
  SigmaPredictor(const Site& site, const SigmaPredictionSettings& settings);
  ~SigmaPredictor();
  SigmaPredictor(const SigmaPredictor&) = delete;
  SigmaPredictor& operator=(const SigmaPredictor&) = delete;

  // Safe to call from several threads. A map is built from the first path
  // that needs it, and other paths' stretches of the same key differ from it
  // by rounding only; for results that do not depend on which thread came
  // first, prepare() the paths on one thread before scoring them on many.
  ImuErrors predict(const RotationPath& path) const;
  // Builds, in the order given, the maps the paths need that are not kept
  // yet. What each path needs is found on `threads` threads; the maps are
  // built on this one.
  void prepare(const std::vector<RotationPath>& paths, int threads = 1) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rinscal
