#include "rinscal/math/rotation.h"

#include "rinscal/math/units.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace rinscal {

Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Mat3 rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return m;
}

Mat3 rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return m;
}

Mat3 rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 m;
  m << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

Mat3 dcm_from_rotvec(const Vec3& phi) { return quat_from_rotvec(phi).toRotationMatrix(); }

Vec3 rotvec_from_dcm(const Mat3& C) { return rotvec_from_quat(Quat(C)); }

Quat quat_from_rotvec(const Vec3& phi) {
  const double a2 = phi.squaredNorm();
  // Below 0.01 rad (every navigation update's turn) the series to a^8: its
  // first term left out is below 1e-25, so it is sin and cos to rounding,
  // without their cost, and full precision where sin(a/2)/a cancels.
  if (a2 < 1e-4) {
    const double c = 1.0 - a2 / 8.0 * (1.0 - a2 / 48.0 * (1.0 - a2 / 120.0 * (1.0 - a2 / 224.0)));
    const double k = 0.5 * (1.0 - a2 / 24.0 * (1.0 - a2 / 80.0 * (1.0 - a2 / 168.0 * (1.0 - a2 / 288.0))));
    return Quat(c, k * phi.x(), k * phi.y(), k * phi.z()).normalized();
  }
  const double a = std::sqrt(a2);
  const double k = std::sin(0.5 * a) / a;
  return Quat(std::cos(0.5 * a), k * phi.x(), k * phi.y(), k * phi.z());
}

Vec3 rotvec_from_quat(const Quat& q_in) {
  Quat q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  const double a = 2.0 * std::atan2(s, q.w());
  return (a / s) * q.vec();
}

Mat3 dcm_n_b_from_hpr(double heading, double pitch, double roll) {
  return rot_z(-heading) * rot_x(pitch) * rot_y(roll);
}

Vec3 hpr_from_dcm_n_b(const Mat3& C) {
  // From C = Rz(-h) Rx(p) Ry(r): C(2,1) = sin p, C(0,1) = sin h cos p,
  // C(1,1) = cos h cos p, C(2,0) = -cos p sin r, C(2,2) = cos p cos r.
  const double pitch = std::asin(std::clamp(C(2, 1), -1.0, 1.0));
  double heading = std::atan2(C(0, 1), C(1, 1));
  if (heading < 0.0) heading += 2.0 * units::kPi;
  const double roll = std::atan2(-C(2, 0), C(2, 2));
  return Vec3(heading, pitch, roll);
}

Mat3 orthonormalized(const Mat3& C) {
  Eigen::JacobiSVD<Mat3> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

}  // namespace rinscal
