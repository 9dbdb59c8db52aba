#include "rinscal/ui/gimbal/gimbal_scene.h"

#include <cmath>
#include <cstdio>

namespace rinscal::ui {

Matrix4 make_matrix4(const Mat3& R, const Vec3& p) {
  Matrix4 m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[4 * r + c] = R(r, c);
    m[4 * r + 3] = p[r];
  }
  m[15] = 1.0;
  return m;
}

Mat3 rotation_of(const Matrix4& m) {
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = m[4 * r + c];
  return R;
}

Vec3 translation_of(const Matrix4& m) { return Vec3(m[3], m[7], m[11]); }

GimbalPose gimbal_pose(double outer_deg, double inner_deg, const Mat3& C_n_b, const Vec3& l_I_m) {
  GimbalPose pose;
  const Mat3 C_b_O = dcm_b_I_deg(outer_deg, 0.0);  // outer ring frame: Rx(outer)
  pose.C_n_I = C_n_b * dcm_b_I_deg(outer_deg, inner_deg);
  pose.imu_centre_n = pose.C_n_I * l_I_m;
  pose.base = make_matrix4(C_n_b);
  pose.outer_ring = make_matrix4(C_n_b * C_b_O);
  pose.inner_ring = make_matrix4(pose.C_n_I);
  pose.imu = make_matrix4(pose.C_n_I, pose.imu_centre_n);
  pose.letters = attitude_letters(pose.C_n_I);
  return pose;
}

int step_at_time(const RotationPath& path, double t_s) {
  int step = -1;
  for (int i = 0; i < static_cast<int>(path.steps.size()); ++i)
    if (path.steps[i].start_s <= t_s) step = i;
  return step;
}

double time_after_step(const RotationPath& path, int step) {
  if (step < 0 || step >= static_cast<int>(path.steps.size())) return 0.0;
  return path.steps[step].start_s + step_duration_s(path.steps[step]);
}

std::string gimbal_overlay_text(double t_s, double outer_deg, double inner_deg, const std::string& letters) {
  // Angles shown modulo 360 in (-180, 180], as an encoder would.
  auto wrap = [](double a) {
    double w = std::fmod(a, 360.0);
    if (w > 180.0) w -= 360.0;
    if (w <= -180.0) w += 360.0;
    return std::abs(w) < 5e-4 ? 0.0 : w;
  };
  char buf[160];
  std::snprintf(buf, sizeof buf, "t = %.1f s   outer %+.1f deg   inner %+.1f deg\nIMU x y z -> %s", t_s,
                wrap(outer_deg), wrap(inner_deg), letters.c_str());
  return buf;
}

}  // namespace rinscal::ui

namespace rinscal::ui {
Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) m[4 * r + c] += a[4 * r + k] * b[4 * k + c];
  return m;
}
}  // namespace rinscal::ui
