#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "rinscal/io/document/params_json.h"
#include "rinscal/math/units.h"
#include "test_files.h"

using namespace rinscal;
using nlohmann::json;

namespace {

// Errors of the sizes in docs/design.md §6 (Table 4 of the paper), random signs and magnitudes.
ImuErrors random_errors(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto v3 = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  ImuErrors e;
  e.gyro_bias = v3(units::deg_per_h(0.04));
  e.gyro_scale = v3(units::ppm(100));
  e.gyro_misalignment = v3(units::arcmin(15));
  e.accel_bias = v3(units::ug(800));
  e.accel_scale = v3(units::ppm(100));
  for (int i = 0; i < 6; ++i) e.accel_misalignment[i] = u(rng) * units::arcmin(15);
  e.accel_quadratic = v3(units::ug_per_g2(30));
  e.inner_lever_arm = v3(units::mm(10));
  e.outer_lever_arm = v3(units::mm(100));
  return e;
}

const char* kText = R"({
  "format": "rinscal-params/1",
  "gyro": {"bias_dph": [0.03, -0.02, 0.04], "scale_ppm": [30, -45.5, 12],
           "misalignment_arcsec": {"yx": 120, "zx": -300.25, "zy": 900}},
  "accel": {"bias_ug": [400, -650, 800], "scale_ppm": [-80, 55, 20],
            "misalignment_arcsec": {"xy": 10, "xz": -20, "yx": 30, "yz": -40, "zx": 50, "zy": 60},
            "quadratic_ug_per_g2": [5, 15, 30], "inner_lever_arm_mm": [3.2, -1.5, 0]},
  "outer_lever_arm_mm": [50, -20, 100],
  "sigma": {
    "gyro": {"bias_dph": [0.001, 0.001, 0.002], "scale_ppm": [1, 1, 1],
             "misalignment_arcsec": {"yx": 0.5, "zx": 0.5, "zy": 0.5}},
    "accel": {"bias_ug": [5, 5, 5], "scale_ppm": [2, 2, 2],
              "misalignment_arcsec": {"xy": 1, "xz": 1, "yx": 1, "yz": 1, "zx": 1, "zy": 1},
              "quadratic_ug_per_g2": [0.5, 0.5, 0.5], "inner_lever_arm_mm": [0.1, 0.1, 0.1]},
    "outer_lever_arm_mm": [1, 1, 1]}
})";

std::string error_of(const std::string& text) {
  try {
    params_from_json(text);
  } catch (const ParamsError& e) {
    return e.what();
  }
  return "(no error)";
}

// kText with one edit: the JSON pointer `where` set to `value` (or removed when null).
std::string edited(const char* where, const json& value) {
  json j = json::parse(kText);
  const json::json_pointer p(where);
  if (value.is_null())
    j[p.parent_pointer()].erase(p.back());
  else
    j[p] = value;
  return j.dump();
}

}  // namespace

TEST(ParamsJson, ReadsUserUnitsIntoSi) {
  const ParameterSet p = params_from_json(kText);
  // Each value is one unit conversion of the number in the file (1 rounding).
  EXPECT_DOUBLE_EQ(p.value.gyro_bias.x(), units::deg_per_h(0.03));
  EXPECT_DOUBLE_EQ(p.value.gyro_scale.y(), units::ppm(-45.5));
  EXPECT_DOUBLE_EQ(p.value.gyro_misalignment[2], units::arcsec(900));   // mg_zy
  EXPECT_DOUBLE_EQ(p.value.accel_misalignment[3], units::arcsec(-40));  // ma_yz
  EXPECT_DOUBLE_EQ(p.value.accel_bias.z(), units::ug(800));
  EXPECT_DOUBLE_EQ(p.value.accel_quadratic.y(), units::ug_per_g2(15));
  EXPECT_DOUBLE_EQ(p.value.inner_lever_arm.x(), units::mm(3.2));
  EXPECT_DOUBLE_EQ(p.value.outer_lever_arm.z(), 0.1);
  ASSERT_TRUE(p.sigma.has_value());
  EXPECT_DOUBLE_EQ(p.sigma->accel_bias.x(), units::ug(5));
}

TEST(ParamsJson, JsonToValueToJsonReproducesTheNumbers) {
  const json in = json::parse(kText);
  const json out = json::parse(params_to_json(params_from_json(kText)));
  EXPECT_EQ(out, in);  // exact: every number, as a double, equal
}

TEST(ParamsJson, ValueToJsonToValueWithin1e15) {
  // Unit conversions are not exact in binary: an SI double that no decimal in
  // user units maps to comes back 1 ulp off (~1.1e-16 relative); 1e-15
  // relative is the contract. Count how often it is exact, for the record.
  std::mt19937_64 rng(7);
  int exact = 0, total = 0;
  for (int n = 0; n < 200; ++n) {
    ParameterSet p{random_errors(rng), random_errors(rng)};
    p.sigma = ImuErrors::from_vector(p.sigma->to_vector().cwiseAbs());
    const ParameterSet back = params_from_json(params_to_json(p));
    ASSERT_TRUE(back.sigma.has_value());
    const CalibVector a[2] = {p.value.to_vector(), p.sigma->to_vector()};
    const CalibVector b[2] = {back.value.to_vector(), back.sigma->to_vector()};
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < kNumCalibParams; ++i) {
        ASSERT_LE(std::abs(a[k][i] - b[k][i]), 1e-15 * std::abs(a[k][i])) << calib_param_names()[i];
        exact += a[k][i] == b[k][i];
        ++total;
      }
  }
  EXPECT_GT(exact, total * 9 / 10);  // in practice nearly all are exact
}

TEST(ParamsJson, SigmaIsOptional) {
  const ParameterSet p = params_from_json(edited("/sigma", nullptr));
  EXPECT_FALSE(p.sigma.has_value());
  EXPECT_EQ(json::parse(params_to_json(p)).count("sigma"), 0u);
}

TEST(ParamsJson, ErrorsNameTheField) {
  EXPECT_EQ(error_of(edited("/format", "rinscal-params/2")),
            "format: unknown format \"rinscal-params/2\" (expected \"rinscal-params/1\")");
  EXPECT_EQ(error_of(edited("/format", nullptr)), "format: missing (expected \"rinscal-params/1\")");
  EXPECT_EQ(error_of(edited("/gyro/bias_dph", nullptr)), "gyro.bias_dph: missing");
  EXPECT_EQ(error_of(edited("/gyro/bias_dph", {1, 2})), "gyro.bias_dph: expected an array of 3 numbers");
  EXPECT_EQ(error_of(edited("/accel/scale_ppm", {1, "2", 3})),
            "accel.scale_ppm: expected an array of 3 numbers");
  EXPECT_EQ(error_of(edited("/accel/misalignment_arcsec/zx", nullptr)),
            "accel.misalignment_arcsec.zx: missing");
  EXPECT_EQ(error_of(edited("/gyro/misalignment_arcsec/xy", 1.0)),
            "gyro.misalignment_arcsec.xy: unknown field");
  EXPECT_EQ(error_of(edited("/outer_lever_arm_mm", "50,0,0")),
            "outer_lever_arm_mm: expected an array of 3 numbers");
  EXPECT_EQ(error_of(edited("/sigma/accel/bias_ug/1", -5)),
            "sigma.accel.bias_ug[1]: a sigma cannot be negative");
  EXPECT_EQ(error_of(edited("/sigma/accel", nullptr)), "sigma.accel: missing");
  EXPECT_EQ(error_of(edited("/accel", 3)), "accel: expected an object");
  // JSON has no NaN or Infinity literal; an overflowing number is refused by the parser.
  std::string inf = kText;
  inf.replace(inf.find("0.03"), 4, "1e999");
  EXPECT_EQ(error_of(inf),
            "not valid JSON: [json.exception.out_of_range.406] number overflow parsing '1e999'");
  EXPECT_EQ(error_of(R"({"format": "rinscal-params/1", "gyro": {"bias_dph": [NaN, 0, 0]}})")
                .rfind("not valid JSON: ", 0),
            0u);
  EXPECT_EQ(error_of("[1]"), "top level: expected an object");
  EXPECT_EQ(error_of("{").rfind("not valid JSON: ", 0), 0u);
}

TEST(ParamsJson, NonFiniteValuesAreNotWritten) {
  ParameterSet p = params_from_json(kText);
  p.sigma->accel_bias.y() = std::numeric_limits<double>::quiet_NaN();
  try {
    params_to_json(p);
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()), "sigma.accel.bias.y: cannot write a non-finite value");
  }
}

TEST(ParamsJson, SaveAndLoadNameTheFile) {
  const auto dir = test::test_dir();
  const ParameterSet p = params_from_json(kText);
  save_params(p, (dir / "p.json").string());
  EXPECT_EQ(load_params((dir / "p.json").string()), p);
  test::write_file(dir / "bad.json", edited("/gyro/scale_ppm", nullptr));
  try {
    load_params((dir / "bad.json").string());
    FAIL() << "no error";
  } catch (const ParamsError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bad.json").string() + ": gyro.scale_ppm: missing");
  }
}

TEST(ParamsJson, TimingIsOptionalAndAbsentMeansNoDelayNotEstimated) {
  // kText is a file from before the accelerometer delay: it reads as 0 with
  // sigma 0, and such a set writes no "timing", so old files keep their text.
  const ParameterSet old = params_from_json(kText);
  EXPECT_EQ(old.value.accel_delay_s, 0.0);
  EXPECT_EQ(old.sigma->accel_delay_s, 0.0);
  EXPECT_EQ(json::parse(params_to_json(old)), json::parse(kText));

  json j = json::parse(kText);
  j["timing"] = {{"accel_delay_us", 512.5}};
  j["sigma"]["timing"] = {{"accel_delay_us", 7.25}};
  const ParameterSet p = params_from_json(j.dump());
  EXPECT_DOUBLE_EQ(p.value.accel_delay_s, 512.5e-6);
  EXPECT_DOUBLE_EQ(p.sigma->accel_delay_s, 7.25e-6);
  EXPECT_EQ(json::parse(params_to_json(p)), j);
  // A delay without its sigma: the sigma is written as 0 (not estimated).
  ParameterSet no_sigma = p;
  no_sigma.sigma->accel_delay_s = 0.0;
  EXPECT_EQ(json::parse(params_to_json(no_sigma))["sigma"]["timing"]["accel_delay_us"], 0.0);

  EXPECT_EQ(error_of(edited("/timing", 5)), "timing: expected an object");
  json bad = j;
  bad["timing"] = {{"accel_delay_ms", 0.5}};
  EXPECT_EQ(error_of(bad.dump()), "timing.accel_delay_ms: unknown field");
  bad["timing"] = {{"accel_delay_us", "500"}};
  EXPECT_EQ(error_of(bad.dump()), "timing.accel_delay_us: expected a number");
  bad = j;
  bad["sigma"]["timing"]["accel_delay_us"] = -1;
  EXPECT_EQ(error_of(bad.dump()), "sigma.timing.accel_delay_us: a sigma cannot be negative");
  bad = j;
  bad["timing"] = json::object();
  EXPECT_EQ(error_of(bad.dump()), "timing.accel_delay_us: missing");
}
