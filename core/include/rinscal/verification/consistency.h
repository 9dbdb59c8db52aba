#pragma once
// Whether a verification navigated as well as its calibration claims
// (docs/design.md §5.11): the measured radial error of the rotation centre
// against the band that the prediction with the calibration's own
// uncertainty gives (FreeNavigation given the parameters' covariance):
// k times its RMS radial error at each time of the series.

#include <string>

#include "rinscal/verification/free_navigation.h"

namespace rinscal {

enum class VerificationConsistency { Consistent, NotConsistent, CannotJudge };

// The band's confidence, k of k sigma. A 2-D Gaussian error passes k times
// its RMS radial error with probability exp(-k^2 / 2) at most (one axis
// dominating: 2.7e-3 for k = 3; equal axes: exp(-k^2) = 1.2e-4).
inline constexpr double kConsistencySigma = 3.0;

struct ConsistencyVerdict {
  VerificationConsistency state = VerificationConsistency::CannotJudge;
  double sigma = kConsistencySigma;  // k
  // The largest ratio of the radial error to the predicted RMS radial
  // error over the series, and the log time where it was reached.
  double largest_ratio = 0.0;
  double at_s = 0.0;
  std::string reason;
};

// CannotJudge when the navigation had no parameters' covariance (parameters without sigma).
ConsistencyVerdict evaluate_consistency(const VerificationResult& compensated,
                                        double sigma = kConsistencySigma);

// "consistent", "not consistent", "cannot judge": as rinscal-verify/1 writes them.
const char* consistency_name(VerificationConsistency c);

}  // namespace rinscal
