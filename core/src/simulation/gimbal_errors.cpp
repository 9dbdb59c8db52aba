#include "rinscal/simulation/gimbal_errors.h"

#include <cmath>

namespace rinscal {

GimbalMotion gimbal_motion(const GimbalTrajectory& nominal, const GimbalErrors& errors, double t) {
  GimbalMotion m = nominal.at(t);
  const double gamma = errors.inner_non_orthogonality_rad;
  if (gamma == 0.0) return m;
  m.C_b_I = rot_x(m.outer.angle_rad) * rot_y(gamma) * rot_z(m.inner.angle_rad);
  // w_b_bI = outer' e_x + inner' (the inner axis in b); in I the outer axis is
  // C_I_b e_x = Rz(-inner) Ry(-gamma) e_x = Rz(-inner) (cos gamma, 0, sin gamma),
  // the inner axis e_z. gimbal.h's rate and acceleration are the case gamma = 0.
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  const double ci = std::cos(m.inner.angle_rad), si = std::sin(m.inner.angle_rad);
  const Vec3 outer_axis_I(cg * ci, -cg * si, sg);
  const Vec3 d_outer_axis_I = m.inner.rate_rad_s * Vec3(-cg * si, -cg * ci, 0.0);
  m.w_I_bI = m.outer.rate_rad_s * outer_axis_I + Vec3(0.0, 0.0, m.inner.rate_rad_s);
  m.dw_I_bI = m.outer.accel_rad_s2 * outer_axis_I + m.outer.rate_rad_s * d_outer_axis_I +
              Vec3(0.0, 0.0, m.inner.accel_rad_s2);
  return m;
}

EncoderAngles encoder_angles(const GimbalTrajectory& nominal, const GimbalErrors& errors, double t) {
  const double logged_t = t - errors.encoder_delay_s;
  return {(1.0 + errors.outer_encoder_scale) * nominal.axis_at(GimbalAxis::Outer, logged_t).angle_rad,
          (1.0 + errors.inner_encoder_scale) * nominal.axis_at(GimbalAxis::Inner, logged_t).angle_rad};
}

}  // namespace rinscal
