#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "rinscal/io/document/settings_file.h"
#include "rinscal/math/units.h"

using namespace rinscal;

namespace {

// Every field of the format, each a value a user might type.
const char* kFull = R"({
  "format": "rinscal-settings/1",
  "noise": {"gyro_arw_deg_sqrt_h": 0.0007, "accel_vrw_ug_sqrt_hz": 35, "gyro_quantum_arcsec": 0.1,
            "accel_quantum_m_s": 2e-5, "gyro_bias_drift_dph_sqrt_h": 0.02, "accel_bias_drift_ug_sqrt_h": 30},
  "prior_sigma": {
    "gyro": {"bias_dph": [0.03, 0.04, 0.05], "scale_ppm": [80, 90, 110],
             "misalignment_arcsec": {"yx": 300, "zx": 400, "zy": 500}},
    "accel": {"bias_ug": [900, 1100, 1300], "scale_ppm": [70, 75, 85],
              "misalignment_arcsec": {"xy": 610, "xz": 620, "yx": 630, "yz": 640, "zx": 650, "zy": 660},
              "quadratic_ug_per_g2": [25, 35, 45], "inner_lever_arm_mm": [8, 9, 12]},
    "timing": {"accel_delay_us": 800},
    "outer_lever_arm_mm": [90, 120, 150]},
  "measurement": {"rate_hz": 20, "velocity_sigma_m_s": 0.002, "position_sigma_m": 0.03},
  "covariance_rate_hz": 50,
  "model": {"accel_delay": "off", "bias_drift": "estimate", "bias_temperature": "estimate"},
  "scheme": "traditional",
  "rounds": 3
})";

void expect_same_file_fields(const CalibrationSettings& a, const CalibrationSettings& b) {
  const FilterSettings &f = a.filter, &g = b.filter;
  EXPECT_EQ(f.gyro_arw_rad_sqrt_s, g.gyro_arw_rad_sqrt_s);
  EXPECT_EQ(f.accel_vrw_m_s_sqrt_s, g.accel_vrw_m_s_sqrt_s);
  EXPECT_EQ(f.gyro_quantum_rad, g.gyro_quantum_rad);
  EXPECT_EQ(f.accel_quantum_m_s, g.accel_quantum_m_s);
  EXPECT_TRUE(f.prior_sigma == g.prior_sigma);
  EXPECT_EQ(f.measurement_rate_hz, g.measurement_rate_hz);
  EXPECT_EQ(f.meas_velocity_sigma_m_s, g.meas_velocity_sigma_m_s);
  EXPECT_EQ(f.meas_position_sigma_m, g.meas_position_sigma_m);
  EXPECT_EQ(f.filter_rate_hz, g.filter_rate_hz);
  EXPECT_EQ(f.estimate_accel_delay, g.estimate_accel_delay);
  EXPECT_EQ(f.estimate_bias_drift, g.estimate_bias_drift);
  EXPECT_EQ(f.estimate_bias_temperature, g.estimate_bias_temperature);
  EXPECT_EQ(f.gyro_bias_drift_rad_s_sqrt_s, g.gyro_bias_drift_rad_s_sqrt_s);
  EXPECT_EQ(f.accel_bias_drift_m_s2_sqrt_s, g.accel_bias_drift_m_s2_sqrt_s);
  EXPECT_EQ(a.scheme, b.scheme);
  EXPECT_EQ(a.rounds, b.rounds);
}

std::string error_of(const std::string& text) {
  try {
    parse_settings(text, "cal.json", CalibrationSettings{});
  } catch (const SettingsError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(SettingsFile, ReadsEveryFieldInItsUserUnit) {
  const LoadedSettings r = parse_settings(kFull, "full", CalibrationSettings{});
  const FilterSettings& f = r.settings.filter;
  // Independent conversions: 1 deg = pi/180 rad, 1 h = 3600 s, 1 ug = 9.80665e-6 m/s^2,
  // 1 arcsec = pi/648000 rad; 1e-15 relative is the round-off of the conversions.
  const double pi = 3.14159265358979323846;
  EXPECT_NEAR(f.gyro_arw_rad_sqrt_s, 0.0007 * pi / 180.0 / 60.0, 1e-15 * f.gyro_arw_rad_sqrt_s);
  EXPECT_NEAR(f.accel_vrw_m_s_sqrt_s, 35 * 9.80665e-6, 1e-15 * f.accel_vrw_m_s_sqrt_s);
  EXPECT_NEAR(f.gyro_quantum_rad, 0.1 * pi / 648000.0, 1e-15 * f.gyro_quantum_rad);
  EXPECT_EQ(f.accel_quantum_m_s, 2e-5);
  EXPECT_NEAR(f.prior_sigma.gyro_bias.z(), 0.05 * pi / 180.0 / 3600.0, 1e-15 * f.prior_sigma.gyro_bias.z());
  EXPECT_NEAR(f.prior_sigma.accel_misalignment[5], 660 * pi / 648000.0, 1e-15 * 660 * pi / 648000.0);
  EXPECT_NEAR(f.prior_sigma.outer_lever_arm.y(), 0.12, 1e-15);
  EXPECT_NEAR(f.prior_sigma.accel_delay_s, 800e-6, 1e-15 * 800e-6);
  EXPECT_FALSE(f.estimate_accel_delay);
  EXPECT_TRUE(f.estimate_bias_drift);
  EXPECT_TRUE(f.estimate_bias_temperature);  // the default is off
  // deg/h/sqrt(h): (pi / 180 / 3600) rad/s per sqrt(3600 s); ug/sqrt(h): 9.80665e-6 m/s^2 per 60 sqrt(s).
  EXPECT_NEAR(f.gyro_bias_drift_rad_s_sqrt_s, 0.02 * pi / 180.0 / 3600.0 / 60.0,
              1e-15 * f.gyro_bias_drift_rad_s_sqrt_s);
  EXPECT_NEAR(f.accel_bias_drift_m_s2_sqrt_s, 30 * 9.80665e-6 / 60.0, 1e-15 * f.accel_bias_drift_m_s2_sqrt_s);
  EXPECT_EQ(f.measurement_rate_hz, 20.0);
  EXPECT_EQ(f.meas_velocity_sigma_m_s, 0.002);
  EXPECT_EQ(f.meas_position_sigma_m, 0.03);
  EXPECT_EQ(f.filter_rate_hz, 50.0);
  EXPECT_EQ(r.settings.scheme, Scheme::Traditional);
  EXPECT_EQ(r.settings.rounds, 3);
  EXPECT_TRUE(r.sets_gyro_arw && r.sets_accel_vrw && r.sets_gyro_quantum && r.sets_accel_quantum);
}

TEST(SettingsFile, RoundTripIsExactInUserUnitsAndInSi) {
  // Text -> settings -> text gives the file's numbers back (as JSON values; layout aside).
  const CalibrationSettings read = parse_settings(kFull, "full", CalibrationSettings{}).settings;
  const std::string written = settings_file_json(read);
  EXPECT_EQ(nlohmann::json::parse(written), nlohmann::json::parse(kFull)) << written;
  // Settings -> text -> settings gives the same doubles, here read over a
  // base that differs in every field.
  CalibrationSettings other;
  other.filter.gyro_arw_rad_sqrt_s = 1.0;
  other.filter.prior_sigma.gyro_bias.setConstant(1.0);
  other.filter.filter_rate_hz = 7.0;
  other.rounds = 9;
  expect_same_file_fields(parse_settings(written, "written", other).settings, read);
  // The defaults too, whose SI values come from unit helpers, not from a file.
  const CalibrationSettings defaults;
  expect_same_file_fields(parse_settings(settings_file_json(defaults), "defaults", other).settings, defaults);
}

TEST(SettingsFile, PartialFileChangesOnlyWhatItNames) {
  CalibrationSettings base;
  base.filter.gyro_quantum_rad = units::arcsec(0.3);
  base.filter.meas_position_sigma_m = 0.05;
  base.filter.initial_velocity_sigma_m_s = 0.2;  // not in the format: kept too
  base.initial_estimate.accel_bias.setConstant(units::ug(100));
  base.online = true;
  base.t_c_s = 900.0;
  const LoadedSettings r = parse_settings(R"({"format": "rinscal-settings/1",
      "noise": {"gyro_arw_deg_sqrt_h": 0.001},
      "prior_sigma": {"gyro": {"bias_dph": [0.1, 0.1, 0.2]}},
      "measurement": {"rate_hz": 5}})",
                                          "partial", base);
  CalibrationSettings expected = base;
  expected.filter.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.001);
  expected.filter.prior_sigma.gyro_bias =
      Vec3(units::deg_per_h(0.1), units::deg_per_h(0.1), units::deg_per_h(0.2));
  expected.filter.measurement_rate_hz = 5.0;
  expect_same_file_fields(r.settings, expected);
  EXPECT_EQ(r.settings.filter.initial_velocity_sigma_m_s, 0.2);
  EXPECT_TRUE(r.settings.initial_estimate == base.initial_estimate);
  EXPECT_TRUE(r.settings.online);
  EXPECT_EQ(r.settings.t_c_s, 900.0);
  EXPECT_TRUE(r.sets_gyro_arw);
  EXPECT_FALSE(r.sets_accel_vrw || r.sets_gyro_quantum || r.sets_accel_quantum);
  // Only the format: everything kept, no noise given.
  const LoadedSettings none = parse_settings(R"({"format": "rinscal-settings/1"})", "empty", base);
  expect_same_file_fields(none.settings, base);
  EXPECT_FALSE(none.sets_gyro_arw || none.sets_accel_vrw || none.sets_gyro_quantum ||
               none.sets_accel_quantum);
}

TEST(SettingsFile, EachBadInputNamesItsField) {
  const std::string f = R"({"format": "rinscal-settings/1", )";
  const struct {
    std::string text, message;
  } cases[] = {
      {R"({"format": "rinscal-params/1"})", "cal.json: format: expected \"rinscal-settings/1\""},
      {R"({"noise": {}})", "cal.json: format: expected \"rinscal-settings/1\""},
      {"[1]", "cal.json: expected a JSON object"},
      {f + R"("noize": {}})",
       "cal.json: noize: unknown field (expected format, noise, prior_sigma, measurement, "
       "covariance_rate_hz, model, scheme or rounds)"},
      {f + R"("noise": {"gyro_arw": 1}})",
       "cal.json: noise.gyro_arw: unknown field (expected gyro_arw_deg_sqrt_h, accel_vrw_ug_sqrt_hz, "
       "gyro_quantum_arcsec, accel_quantum_m_s, gyro_bias_drift_dph_sqrt_h or accel_bias_drift_ug_sqrt_h)"},
      {f + R"("noise": {"accel_bias_drift_ug_sqrt_h": -1}})",
       "cal.json: noise.accel_bias_drift_ug_sqrt_h: expected a number >= 0 (ug/sqrt(h))"},
      {f + R"("model": {"bias_drift": "yes"}})",
       "cal.json: model.bias_drift: expected \"estimate\" or \"off\""},
      {f + R"("noise": {"gyro_arw_deg_sqrt_h": -0.001}})",
       "cal.json: noise.gyro_arw_deg_sqrt_h: expected a number >= 0 (deg/sqrt(h))"},
      {f + R"("noise": {"accel_vrw_ug_sqrt_hz": "20"}})",
       "cal.json: noise.accel_vrw_ug_sqrt_hz: expected a number >= 0 (ug/sqrt(Hz))"},
      {f + R"("noise": {"gyro_quantum_arcsec": 1e999}})",
       "cal.json: noise.gyro_quantum_arcsec: not valid JSON: [json.exception.out_of_range.406] number "
       "overflow "
       "parsing '1e999'"},
      {f + R"("noise": 3})", "cal.json: noise: expected an object"},
      {f + R"("prior_sigma": {"gyro": {"bias": [1, 1, 1]}}})",
       "cal.json: prior_sigma.gyro.bias: unknown field"},
      {f + R"("prior_sigma": {"inner_lever_arm_mm": [1, 1, 1]}})",
       "cal.json: prior_sigma.inner_lever_arm_mm: unknown field"},
      {f + R"("prior_sigma": {"accel": {"bias_ug": [10, -1, 10]}}})",
       "cal.json: prior_sigma.accel.bias_ug[1]: a sigma cannot be negative"},
      {f + R"("prior_sigma": {"accel": {"bias_ug": [10, 10]}}})",
       "cal.json: prior_sigma.accel.bias_ug: expected an array of 3 numbers"},
      {f + R"("prior_sigma": {"gyro": {"misalignment_arcsec": {"zy": null}}}})",
       "cal.json: prior_sigma.gyro.misalignment_arcsec.zy: expected a number"},
      {f + R"("prior_sigma": {"outer_lever_arm_mm": [1, 2, 1e400]}})",
       "cal.json: prior_sigma.outer_lever_arm_mm: not valid JSON: [json.exception.out_of_range.406] number "
       "overflow parsing '1e400'"},
      {f + R"("prior_sigma": [1]})", "cal.json: prior_sigma: expected an object"},
      {f + R"("measurement": {"rate_hz": 0}})", "cal.json: measurement.rate_hz: expected a number > 0 (Hz)"},
      {f + R"("measurement": {"velocity_sigma_m_s": 0}})",
       "cal.json: measurement.velocity_sigma_m_s: expected a number > 0 (m/s)"},
      {f + R"("measurement": {"position_sigma_m": -1}})",
       "cal.json: measurement.position_sigma_m: expected a number > 0 (m)"},
      {f + R"("measurement": {"rate": 10}})",
       "cal.json: measurement.rate: unknown field (expected rate_hz, velocity_sigma_m_s or "
       "position_sigma_m)"},
      {f + R"("covariance_rate_hz": 0})", "cal.json: covariance_rate_hz: expected a number > 0 (Hz)"},
      {f + R"("model": {"accel_delay": "on"}})",
       "cal.json: model.accel_delay: expected \"estimate\" or \"off\""},
      {f + R"("model": {"accel_delay": true}})",
       "cal.json: model.accel_delay: expected \"estimate\" or \"off\""},
      {f + R"("model": {"delay": "off"}})",
       "cal.json: model.delay: unknown field (expected accel_delay, bias_drift or bias_temperature)"},
      {f + R"("model": "off"})", "cal.json: model: expected an object"},
      {f + R"("prior_sigma": {"timing": {"accel_delay_us": -1}}})",
       "cal.json: prior_sigma.timing.accel_delay_us: a sigma cannot be negative"},
      {f + R"("scheme": "forward"})", "cal.json: scheme: expected \"backtracking\" or \"traditional\""},
      {f + R"("rounds": 0})", "cal.json: rounds: expected an integer >= 1"},
      {f + R"("rounds": 1.5})", "cal.json: rounds: expected an integer >= 1"},
      {f + R"("rounds": 99999999999})", "cal.json: rounds: expected an integer >= 1"},
  };
  for (const auto& c : cases) EXPECT_EQ(error_of(c.text), c.message) << c.text;
}

TEST(SettingsFile, LoadNamesTheFile) {
  const std::string path = ::testing::TempDir() + "rinscal_settings_test.json";
  {
    std::ofstream out(path);
    out << R"({"format": "rinscal-settings/1", "measurement": {"rate_hz": 25}})";
  }
  const CalibrationSettings base;
  EXPECT_EQ(load_settings(path, base).settings.filter.measurement_rate_hz, 25.0);
  {
    std::ofstream out(path);
    out << R"({"format": "rinscal-settings/1", "covariance_rate_hz": -5})";
  }
  try {
    load_settings(path, base);
    ADD_FAILURE() << "a negative rate was accepted";
  } catch (const SettingsError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": covariance_rate_hz: expected a number > 0 (Hz)");
  }
  std::remove(path.c_str());
  try {
    load_settings(path, base);
    ADD_FAILURE() << "a missing file was read";
  } catch (const SettingsError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open");
  }
}

TEST(SettingsFile, RefusesToWriteWhatJsonCannotHold) {
  CalibrationSettings s;
  s.filter.accel_vrw_m_s_sqrt_s = NAN;
  try {
    settings_file_json(s);
    ADD_FAILURE() << "NaN written";
  } catch (const SettingsError& e) {
    EXPECT_EQ(std::string(e.what()), "noise.accel_vrw_ug_sqrt_hz: cannot write a non-finite value");
  }
}
