#include "rinscal/verification/consistency.h"

#include <cstdio>

namespace rinscal {

ConsistencyVerdict evaluate_consistency(const VerificationResult& r, double sigma) {
  ConsistencyVerdict v;
  v.sigma = sigma;
  if (!r.summary.with_calibration) {
    v.reason = "the parameters have no sigma";
    return v;
  }
  const VerificationPoint* worst = nullptr;
  for (const VerificationPoint& p : r.series) {
    if (!(p.predicted_radial_rms_with_calibration_m > 0.0)) continue;
    const double q = p.radial_error_m / p.predicted_radial_rms_with_calibration_m;
    if (!worst || q > v.largest_ratio) {
      v.largest_ratio = q;
      worst = &p;
    }
  }
  if (!worst) {
    v.reason = "no predicted radial error to judge against";
    return v;
  }
  v.at_s = worst->t_s;
  v.state =
      v.largest_ratio <= sigma ? VerificationConsistency::Consistent : VerificationConsistency::NotConsistent;
  // Millimetres where the navigation has barely started, metres later.
  const int decimals = worst->predicted_radial_rms_with_calibration_m < 1.0 ? 3 : 1;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "radial error %s the %.3g-sigma band of the prediction with the calibration's uncertainty "
                "(largest %.2f sigma: %.*f m against an RMS of %.*f m at t = %.0f s)",
                v.state == VerificationConsistency::Consistent ? "within" : "outside", sigma, v.largest_ratio,
                decimals, worst->radial_error_m, decimals, worst->predicted_radial_rms_with_calibration_m,
                worst->t_s);
  v.reason = buf;
  return v;
}

const char* consistency_name(VerificationConsistency c) {
  switch (c) {
    case VerificationConsistency::Consistent:
      return "consistent";
    case VerificationConsistency::NotConsistent:
      return "not consistent";
    case VerificationConsistency::CannotJudge:
      break;
  }
  return "cannot judge";
}

}  // namespace rinscal
