#include <gtest/gtest.h>

#include <random>

#include "rinscal/math/rotation.h"
#include "rinscal/math/units.h"

using namespace rinscal;

namespace {
// Round trips are exact up to a few ulps of the entries (<= 1e-15 each);
// 1e-13 leaves room for the trigonometric functions without hiding a wrong formula.
constexpr double kTight = 1e-13;

Vec3 random_rotvec(std::mt19937_64& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 axis(u(rng), u(rng), u(rng));
  axis.normalize();
  return axis * max_angle * std::abs(u(rng));
}
}  // namespace

TEST(Rotation, ElementaryRotationsTurnAxesAsDesigned) {
  // docs/design.md §3: columns are the rotated axes, Rx(90) takes y to z.
  EXPECT_TRUE((rot_x(units::deg(90)) * Vec3::UnitY()).isApprox(Vec3::UnitZ(), kTight));
  EXPECT_TRUE((rot_y(units::deg(90)) * Vec3::UnitZ()).isApprox(Vec3::UnitX(), kTight));
  EXPECT_TRUE((rot_z(units::deg(90)) * Vec3::UnitX()).isApprox(Vec3::UnitY(), kTight));
}

TEST(Rotation, SkewIsTheCrossProduct) {
  const Vec3 a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  EXPECT_TRUE((skew(a) * b).isApprox(a.cross(b), kTight));
}

TEST(Rotation, RotvecDcmQuaternionRoundTrips) {
  std::mt19937_64 rng(42);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 phi = random_rotvec(rng, 3.1);
    const Mat3 C = dcm_from_rotvec(phi);
    EXPECT_NEAR((C.transpose() * C - Mat3::Identity()).norm(), 0.0, kTight);
    EXPECT_NEAR((rotvec_from_dcm(C) - phi).norm(), 0.0, 1e-12);
    EXPECT_NEAR((rotvec_from_quat(quat_from_rotvec(phi)) - phi).norm(), 0.0, kTight);
    // Rotation about its own axis leaves the axis alone.
    EXPECT_NEAR((C * phi - phi).norm(), 0.0, kTight);
  }
}

TEST(Rotation, SmallAngleSeriesIsAccurate) {
  // Below 1e-4 rad the series branch is used; compare with the closed form
  // C = I + sin(a)/a (phi x) + (1-cos a)/a^2 (phi x)^2 evaluated in long double.
  const Vec3 phi(3e-5, -2e-5, 5e-6);
  const long double a = phi.norm();
  const Mat3 K = skew(phi);
  const Mat3 ref =
      Mat3::Identity() + double(std::sin(a) / a) * K + double((1 - std::cos(a)) / (a * a)) * K * K;
  EXPECT_NEAR((dcm_from_rotvec(phi) - ref).norm(), 0.0, 1e-16);
  EXPECT_NEAR((rotvec_from_dcm(ref) - phi).norm(), 0.0, 1e-16);
}

TEST(Rotation, HeadingPitchRollRoundTripAndMeaning) {
  // Heading 90 deg: the base's forward (y) axis points east.
  EXPECT_TRUE((dcm_n_b_from_hpr(units::deg(90), 0, 0) * Vec3::UnitY()).isApprox(Vec3::UnitX(), kTight));
  // Pitch up: forward axis gains an up component.
  EXPECT_GT((dcm_n_b_from_hpr(0, units::deg(10), 0) * Vec3::UnitY()).z(), 0.17);
  // Roll: right (x) axis goes down.
  EXPECT_LT((dcm_n_b_from_hpr(0, 0, units::deg(10)) * Vec3::UnitX()).z(), -0.17);
  const Vec3 hpr(units::deg(237), units::deg(-12), units::deg(33));
  EXPECT_NEAR((hpr_from_dcm_n_b(dcm_n_b_from_hpr(hpr.x(), hpr.y(), hpr.z())) - hpr).norm(), 0.0, kTight);
}

TEST(Rotation, OrthonormalizedRemovesSmallDistortion) {
  Mat3 C = dcm_from_rotvec(Vec3(0.2, -0.4, 0.9));
  const Mat3 distorted = C + 1e-6 * Mat3::Ones();
  const Mat3 fixed = orthonormalized(distorted);
  EXPECT_NEAR((fixed.transpose() * fixed - Mat3::Identity()).norm(), 0.0, kTight);
  EXPECT_NEAR((fixed - C).norm(), 0.0, 3e-6);
}
