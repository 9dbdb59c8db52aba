#include "rinscal/gimbal/gimbal.h"

#include <algorithm>
#include <cmath>

#include "rinscal/math/units.h"

namespace rinscal {

GimbalTrajectory::GimbalTrajectory(const RotationPath& path, double initial_outer_rad,
                                   double initial_inner_rad) {
  outer_.push_back({-1e300, initial_outer_rad, 0.0, 0.0});
  inner_.push_back({-1e300, initial_inner_rad, 0.0, 0.0});
  for (const RotationStep& s : path.steps) {
    auto& segs = s.axis == GimbalAxis::Outer ? outer_ : inner_;
    const double angle0 = evaluate(segs, s.start_s).angle_rad;
    const double sign = s.angle_deg < 0.0 ? -1.0 : 1.0;
    const double A = units::deg(std::abs(s.angle_deg)), w = units::deg(s.rate_deg_s),
                 a = units::deg(s.accel_deg_s2);
    const double T = step_duration_s(s);
    // Trapezoid: ramp for w/a; triangle (cruise rate never reached): ramp for T/2.
    const double t_ramp = A >= w * w / a ? w / a : 0.5 * T;
    const double w_peak = a * t_ramp;
    const double t0 = s.start_s, t1 = t0 + t_ramp, t2 = t0 + T - t_ramp, t3 = t0 + T;
    const double angle1 = angle0 + sign * 0.5 * a * t_ramp * t_ramp;
    const double angle2 = angle1 + sign * w_peak * (t2 - t1);
    segs.push_back({t0, angle0, 0.0, sign * a});
    if (t2 > t1) segs.push_back({t1, angle1, sign * w_peak, 0.0});
    segs.push_back({t2, angle2, sign * w_peak, -sign * a});
    // Ends exactly at the commanded angle, free of round-off in the ramps.
    segs.push_back({t3, angle0 + sign * A, 0.0, 0.0});
    for (double t : {t0, t1, t2, t3}) breakpoints_.push_back(t);
  }
  std::sort(breakpoints_.begin(), breakpoints_.end());
  breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
}

AxisMotion GimbalTrajectory::evaluate(const std::vector<Segment>& segs, double t) {
  const auto it =
      std::upper_bound(segs.begin(), segs.end(), t, [](double x, const Segment& s) { return x < s.t0_s; });
  const Segment& s = *(it - 1);
  const double dt = t - s.t0_s;
  return {s.angle0_rad + s.rate0_rad_s * dt + 0.5 * s.accel_rad_s2 * dt * dt,
          s.rate0_rad_s + s.accel_rad_s2 * dt, s.accel_rad_s2};
}

AxisMotion GimbalTrajectory::axis_at(GimbalAxis axis, double t) const {
  return evaluate(axis == GimbalAxis::Outer ? outer_ : inner_, t);
}

GimbalMotion GimbalTrajectory::at(double t) const {
  GimbalMotion m;
  m.outer = evaluate(outer_, t);
  m.inner = evaluate(inner_, t);
  m.C_b_I = dcm_b_I(m.outer.angle_rad, m.inner.angle_rad);
  // w_b_bI = outer' e_x + Rx(outer) inner' e_z; in I: outer' Rz(-inner) e_x + inner' e_z.
  const double ci = std::cos(m.inner.angle_rad), si = std::sin(m.inner.angle_rad);
  const Vec3 ex_I(ci, -si, 0.0);
  const Vec3 dex_I = m.inner.rate_rad_s * Vec3(-si, -ci, 0.0);
  m.w_I_bI = m.outer.rate_rad_s * ex_I + Vec3(0.0, 0.0, m.inner.rate_rad_s);
  m.dw_I_bI = m.outer.accel_rad_s2 * ex_I + m.outer.rate_rad_s * dex_I + Vec3(0.0, 0.0, m.inner.accel_rad_s2);
  return m;
}

}  // namespace rinscal
