#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "rinscal/io/document/compensation_file.h"
#include "rinscal/math/units.h"
#include "test_files.h"

using namespace rinscal;

namespace {

ImuErrors table4_like() {
  ImuErrors e;
  e.gyro_bias = Vec3(units::deg_per_h(0.03), units::deg_per_h(-0.02), units::deg_per_h(0.04));
  e.gyro_scale = Vec3(units::ppm(30), units::ppm(-45), units::ppm(90));
  e.gyro_misalignment = Vec3(units::arcmin(2), units::arcmin(-15), units::arcmin(7));
  e.accel_bias = Vec3(units::ug(400), units::ug(-650), units::ug(800));
  e.accel_scale = Vec3(units::ppm(-80), units::ppm(55), units::ppm(20));
  e.accel_misalignment << units::arcmin(3), units::arcmin(-4), units::arcmin(5), units::arcmin(-6),
      units::arcmin(12), units::arcmin(-9);
  e.accel_quadratic = Vec3(units::ug_per_g2(5), units::ug_per_g2(15), units::ug_per_g2(30));
  e.inner_lever_arm = Vec3(units::mm(3), units::mm(-5), units::mm(8));
  e.outer_lever_arm = Vec3(units::mm(50), units::mm(-20), units::mm(100));
  return e;
}

}  // namespace

TEST(CompensationFile, ReadBackCompensationRecoversTheTruth) {
  const auto dir = test::test_dir();
  const ImuErrors e = table4_like();
  save_compensation(e, (dir / "nav.comp").string());
  const Compensation c = load_compensation((dir / "nav.comp").string());
  // The matrices are written in shortest round-trip form: bit-identical.
  const Compensation direct(e);
  EXPECT_EQ(c.gyro_inverse, direct.gyro_inverse);
  EXPECT_EQ(c.accel_inverse, direct.accel_inverse);
  EXPECT_EQ(c.errors.accel_quadratic, e.accel_quadratic);
  EXPECT_EQ(c.errors.outer_lever_arm, e.outer_lever_arm);

  const double dt = 1e-3;
  const Vec3 rates[] = {Vec3(0, 0, 0), Vec3(units::deg_per_s(20), 0, 0), Vec3(0.1, -0.2, 0.35)};
  const Vec3 forces[] = {Vec3(0, 0, 9.8), Vec3(9.8, 0, 0), Vec3(-3, 5, 7.5)};
  for (const Vec3& w : rates)
    for (const Vec3& f : forces) {
      const Vec3 w_meas = measured_rate(e, w), f_meas = measured_force(e, f, w);
      Vec3 dtheta, dv;
      c.apply(w_meas * dt, f_meas * dt, dt, dtheta, dv);
      // 1e-12 relative: rounding of the matrix products and of the quadratic
      // fixed point, ~1e-15, with a wide margin (imu.h documents 1e-12).
      EXPECT_LE((dtheta - w * dt).norm(), 1e-12 * std::max(w.norm() * dt, 1e-12)) << w.transpose();
      EXPECT_LE((dv - f * dt).norm(), 1e-12 * f.norm() * dt) << f.transpose();
    }
  // Scale factors and misalignments recovered from the matrices, to rounding of the inversion.
  EXPECT_NEAR(c.errors.gyro_misalignment[1], e.gyro_misalignment[1], 1e-15);
  EXPECT_NEAR(c.errors.accel_scale[0], e.accel_scale[0], 1e-15);
}

TEST(CompensationFile, AccelerometerDelayIsWrittenWhenNotZeroAndAppliedAfterReading) {
  ImuErrors e = table4_like();
  const std::string without = compensation_to_text(e);
  EXPECT_EQ(without.find("\naccel_delay_s ="), std::string::npos);  // files as before
  EXPECT_EQ(compensation_from_text(without, "old.comp").errors.accel_delay_s, 0.0);
  e.accel_delay_s = 512e-6;
  const std::string text = compensation_to_text(e);
  EXPECT_NE(text.find("\naccel_delay_s = 0.000512\n"), std::string::npos);
  const Compensation c = compensation_from_text(text, "nav.comp"), direct(e);
  EXPECT_EQ(c.errors.accel_delay_s, e.accel_delay_s);
  // A rotation at 0.35 rad/s about x with 1 g along z: the delay adds
  // d (f x w) dt = 512e-6 * 9.8 * 0.35 * 1e-3 m/s along y, read back as written.
  const double dt = 1e-3;
  const Vec3 w(0.35, 0, 0), f(0, 0, 9.8);
  Vec3 th_file, dv_file, th_direct, dv_direct;
  c.apply(measured_rate(e, w) * dt, measured_force(e, f, w) * dt, dt, th_file, dv_file);
  direct.apply(measured_rate(e, w) * dt, measured_force(e, f, w) * dt, dt, th_direct, dv_direct);
  EXPECT_LE((dv_file - dv_direct).norm(), 1e-15 * dv_direct.norm());
  EXPECT_NEAR(dv_file.y() - f.y() * dt, 512e-6 * 9.8 * 0.35 * dt, 1e-12 * 9.8 * dt);
  const std::string bad = text.substr(0, text.find("\naccel_delay_s =") + 1) + "accel_delay_s = 1 2\n";
  try {
    compensation_from_text(bad, "nav.comp");
    ADD_FAILURE() << "two numbers for the delay accepted";
  } catch (const CompensationError& err) {
    EXPECT_NE(std::string(err.what()).find("accel_delay_s: expected 1 numbers, found 2"), std::string::npos)
        << err.what();
  }
}

TEST(CompensationFile, FileStartsWithTheFormulaAndUsesSi) {
  const std::string text = compensation_to_text(table4_like());
  EXPECT_EQ(text.rfind("# rinscal-compensation 1\n", 0), 0u);
  EXPECT_NE(text.find("#   w = gyro_inverse * (w~ - gyro_bias_rad_s)\n"), std::string::npos);
  EXPECT_NE(text.find("\ngyro_bias_rad_s = 1.4544410433286078e-07 "), std::string::npos);  // 0.03 deg/h
}

TEST(CompensationFile, NonFiniteParametersAreNotWritten) {
  ImuErrors e = table4_like();
  e.accel_scale.z() = std::numeric_limits<double>::infinity();
  try {
    compensation_to_text(e);
    FAIL() << "no error";
  } catch (const CompensationError& err) {
    EXPECT_EQ(std::string(err.what()), "accel.scale.z: cannot write a non-finite value");
  }
}

TEST(CompensationFile, ErrorsNameLineAndKey) {
  const std::string good = compensation_to_text(table4_like());
  auto error_of = [](const std::string& text) {
    try {
      compensation_from_text(text, "nav.comp");
    } catch (const CompensationError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::size_t line_count = static_cast<std::size_t>(std::count(good.begin(), good.end(), '\n'));
  EXPECT_EQ(error_of("hello\n"),
            "nav.comp:1: not a compensation file (first line must be \"# rinscal-compensation 1\")");
  EXPECT_EQ(error_of(good + "accel_bias_m_s2 = 1 2 3\n"),
            "nav.comp:" + std::to_string(line_count + 1) + ": accel_bias_m_s2: given twice");
  EXPECT_EQ(error_of(good + "colour = 1\n"),
            "nav.comp:" + std::to_string(line_count + 1) + ": unknown key \"colour\"");
  const std::string but_last = good.substr(0, good.rfind("outer_lever_arm_m"));
  EXPECT_EQ(error_of(but_last + "outer_lever_arm_m = 1 2\n"),
            "nav.comp:" + std::to_string(line_count) + ": outer_lever_arm_m: expected 3 numbers, found 2");
  EXPECT_EQ(error_of(but_last + "outer_lever_arm_m = 1 nan 3\n"),
            "nav.comp:" + std::to_string(line_count) + ": outer_lever_arm_m: \"nan\" is not finite");
  EXPECT_EQ(error_of(but_last + "outer_lever_arm_m = 1 x 3\n"),
            "nav.comp:" + std::to_string(line_count) + ": outer_lever_arm_m: \"x\" is not a number");
  EXPECT_EQ(error_of(but_last), "nav.comp: missing outer_lever_arm_m");
}
