#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/math/units.h"
#include "test_files.h"

using namespace rinscal;
using nlohmann::json;

namespace {

std::string error_of(const std::string& text) {
  try {
    limits_from_json(text);
  } catch (const LimitsError& e) {
    return e.what();
  }
  return "(no error)";
}

int index_of(const std::string& name) {
  for (int i = 0; i < kNumCalibParams; ++i)
    if (name == calib_param_names()[i]) return i;
  return -1;
}

// A result whose every sigma is `sigma_fraction` of its group's default max_sigma.
ParameterSet result_at(double sigma_fraction) {
  const AcceptanceLimits d = default_limits();
  CalibVector v = CalibVector::Zero(), s;
  for (int i = 0; i < kNumCalibParams; ++i) s[i] = sigma_fraction * *d.limit_for(i).max_sigma;
  return {ImuErrors::from_vector(v), ImuErrors::from_vector(s)};
}

}  // namespace

TEST(Limits, DefaultsCoverEveryGroupInItsUnit) {
  const AcceptanceLimits d = default_limits();
  for (int g = 0; g < kNumParamGroups; ++g) {
    EXPECT_TRUE(d.groups[g].max_sigma) << param_group_key(static_cast<ParamGroup>(g));
    EXPECT_TRUE(d.groups[g].max_change) << param_group_key(static_cast<ParamGroup>(g));
  }
  EXPECT_DOUBLE_EQ(*d.groups[static_cast<int>(ParamGroup::GyroBias)].max_sigma, units::deg_per_h(0.01));
  EXPECT_DOUBLE_EQ(*d.groups[static_cast<int>(ParamGroup::AccelBias)].max_sigma, units::ug(10));
  EXPECT_STREQ(param_group_unit(ParamGroup::AccelQuadratic).unit, "ug/g^2");
}

TEST(Limits, ParameterOverridesOnlyTheFieldsItSets) {
  const AcceptanceLimits l = limits_from_json(R"({"format": "rinscal-limits/1",
    "groups": {"gyro_bias": {"unit": "deg/h", "max_sigma": 0.01, "max_change": 0.02}},
    "parameters": {"gyro.bias.z": {"max_sigma": 0.05}}})");
  const ParamLimit z = l.limit_for(index_of("gyro.bias.z")), x = l.limit_for(index_of("gyro.bias.x"));
  EXPECT_DOUBLE_EQ(*z.max_sigma, units::deg_per_h(0.05));
  EXPECT_DOUBLE_EQ(*z.max_change, units::deg_per_h(0.02));
  EXPECT_DOUBLE_EQ(*x.max_sigma, units::deg_per_h(0.01));
  EXPECT_FALSE(l.limit_for(index_of("accel.bias.x")).max_sigma);  // group not given: no limit
}

TEST(Limits, ErrorsNameTheField) {
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/2"})"), "format: expected \"rinscal-limits/1\"");
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "groups": {"gyro_bias": {"max_sigma": -1}}})"),
            "groups.gyro_bias.max_sigma: expected a number >= 0 (deg/h)");
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "groups": {"gyro_bias": {"unit": "rad/s"}}})"),
            "groups.gyro_bias.unit: expected \"deg/h\"");
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "groups": {"gyro_bias": {"max_sigm": 1}}})"),
            "groups.gyro_bias.max_sigm: unknown field (expected unit, max_sigma or max_change)");
  EXPECT_NE(error_of(R"({"format": "rinscal-limits/1", "groups": {"gyro_biass": {}}})")
                .find("groups.gyro_biass: unknown group (expected one of gyro_scale, "),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "parameters": {"gyro.bias.w": {}}})"),
            "parameters.gyro.bias.w: unknown parameter (names as in gyro.bias.x)");
  EXPECT_EQ(
      error_of(R"({"format": "rinscal-limits/1", "group": {}})"),
      "group: unknown field (expected format, name, comment, groups, parameters or max_drift_nmi_per_h)");
  EXPECT_EQ(error_of("[1]"), "expected a JSON object");
  EXPECT_EQ(error_of("{").rfind("invalid JSON: ", 0), 0u);
}

TEST(Limits, LoadNamesTheFile) {
  const auto dir = test::test_dir();
  const std::string f = (dir / "l.json").string();
  test::write_file(f, R"({"format": "rinscal-limits/1", "groups": {"gyro_bias": 3}})");
  try {
    load_limits(f);
    FAIL() << "no error";
  } catch (const LimitsError& e) {
    EXPECT_EQ(std::string(e.what()), f + ": groups.gyro_bias: expected an object");
  }
}

TEST(Acceptance, SigmaWithinTheLimitPasses) {
  const AcceptanceResult a = evaluate_acceptance(default_limits(), result_at(0.5), std::nullopt);
  EXPECT_TRUE(a.passed);
  EXPECT_FALSE(a.has_previous);
  EXPECT_EQ(a.failed_count(), 0);
  // A change limit without a previous set is noted, not failed.
  EXPECT_EQ(a.parameters[0].reason, "ok (no previous set to compare)");
  EXPECT_FALSE(a.parameters[0].change);
}

TEST(Acceptance, SigmaAboveTheLimitFailsWithTheReasonInUserUnits) {
  ParameterSet r = result_at(0.5);
  r.sigma->gyro_bias.z() = units::deg_per_h(0.012);
  const AcceptanceResult a = evaluate_acceptance(default_limits(), r, std::nullopt);
  EXPECT_FALSE(a.passed);
  EXPECT_EQ(a.failed_count(), 1);
  const ParamVerdict& v = a.parameters[index_of("gyro.bias.z")];
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.reason, "1-sigma 0.012 > 0.01 deg/h");
}

TEST(Acceptance, ChangeAgainstThePreviousSetIsBounded) {
  ParameterSet r = result_at(0.5);
  r.value.accel_scale.y() = units::ppm(30);
  ImuErrors previous;
  previous.accel_scale.y() = units::ppm(5);
  previous.accel_bias.x() = units::ug(-40);  // change +40 ug, limit 50: passes
  const AcceptanceResult a = evaluate_acceptance(default_limits(), r, previous);
  EXPECT_TRUE(a.has_previous);
  EXPECT_FALSE(a.passed);
  const ParamVerdict& v = a.parameters[index_of("accel.scale.y")];
  EXPECT_NEAR(*v.change, units::ppm(25), 1e-18);
  EXPECT_EQ(v.reason, "change 25 exceeds 20 ppm");
  EXPECT_TRUE(a.parameters[index_of("accel.bias.x")].passed);
  EXPECT_NEAR(*a.parameters[index_of("accel.bias.x")].change, units::ug(40), 1e-15);
  EXPECT_EQ(a.failed_count(), 1);
}

TEST(Acceptance, MissingSigmaFailsSigmaLimits) {
  ParameterSet r = result_at(0.5);
  r.sigma.reset();
  EXPECT_EQ(evaluate_acceptance(default_limits(), r, std::nullopt).failed_count(), kNumCalibParams);
}

TEST(Acceptance, JsonCarriesVerdictsAndChangesInUserUnits) {
  ParameterSet r = result_at(0.5);
  r.value.gyro_bias.x() = units::deg_per_h(0.03);
  ImuErrors previous;
  previous.gyro_bias.x() = units::deg_per_h(0.02);
  const AcceptanceResult a = evaluate_acceptance(default_limits(), r, previous);
  const json j = json::parse(acceptance_to_json(a, "test", NoiseReport{}));
  EXPECT_EQ(j["format"], "rinscal-acceptance/1");
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["limits"], "test");
  ASSERT_EQ(j["parameters"].size(), static_cast<std::size_t>(kNumCalibParams));
  const json& p = j["parameters"][index_of("gyro.bias.x")];
  EXPECT_EQ(p["name"], "gyro.bias.x");
  EXPECT_EQ(p["unit"], "deg/h");
  EXPECT_EQ(p["estimate"].get<double>(), 0.03);
  EXPECT_EQ(p["previous"].get<double>(), 0.02);
  EXPECT_NEAR(p["change"].get<double>(), 0.01, 1e-15);
  EXPECT_EQ(p["max_sigma"].get<double>(), 0.01);
  EXPECT_EQ(p["sigma"].get<double>(), 0.005);
  EXPECT_EQ(p["verdict"], "pass");
}

TEST(Limits, DriftLimitIsOptionalInNauticalMilesPerHour) {
  EXPECT_FALSE(default_limits().max_drift_m_s);
  const DriftVerdict none = evaluate_drift(default_limits(), 1.0);
  EXPECT_TRUE(none.passed);
  EXPECT_EQ(none.reason, "no drift limit");
  const AcceptanceLimits l =
      limits_from_json(R"({"format": "rinscal-limits/1", "max_drift_nmi_per_h": 0.5})");
  ASSERT_TRUE(l.max_drift_m_s);
  EXPECT_NEAR(*l.max_drift_m_s, 0.5 * 1852.0 / 3600.0, 1e-15);
  EXPECT_TRUE(evaluate_drift(l, units::nmi_per_h(0.3)).passed);
  const DriftVerdict over = evaluate_drift(l, units::nmi_per_h(0.7));
  EXPECT_FALSE(over.passed);
  EXPECT_EQ(over.reason, "drift 0.7 > 0.5 nmi/h");
  for (const char* bad : {R"({"format": "rinscal-limits/1", "max_drift_nmi_per_h": 0})",
                          R"({"format": "rinscal-limits/1", "max_drift_nmi_per_h": "1"})"}) {
    try {
      limits_from_json(bad);
      ADD_FAILURE() << bad;
    } catch (const LimitsError& e) {
      EXPECT_NE(std::string(e.what()).find("max_drift_nmi_per_h: expected a number > 0"), std::string::npos);
    }
  }
}
