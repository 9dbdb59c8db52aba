#include <gtest/gtest.h>

#include <cmath>

#include "rinscal/gimbal/gimbal.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/earth.h"
#include "rinscal/nav/imu.h"

using namespace rinscal;

TEST(Units, RoundTripsAndDefinitions) {
  EXPECT_DOUBLE_EQ(units::to_deg_per_h(units::deg_per_h(0.01)), 0.01);
  EXPECT_DOUBLE_EQ(units::ug(1e6), units::kG0);  // 1e6 ug is one standard g
  EXPECT_DOUBLE_EQ(units::arcsec(3600.0), units::deg(1.0));
  EXPECT_DOUBLE_EQ(units::arcmin(60.0), units::deg(1.0));
  EXPECT_DOUBLE_EQ(units::ppm(1.0), 1e-6);
  EXPECT_DOUBLE_EQ(units::mm(1.0), 1e-3);
  // ug/g^2: Ka2 g^2 for 10 ug/g^2 at 1 g is 10 ug.
  EXPECT_NEAR(units::ug_per_g2(10.0) * units::kG0 * units::kG0, units::ug(10.0), 1e-18);
  // 1 deg/sqrt(h) is 1 deg of angle after one hour of white rate noise.
  EXPECT_NEAR(units::deg_per_sqrt_h(1.0) * std::sqrt(3600.0), units::deg(1.0), 1e-15);
}

TEST(Earth, Wgs84RadiiAndNormalGravityMatchPublishedValues) {
  // NIMA TR8350.2: R_M at the equator a(1-e^2) = 6335439.327 m, R_N = a;
  // at the pole both are a^2/b = 6399593.626 m. Normal gravity 9.7803253359
  // at the equator, 9.8321849378 at the poles (Table 3.4). Tolerances are the
  // published digits.
  EXPECT_NEAR(meridian_radius(0.0), 6335439.327, 1e-3);
  EXPECT_NEAR(prime_vertical_radius(0.0), wgs84::kA, 1e-9);
  EXPECT_NEAR(meridian_radius(units::deg(90)), 6399593.626, 1e-3);
  EXPECT_NEAR(prime_vertical_radius(units::deg(90)), 6399593.626, 1e-3);
  EXPECT_NEAR(normal_gravity(0.0, 0.0), 9.7803253359, 1e-10);
  EXPECT_NEAR(normal_gravity(units::deg(90), 0.0), 9.8321849378, 1e-9);
  // Free-air gradient about -3.086e-6 /s^2 near the surface.
  EXPECT_NEAR((normal_gravity(units::deg(45), 100.0) - normal_gravity(units::deg(45), 0.0)) / 100.0,
              -3.086e-6, 5e-9);
  // Earth rate: horizontal component north, vertical up in the north.
  const Vec3 w = earth_rate_n(units::deg(39.7));
  EXPECT_NEAR(w.norm(), wgs84::kOmegaIe, 1e-18);
  EXPECT_DOUBLE_EQ(w.x(), 0.0);
  EXPECT_GT(w.z(), 0.0);
}

TEST(Earth, ALatitudeNearItsAnchorHasTheSineAndCosineToRounding) {
  // Within kNearRad the sum formulas with the series meet std::sin and
  // std::cos to a few units in the last place (2e-16, the two roundings of
  // the anchor's and the sum's); beyond it they are std::sin and std::cos.
  for (double lat : {-89.9, -39.7, 0.0, 1e-7, 39.7, 60.0, 89.9}) {
    const Latitude anchor(units::deg(lat));
    for (double d : {-1e-5, -3.3e-6, -1e-9, 0.0, 2e-12, 7.1e-7, 1e-5, 1.0001e-5, 0.3}) {
      const Latitude near(anchor.rad + d, anchor), direct(anchor.rad + d);
      EXPECT_NEAR(near.sin, direct.sin, 4e-16) << lat << " " << d;
      EXPECT_NEAR(near.cos, direct.cos, 4e-16) << lat << " " << d;
      if (std::abs(d) > Latitude::kNearRad) {
        EXPECT_EQ(near.sin, direct.sin);
        EXPECT_EQ(near.cos, direct.cos);
      }
    }
  }
}

TEST(Earth, EcefGeodeticRoundTrip) {
  for (double lat : {-89.0, -45.0, 0.0, 39.7, 60.0, 89.0})
    for (double h : {-100.0, 0.0, 50.0, 9000.0}) {
      const Site s{units::deg(lat), units::deg(116.3), h};
      const Site r = site_from_ecef(ecef_from_site(s));
      // 1e-11 rad is 0.06 mm on the ground; 1e-6 m in height.
      EXPECT_NEAR(r.latitude_rad, s.latitude_rad, 1e-11) << lat << " " << h;
      EXPECT_NEAR(r.longitude_rad, s.longitude_rad, 1e-12);
      EXPECT_NEAR(r.height_m, s.height_m, 1e-6);
    }
}

TEST(Earth, TransportRateOfAnEastwardVelocity) {
  // Moving east at v: the n frame turns about north at v/(R_N+h), about up at v tan(L)/(R_N+h).
  const double L = units::deg(30), h = 100.0, v = 10.0;
  const Vec3 w = transport_rate_n(Vec3(v, 0, 0), L, h);
  EXPECT_DOUBLE_EQ(w.x(), 0.0);
  EXPECT_DOUBLE_EQ(w.y(), v / (prime_vertical_radius(L) + h));
  EXPECT_DOUBLE_EQ(w.z(), v * std::tan(L) / (prime_vertical_radius(L) + h));
}

TEST(Gimbal, RateAndAccelerationAreTheDerivativesOfTheAttitude) {
  // Both axes turning at once (overlapping motion is allowed by the kinematics
  // even where paths forbid it) exercises the cross terms.
  RotationPath p;
  p.end_s = 20;
  p.steps = {{1.0, GimbalAxis::Outer, 200.0, 30.0, 25.0}, {1.5, GimbalAxis::Inner, -150.0, 25.0, 40.0}};
  const GimbalTrajectory g(p);
  const double h = 1e-5;
  for (double t : {1.2, 2.0, 3.3, 5.0, 7.4, 8.1}) {
    const GimbalMotion m = g.at(t);
    // dC_b_I/dt = C_b_I [w_I_bI x]: central difference, error O(h^2 |w|^3) ~ 1e-10.
    const Mat3 dC = (g.at(t + h).C_b_I - g.at(t - h).C_b_I) / (2 * h);
    EXPECT_NEAR((dC - m.C_b_I * skew(m.w_I_bI)).norm(), 0.0, 1e-8) << t;
    const Vec3 dw = (g.at(t + h).w_I_bI - g.at(t - h).w_I_bI) / (2 * h);
    EXPECT_NEAR((dw - m.dw_I_bI).norm(), 0.0, 1e-6) << t;
  }
  // At the end each axis stands at its commanded angle.
  EXPECT_DOUBLE_EQ(g.axis_at(GimbalAxis::Outer, 19.0).angle_rad, units::deg(200.0));
  EXPECT_DOUBLE_EQ(g.axis_at(GimbalAxis::Inner, 19.0).angle_rad, units::deg(-150.0));
  EXPECT_DOUBLE_EQ(g.axis_at(GimbalAxis::Inner, 19.0).rate_rad_s, 0.0);
}

TEST(Gimbal, TrapezoidReachesTheCruiseRate) {
  RotationPath p;
  p.end_s = 30;
  p.steps = {{0.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}};
  const GimbalTrajectory g(p);
  EXPECT_NEAR(g.axis_at(GimbalAxis::Outer, 0.5).rate_rad_s, units::deg(10.0), 1e-15);
  EXPECT_NEAR(g.axis_at(GimbalAxis::Outer, 3.0).rate_rad_s, units::deg(20.0), 1e-15);
  EXPECT_NEAR(g.axis_at(GimbalAxis::Outer, 3.0).accel_rad_s2, 0.0, 1e-15);
  // Ramp-up covers 10 deg, cruise 20 deg/s: at 3 s, 10 + 2 * 20 = 50 deg.
  EXPECT_NEAR(g.axis_at(GimbalAxis::Outer, 3.0).angle_rad, units::deg(50.0), 1e-14);
}

TEST(Compensation, InvertsTheErrorModel) {
  ImuErrors e;
  e.gyro_scale = Vec3(80e-6, -60e-6, 40e-6);
  e.gyro_misalignment = Vec3(3e-3, -2e-3, 4e-3);
  e.gyro_bias = Vec3(1e-7, -2e-7, 3e-7);
  e.accel_scale = Vec3(-50e-6, 90e-6, 30e-6);
  e.accel_misalignment << 2e-3, -3e-3, 1e-3, 4e-3, -2e-3, 3e-3;
  e.accel_bias = Vec3(4e-3, -8e-3, 7e-3);
  e.accel_quadratic = Vec3(units::ug_per_g2(-5), units::ug_per_g2(20), units::ug_per_g2(30));
  e.inner_lever_arm = Vec3(0.005, -0.003, 0.008);
  const Vec3 w(0.2, -0.3, 0.1), f(1.0, -2.0, 9.5);
  const double dt = 1e-3;
  Vec3 dth, dv;
  Compensation(e).apply(measured_rate(e, w) * dt, measured_force(e, f, w) * dt, dt, dth, dv);
  // Constant rate and force over the interval: the inverse is exact up to the
  // fixed-point remainder of the quadratic term: after two steps
  // Ka2 f^2 (2 Ka2 |f|)^2, 1e-12 m/s^2 here (1e-7 ug, against accelerometer
  // bias sigmas of about 1 ug).
  EXPECT_NEAR((dth / dt - w).norm(), 0.0, 1e-15);
  EXPECT_NEAR((dv / dt - f).norm(), 0.0, 2e-12);
}

TEST(ImuErrors, StateVectorOrderFollowsDesign) {
  ImuErrors e;
  e.gyro_misalignment = Vec3(1, 2, 3);             // yx, zx, zy
  e.accel_misalignment << 11, 12, 13, 14, 15, 16;  // xy, xz, yx, yz, zx, zy
  const CalibVector x = e.to_vector();
  // docs/design.md §4: 9-14 sgx mg_yx mg_zx sgy mg_zy sgz; 18-26 column-major accel matrix.
  EXPECT_EQ(x[1], 1);
  EXPECT_EQ(x[2], 2);
  EXPECT_EQ(x[4], 3);
  EXPECT_EQ(x[10], 13);  // ma_yx
  EXPECT_EQ(x[11], 15);  // ma_zx
  EXPECT_EQ(x[12], 11);  // ma_xy
  EXPECT_EQ(x[14], 16);  // ma_zy
  EXPECT_EQ(x[15], 12);  // ma_xz
  EXPECT_EQ(x[16], 14);  // ma_yz
  EXPECT_EQ(ImuErrors::from_vector(x), e);
  EXPECT_STREQ(calib_param_names()[16], "accel.misalignment.yz");
}
