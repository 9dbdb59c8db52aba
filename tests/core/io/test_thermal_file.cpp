#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>

#include "rinscal/io/document/thermal_file.h"

using namespace rinscal;
using nlohmann::json;

namespace {

// A fit with everything a file holds: 8 sessions up and down (hysteresis
// pairs), one outlier, the delay estimated or not, quadratic terms kept.
ThermalFit sample_fit(bool with_delay, unsigned seed = 11) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  const double temps[] = {-20.0, 0.0, 20.0, 40.0, 60.0, 40.0, 20.0, 0.0};
  std::vector<ThermalSessionInput> in;
  for (int i = 0; i < 8; ++i) {
    ThermalSessionInput s;
    s.id = "s" + std::to_string(10 + i);
    s.temperature.samples = 100;
    s.temperature.mean_c = temps[i] + 0.1 * g(rng);
    s.temperature.rate_c_per_h = i == 0 ? std::nan("") : 0.3 * g(rng);
    ThermalVector x, sx;
    for (int p = 0; p < kNumThermalParams; ++p) {
      const double unit = p < kNumCalibParams ? calib_param_units()[p].si_per_unit : 1e-6;
      const double d = s.temperature.mean_c - 20.0;
      sx[p] = unit * (1.0 + 0.1 * i);
      x[p] = unit * (3.0 + 0.3 * d + (p % 3 == 0 ? 0.05 * d * d : 0.0)) + sx[p] * g(rng);
    }
    if (i == 3) x[6] += 12.0 * sx[6];
    if (!with_delay) sx[kThermalDelayIndex] = x[kThermalDelayIndex] = 0.0;
    s.estimate = thermal_errors(x);
    s.sigma = thermal_errors(sx);
    in.push_back(s);
  }
  return fit_thermal(in);
}

// The params-shaped members of `back` replaced by those of `fit` where they
// agree to 1e-15 relative (user units are not exact in binary: an SI double no
// decimal maps to comes back 1 ulp off); then the whole must be equal.
void expect_round_trip(const ThermalFit& fit, ThermalFit back) {
  const auto near = [](const ImuErrors& a, ImuErrors& b, const char* what) {
    const ThermalVector x = thermal_vector(a), y = thermal_vector(b);
    for (int p = 0; p < kNumThermalParams; ++p)
      EXPECT_LE(std::abs(x[p] - y[p]), 1e-15 * std::abs(x[p])) << what << " " << thermal_param_names()[p];
    b = a;
  };
  near(fit.model.at_reference, back.model.at_reference, "at_reference");
  near(fit.model.coefficients.per_c, back.model.coefficients.per_c, "per_c");
  near(fit.model.coefficients.per_c2, back.model.coefficients.per_c2, "per_c2");
  near(fit.model.sigma_at_reference, back.model.sigma_at_reference, "sigma.at_reference");
  near(fit.model.sigma_per_c, back.model.sigma_per_c, "sigma.per_c");
  near(fit.model.sigma_per_c2, back.model.sigma_per_c2, "sigma.per_c2");
  ASSERT_EQ(fit.hysteresis.size(), back.hysteresis.size());
  for (std::size_t i = 0; i < fit.hysteresis.size(); ++i) {
    ImuErrors b = thermal_errors(back.hysteresis[i].difference);
    near(thermal_errors(fit.hysteresis[i].difference), b, "hysteresis");
    back.hysteresis[i].difference = thermal_vector(b);
  }
  EXPECT_TRUE(back == fit);
}

std::string error_of(const std::string& text) {
  try {
    thermal_from_json(text);
  } catch (const ThermalFileError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ThermalFile, FitToJsonToFitKeepsEverything) {
  for (bool delay : {true, false}) {
    const ThermalFit fit = sample_fit(delay);
    ASSERT_FALSE(fit.hysteresis.empty());
    ASSERT_FALSE(fit.outliers.empty());
    EXPECT_EQ(fit.model.order[kThermalDelayIndex], delay ? 2 : 0);
    expect_round_trip(fit, thermal_from_json(thermal_to_json(fit)));
  }
}

// Every floating number of j to 6 significant digits: a file as a person or
// another program would write it, short decimals.
void shorten(json& j) {
  if (j.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", j.get<double>());
    j = std::strtod(buf, nullptr);
  }
  if (j.is_structured())
    for (auto& v : j) shorten(v);
}

TEST(ThermalFile, JsonToFitToJsonReproducesTheNumbers) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    const ThermalFit fit = sample_fit(seed % 2 == 0, 100 + seed);
    json j = json::parse(thermal_to_json(fit));
    shorten(j);
    const ThermalFit back = thermal_from_json(j.dump());
    EXPECT_EQ(json::diff(j, json::parse(thermal_to_json(back))), json::array());
    // The sigma at a temperature from the file's covariance.
    const ThermalVector a = thermal_vector(fit.model.sigma_at(-35.0)),
                        b = thermal_vector(back.model.sigma_at(-35.0));
    for (int p = 0; p < kNumThermalParams; ++p) EXPECT_NEAR(a[p], b[p], 1e-5 * a[p]);
  }
}

// The fields a reader of the format looks for, in user units.
TEST(ThermalFile, FieldsAreTheDocumentedOnes) {
  const ThermalFit fit = sample_fit(false);
  const json j = json::parse(thermal_to_json(fit));
  EXPECT_EQ(j["format"], "rinscal-thermal/1");
  EXPECT_EQ(j["reference_c"], 20.0);
  EXPECT_EQ(j["temperature_range_c"][0], fit.model.min_c);
  EXPECT_EQ(j["sessions"].size(), 8u);
  EXPECT_EQ(j["sessions"][0]["id"], "s10");
  EXPECT_TRUE(j["sessions"][0]["rate_c_per_h"].is_null());
  EXPECT_EQ(j["sessions"][0]["direction"], "unknown");
  EXPECT_EQ(j["sessions"][7]["direction"], "cooling");
  EXPECT_NEAR(j["per_c"]["gyro"]["bias_dph"][0].get<double>(),
              fit.model.coefficients.per_c.gyro_bias.x() / (M_PI / 180.0 / 3600.0), 1e-12);
  EXPECT_FALSE(j["at_reference"].contains("timing"));  // the delay is not in the model
  EXPECT_EQ(j["order"]["timing.accel_delay"], 0);
  EXPECT_EQ(j["order"]["gyro.scale.x"], fit.model.order[0]);
  EXPECT_TRUE(j["sessions"][0]["residual_z"]["timing.accel_delay"].is_null());
  bool named = false;  // the 12-sigma one of sample_fit
  for (const json& o : j["outliers"])
    named = named || (o["session"] == "s13" && o["parameter"] == "gyro.bias.x");
  EXPECT_TRUE(named);
  EXPECT_EQ(j["hysteresis"]["tolerance_c"], 2.0);
  EXPECT_EQ(j["hysteresis"]["pairs"][0]["heating"], "s11");
  EXPECT_EQ(j["hysteresis"]["pairs"][0]["cooling"], "s17");
  EXPECT_TRUE(j["sigma"]["per_c2"]["gyro"].contains("scale_ppm"));
}

TEST(ThermalFile, ErrorsNameTheField) {
  const json good = json::parse(thermal_to_json(sample_fit(true)));
  const auto with = [&](auto change) {
    json j = good;
    change(j);
    return error_of(j.dump());
  };
  EXPECT_EQ(error_of("{").rfind("not valid JSON", 0), 0u);
  EXPECT_EQ(error_of("[]"), "top level: expected an object");
  EXPECT_EQ(with([](json& j) { j["format"] = "rinscal-params/1"; }),
            "format: unknown format \"rinscal-params/1\" (expected \"rinscal-thermal/1\")");
  EXPECT_EQ(with([](json& j) { j.erase("reference_c"); }), "reference_c: missing");
  EXPECT_EQ(with([](json& j) { j["temperature_range_c"] = {1}; }), "temperature_range_c: expected [lo, hi]");
  EXPECT_EQ(with([](json& j) { j["sessions"][2]["temperature_c"] = "hot"; }),
            "sessions[2].temperature_c: expected a number");
  EXPECT_EQ(with([](json& j) { j["sessions"][3]["id"] = "s10"; }), "sessions[3].id: \"s10\" is given twice");
  EXPECT_EQ(with([](json& j) { j["sessions"][1]["direction"] = "up"; }),
            "sessions[1].direction: \"up\" is not heating, cooling or unknown");
  EXPECT_EQ(with([](json& j) { j["sessions"][1]["residual_z"].erase("gyro.bias.y"); }),
            "sessions[1].residual_z.gyro.bias.y: missing");
  EXPECT_EQ(with([](json& j) { j["per_c"]["gyro"].erase("bias_dph"); }), "per_c.gyro.bias_dph: missing");
  EXPECT_EQ(with([](json& j) { j["per_c2"]["colour"] = 1; }), "per_c2.colour: unknown field");
  EXPECT_EQ(with([](json& j) { j["sigma"]["per_c"]["accel"]["bias_ug"][1] = -1; }),
            "sigma.per_c.accel.bias_ug[1]: a sigma cannot be negative");
  EXPECT_EQ(with([](json& j) { j["order"]["accel.bias.z"] = 3; }), "order.accel.bias.z: expected 0, 1 or 2");
  EXPECT_EQ(with([](json& j) { j["order"]["accel.bias.w"] = 1; }), "order.accel.bias.w: unknown parameter");
  EXPECT_EQ(with([](json& j) { j["correlation"]["gyro.bias.x"][2] = 1.5; }),
            "correlation.gyro.bias.x[2]: a correlation lies within -1..1");
  EXPECT_EQ(with([](json& j) { j["fit"]["gyro.bias.x"]["dof"] = 1.5; }),
            "fit.gyro.bias.x.dof: expected a count");
  EXPECT_EQ(with([](json& j) { j["outliers"][0]["session"] = "s99"; }),
            "outliers[0].session: no session \"s99\" in sessions");
  EXPECT_EQ(with([](json& j) { j["hysteresis"]["pairs"][0].erase("z"); }), "hysteresis.pairs[0].z: missing");
  EXPECT_EQ(
      with([](json& j) { j["hysteresis"]["pairs"][0]["difference"]["timing"]["accel_delay_us"] = "x"; }),
      "hysteresis.pairs[0].difference.timing.accel_delay_us: expected a number");
}

TEST(ThermalFile, SaveAndLoadNameTheFile) {
  const ThermalFit fit = sample_fit(true);
  const std::string path = ::testing::TempDir() + "thermal_file_test.json";
  save_thermal(fit, path);
  expect_round_trip(fit, load_thermal(path));
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("{\"format\": \"rinscal-thermal/1\"}", f);
    std::fclose(f);
  }
  try {
    load_thermal(path);
    ADD_FAILURE();
  } catch (const ThermalFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": reference_c: missing");
  }
  std::remove(path.c_str());
  EXPECT_THROW(load_thermal(path), ThermalFileError);
  ThermalFit bad = fit;
  bad.model.coefficients.per_c.gyro_bias.x() = std::nan("");
  EXPECT_THROW(thermal_to_json(bad), ThermalFileError);
}
