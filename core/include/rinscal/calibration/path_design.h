#pragma once
// The path designer: searches the rotation paths a gimbal can
// run for the one whose calibration meets the acceptance limits' 1-sigma
// best, in a given session length or in as short a session as possible.
// Candidates are scored by the calibrator's own predicted covariance
// (SigmaPredictor, observability.h: one for the whole search, which keeps
// the maps of the dwells and rotations its candidates share), no sample
// simulation.
//
// A path here is a plan: a dwell, then rotations of one axis by +-90 or
// +-180 degrees each followed by a dwell, every dwell at least the minimum.
// The search is a randomized local search (hill climbing from a few
// starts; moves: change, insert, delete or swap a rotation, shift dwell
// time), deterministic for a seed whatever the number of threads: the
// random numbers and the maps are made on one thread, only the scoring is
// parallel.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/noise_identification.h"
#include "rinscal/calibration/observability.h"

namespace rinscal {

struct DesignConstraints {
  GimbalLimits gimbal = default_gimbal_limits();
  // The rotation profile, within the gimbal's limits (0: the limit).
  // Table 2's 20 deg/s and 20 deg/s^2 by default, the profile the calibrator
  // is validated at: at the gimbal's 60 deg/s and 200 deg/s^2 the Monte Carlo
  // of a designed path shows gyro-bias errors of 2.8 times their sigma after
  // the first pass even from a perfect compensation (1.3 at 20 deg/s): an
  // effect of fast rotation the filter does not model, so its sigma, and the
  // prediction, would be optimistic (docs/accuracy.md, "Path design").
  double rate_deg_s = 20.0;
  double accel_deg_s2 = 20.0;
  // Every dwell, the first and the last included: long enough that the
  // calibration's noise identification takes it (kMinDwellS after its 1 s of
  // settling at each end, and half a second for its 0.1-s windows' edges).
  // Of a path of 10-s dwells it takes only the one or two longer ones, whose
  // undithered pulse pattern shows several times the gyros' white noise and
  // made the consistency check reject honest calibrations (docs/accuracy.md,
  // "Path design").
  double min_dwell_s = kMinDwellS + 2.5;
  double dwell_grid_s = 5.0;  // dwells are the minimum plus multiples of this
  int max_rotations = 40;     // in one path
  std::vector<double> angles_deg = {90.0, -90.0, 180.0, -180.0};  // per rotation, either axis
  // The session length; empty: as short as possible (the shortest multiple
  // of duration_step_s up to longest_s whose best path meets the limits).
  std::optional<double> duration_s;
  double longest_s = 1800.0;
  double duration_step_s = 10.0;
};

// One rotation of a plan.
struct PlannedRotation {
  GimbalAxis axis = GimbalAxis::Outer;
  double angle_deg = 90.0;
  bool operator==(const PlannedRotation& o) const { return axis == o.axis && angle_deg == o.angle_deg; }
};
// dwells_s has one more entry than rotations: before the first, after each.
struct PathPlan {
  std::vector<PlannedRotation> rotations;
  std::vector<double> dwells_s;
};
// The plan as a path with the constraints' rate profile.
RotationPath plan_path(const PathPlan& plan, const DesignConstraints& constraints, const std::string& name);
// The shortest session that holds any plan (a rotation of the shortest angle between two minimum dwells).
double shortest_plan_s(const DesignConstraints& constraints);

// The score: the largest predicted 1-sigma over its limit (max_sigma of
// limits.limit_for) among the parameters that have one; 1 or less meets
// every limit. Infinite when the limits set no max_sigma.
double worst_sigma_ratio(const AcceptanceLimits& limits, const ImuErrors& sigma);

struct DesignSettings {
  DesignConstraints constraints;
  // What the calibration will be: scheme, noise, priors, rates (the
  // prediction's dwell step is that of the result; the search uses
  // search_dwell_step_s).
  SigmaPredictionSettings prediction;
  AcceptanceLimits limits = default_limits();
  std::uint64_t seed = 1;
  int starts = 3;       // hill climbs per session length
  int iterations = 80;  // per climb
  int candidates = 16;  // mutations scored per iteration
  // Scoring in the search lumps dwells into steps this long (up to 27 %
  // optimistic at 1 s against the calibrator's cadence with the default
  // measurement noise, tests: the velocity random walk over a second is not
  // small against it; 0.1 s is the calibrator's own cadence); the result
  // is scored at the prediction's own step. The search's predictor keeps a
  // whole dwell's map (SigmaPredictor), so the calibrator's cadence costs
  // the search no more than a coarser step, and its scores are the result's.
  double search_dwell_step_s = 0.1;
  int threads = 0;  // 0: one per core
};

struct DesignProgress {
  double fraction = 0.0;    // of the whole search, 0..1
  double duration_s = 0.0;  // session length being searched
  double best_ratio = 0.0;  // best worst_sigma_ratio so far at that length
};

struct PathDesign {
  bool ok = false;  // a path was designed (it may still miss the limits: meets_limits)
  bool cancelled = false;
  std::string error;  // when not ok: why (e.g. a duration too short for any plan)
  RotationPath path;
  PathPlan plan;
  ImuErrors sigma;  // predicted, what the calibrator will report
  double worst_ratio = 0.0;
  bool meets_limits = false;
  long evaluations = 0;  // candidates scored
};

PathDesign design_path(const Site& site, const DesignSettings& settings,
                       const std::function<void(const DesignProgress&)>& progress = {},
                       const std::atomic<bool>* stop = nullptr);

}  // namespace rinscal
