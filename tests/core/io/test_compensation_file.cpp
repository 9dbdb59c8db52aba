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

namespace {

// Table 4's errors at 20 degC, each following the temperature: linear terms
// everywhere, quadratic ones in the biases and scale factors.
ThermalModel thermal_model() {
  ThermalModel m;
  m.at_reference = table4_like();
  m.at_reference.accel_delay_s = 2e-4;
  m.coefficients.reference_c = 20.0;
  ImuErrors& c1 = m.coefficients.per_c;
  c1.gyro_bias = Vec3(2.0, -1.5, 1.0) * units::deg_per_h(1e-3);
  c1.gyro_scale = Vec3(0.5, -0.3, 0.4) * units::ppm(1);
  c1.gyro_misalignment = Vec3(0.1, -0.2, 0.3) * units::arcsec(1);
  c1.accel_bias = Vec3(-2.0, 1.0, 3.0) * units::ug(1);
  c1.accel_scale = Vec3(1.0, 0.5, -0.5) * units::ppm(1);
  c1.accel_misalignment << 0.1, 0.2, -0.1, 0.3, -0.2, 0.1;
  c1.accel_misalignment *= units::arcsec(1);
  c1.accel_quadratic = Vec3(0.1, 0.2, 0.3) * units::ug_per_g2(1);
  c1.outer_lever_arm = Vec3(0.01, 0.0, -0.01) * units::mm(1);
  c1.accel_delay_s = 1e-7;
  ImuErrors& c2 = m.coefficients.per_c2;
  c2.gyro_bias = Vec3(0.02, 0.0, -0.01) * units::deg_per_h(1e-3);
  c2.accel_bias = Vec3(0.05, 0.0, -0.05) * units::ug(1);
  c2.accel_scale = Vec3(0.01, 0.02, 0.0) * units::ppm(1);
  m.min_c = -20.0;
  m.max_c = 60.0;
  return m;
}

// Largest difference of the matrices and the vectors of two compensations.
double difference(const Compensation& a, const Compensation& b) {
  const ImuErrors &x = a.errors, &y = b.errors;
  return std::max({(a.gyro_inverse - b.gyro_inverse).cwiseAbs().maxCoeff(),
                   (a.accel_inverse - b.accel_inverse).cwiseAbs().maxCoeff(),
                   (x.gyro_bias - y.gyro_bias).cwiseAbs().maxCoeff() / units::deg_per_h(1),
                   (x.accel_bias - y.accel_bias).cwiseAbs().maxCoeff() / units::ug(1),
                   (x.accel_quadratic - y.accel_quadratic).cwiseAbs().maxCoeff() / units::ug_per_g2(1),
                   (x.outer_lever_arm - y.outer_lever_arm).cwiseAbs().maxCoeff(),
                   std::abs(x.accel_delay_s - y.accel_delay_s)});
}

}  // namespace

// The coefficients read back as written (shortest round-trip numbers) and
// give at T what the model gives: the matrices to 1e-15 (the inverse of an
// inverse), the vectors to their last bits.
TEST(CompensationFile, ThermalCoefficientsRoundTrip) {
  const ThermalModel m = thermal_model();
  const std::string text = thermal_compensation_to_text(m);
  EXPECT_EQ(text.rfind("# rinscal-compensation 2\n", 0), 0u);
  EXPECT_NE(text.find("\nthermal_reference_c = 20\n"), std::string::npos);
  EXPECT_NE(text.find("\nthermal_range_c = -20 60\n"), std::string::npos);
  const ThermalCompensation tc = thermal_compensation_from_text(text, "thermal.comp");
  ASSERT_TRUE(tc.coefficients);
  EXPECT_TRUE(tc.table.empty());
  EXPECT_EQ(tc.reference_c, 20.0);
  EXPECT_EQ(tc.min_c, -20.0);
  EXPECT_EQ(tc.max_c, 60.0);
  const Compensation reference(m.at_reference);
  EXPECT_EQ(tc.at_reference.gyro_inverse, reference.gyro_inverse);
  EXPECT_EQ(tc.at_reference.accel_inverse, reference.accel_inverse);
  EXPECT_EQ(tc.coefficients->first.gyro_matrix, m.coefficients.per_c.gyro_matrix());
  EXPECT_EQ(tc.coefficients->first.accel_matrix, m.coefficients.per_c.accel_matrix());
  EXPECT_EQ(tc.coefficients->second.accel_bias, m.coefficients.per_c2.accel_bias);
  EXPECT_EQ(tc.coefficients->first.accel_delay_s, 1e-7);
  for (const double t : {-20.0, 0.0, 20.0, 37.5, 60.0}) {
    const Compensation direct(m.at(t));
    EXPECT_LT(difference(tc.at(t), direct), 1e-13) << t << " degC";
    EXPECT_LT((tc.at(t).errors.gyro_scale - m.at(t).gyro_scale).cwiseAbs().maxCoeff(), 1e-15);
  }
}

// The table's rows are the model's compensations at their temperatures, bit
// for bit; between rows the interpolation is within |c2| h^2 / 4 of the model
// (the quadratic's largest deviation from its chord over a step h).
TEST(CompensationFile, ThermalTableRoundTripsAndInterpolates) {
  const ThermalModel m = thermal_model();
  const CompensationTableSpec spec{10.0, m.min_c, m.max_c};
  const ThermalCompensation tc =
      thermal_compensation_from_text(thermal_compensation_to_text(m, spec), "thermal.comp");
  EXPECT_FALSE(tc.coefficients);
  ASSERT_EQ(tc.table_c, (std::vector<double>{-20, -10, 0, 10, 20, 30, 40, 50, 60}));
  for (std::size_t k = 0; k < tc.table.size(); ++k) {
    const Compensation direct(m.at(tc.table_c[k]));
    EXPECT_EQ(tc.table[k].gyro_inverse, direct.gyro_inverse);
    EXPECT_EQ(tc.table[k].accel_inverse, direct.accel_inverse);
    EXPECT_EQ(tc.table[k].errors.accel_bias, direct.errors.accel_bias);
    EXPECT_EQ(tc.table[k].errors.accel_delay_s, direct.errors.accel_delay_s);
  }
  // Midway between 30 and 40 degC the accelerometer bias is off by c2 (h/2)^2 = c2 25 exactly.
  const Vec3 midway = tc.at(35.0).errors.accel_bias - m.at(35.0).accel_bias;
  const Vec3 bound = m.coefficients.per_c2.accel_bias * 25.0;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(midway[i], bound[i], 1e-12 * units::ug(1)) << i;
  // Beyond the ends: the end rows.
  EXPECT_EQ(tc.at(-40.0).gyro_inverse, tc.table.front().gyro_inverse);
  EXPECT_EQ(tc.at(99.0).errors.accel_bias, tc.table.back().errors.accel_bias);
  // A range that is not a multiple of the step ends at its end.
  EXPECT_EQ(compensation_table_temperatures({15.0, 0.0, 40.0}), (std::vector<double>{0, 15, 30, 40}));
}

TEST(CompensationFile, ThermalErrorsNameTheLine) {
  auto error_of = [](const std::string& text) {
    try {
      thermal_compensation_from_text(text, "thermal.comp");
    } catch (const CompensationError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const ThermalModel m = thermal_model();
  const std::string table = thermal_compensation_to_text(m, CompensationTableSpec{20.0, -20.0, 60.0});
  const std::string coefficients = thermal_compensation_to_text(m);
  EXPECT_EQ(error_of(table + "gyro_bias_rad_s_per_c = 1 2 3\n"),
            "thermal.comp: coefficients and a table: give one of the two");
  const std::string last_row = "table_row = 60 ";
  const std::string swapped = table.substr(0, table.find(last_row)) + "table_row = 30" +
                              table.substr(table.find(last_row) + last_row.size() - 1);
  const int lines = static_cast<int>(std::count(table.begin(), table.end(), '\n'));
  EXPECT_EQ(error_of(swapped),
            "thermal.comp:" + std::to_string(lines) + ": table_row: 30 degC after 40 degC: rows must ascend");
  const std::size_t per_c2 = coefficients.find("\ngyro_matrix_per_c2");
  EXPECT_EQ(error_of(coefficients.substr(0, per_c2 + 1)), "thermal.comp: missing gyro_matrix_per_c2");
  EXPECT_EQ(error_of(table + "table_row = 70 1 2\n"),
            "thermal.comp:" + std::to_string(lines + 1) + ": table_row: expected 35 numbers, found 3");
  const std::size_t range = coefficients.find("\nthermal_range_c =");
  const std::string no_range =
      coefficients.substr(0, range) + coefficients.substr(coefficients.find('\n', range + 1));
  EXPECT_EQ(error_of(no_range), "thermal.comp: missing thermal_range_c");
  // Version 1 reads as a compensation that does not follow the temperature.
  const ThermalCompensation v1 =
      thermal_compensation_from_text(compensation_to_text(table4_like()), "v1.comp");
  EXPECT_FALSE(v1.coefficients);
  EXPECT_EQ(v1.at(-30.0).gyro_inverse, Compensation(table4_like()).gyro_inverse);
  // And version 2 is not version 1.
  try {
    compensation_from_text(coefficients, "thermal.comp");
    ADD_FAILURE() << "version 2 read as version 1";
  } catch (const CompensationError& e) {
    EXPECT_NE(std::string(e.what()).find("first line must be \"# rinscal-compensation 1\""),
              std::string::npos);
  }
  try {
    compensation_table_temperatures({0.0, 0.0, 10.0});
    ADD_FAILURE() << "step 0";
  } catch (const CompensationError& e) {
    EXPECT_EQ(std::string(e.what()), "table step 0 degC: it must be positive");
  }
}
