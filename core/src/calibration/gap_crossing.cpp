#include "rinscal/calibration/gap_crossing.h"

#include <cmath>

#include "rinscal/gimbal/path.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/sample_gap.h"

namespace rinscal {

double gap_before_s(const SampleStore& s, std::size_t k, double dt) {
  if (k == 0) return 0.0;
  const double step = s[k].t_s - s[k - 1].t_s;
  return is_gap(step, dt) ? step - dt : 0.0;
}

namespace {

// The missing samples, interpolated between the gap's neighbours, in the
// order the filter's direction meets them.
bool interpolate(CalibrationFilter& filter, const ImuSample& before, const ImuSample& after, double gap,
                 double dt) {
  const auto missing = static_cast<int>(std::lround(gap / dt));
  for (int m = 1; m <= missing; ++m) {
    const int j = filter.direction() == TimeDirection::Forward ? m : missing + 1 - m;
    const double w = static_cast<double>(j) / (missing + 1);
    if (!filter.process_interpolated((1 - w) * before.dtheta_rad + w * after.dtheta_rad,
                                     (1 - w) * before.dv_m_s + w * after.dv_m_s, dt))
      return false;
  }
  return true;
}

}  // namespace

GapCrossing cross_gap(CalibrationFilter& filter, const SampleStore& s, std::size_t after, double dt) {
  const double gap = gap_before_s(s, after, dt);
  const ImuSample a = s[after - 1], b = s[after];
  if (gap <= kInterpolatedGapS)
    return interpolate(filter, a, b, gap, dt) ? GapCrossing::Interpolated : GapCrossing::Diverged;
  const bool encoders = a.has_gimbal() && b.has_gimbal();
  const Vec3 dtheta =
      encoders
          ? rotvec_from_dcm(dcm_b_I(a.outer_rad, a.inner_rad).transpose() * dcm_b_I(b.outer_rad, b.inner_rad))
          : Vec3::Zero();
  const bool turned = dtheta.norm() > 0.0;
  filter.bridge_gap(dtheta, gap, turned ? units::arcsec(20.0) : 0.0, turned ? 0.1 : 0.0, turned ? 0.1 : 0.0);
  return encoders ? GapCrossing::Encoders : GapCrossing::AssumingRest;
}

}  // namespace rinscal
