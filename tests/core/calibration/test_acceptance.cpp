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
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "group": {}})"),
            "group: unknown field (expected format, name, comment, groups, parameters, max_drift_nmi_per_h,"
            " change_temperature_window_c, guard_band_sigma or reject_overdue_certificate)");
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "guard_band_sigma": -1})"),
            "guard_band_sigma: expected a number >= 0 (multiples of the 1-sigma)");
  EXPECT_EQ(error_of(R"({"format": "rinscal-limits/1", "guard_band_sigma": "2"})"),
            "guard_band_sigma: expected a number >= 0 (multiples of the 1-sigma)");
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

TEST(Acceptance, ChangeLimitsCompareOnlyWithinTheTemperatureWindow) {
  // The default limits' window is 5 degC: a change of 25 ppm (limit 20)
  // fails against a session 3 degC away, is not judged against one 8 degC
  // away (the verdict says why), and is judged when either temperature is
  // unknown (saying so).
  ParameterSet r = result_at(0.5);
  r.value.accel_scale.y() = units::ppm(30);
  ImuErrors previous;
  previous.accel_scale.y() = units::ppm(5);
  ASSERT_EQ(default_limits().change_temperature_window_c, 5.0);
  ChangeReference ref;
  ref.previous = previous;
  ref.previous_temperature_c = 22.0;
  ref.session_temperature_c = 25.0;
  AcceptanceResult a = evaluate_acceptance(default_limits(), r, ref);
  EXPECT_EQ(a.change_reference, ChangeReferenceKind::Previous);
  EXPECT_EQ(a.change_reason, "the previous accepted set at 22.0 degC (this session at 25.0 degC)");
  EXPECT_FALSE(a.passed);
  ref.session_temperature_c = 30.0;
  a = evaluate_acceptance(default_limits(), r, ref);
  EXPECT_TRUE(a.passed);
  EXPECT_FALSE(a.has_previous);
  EXPECT_EQ(a.change_reference, ChangeReferenceKind::None);
  EXPECT_EQ(
      a.change_reason,
      "no earlier session within 5 degC: change limit not applied (the previous accepted set at 22.0 degC,"
      " this session at 30.0 degC)");
  EXPECT_EQ(a.parameters[index_of("accel.scale.y")].reason, "ok (" + a.change_reason + ")");
  ref.previous_temperature_c = NAN;
  a = evaluate_acceptance(default_limits(), r, ref);
  EXPECT_FALSE(a.passed);
  EXPECT_EQ(a.change_reason,
            "the previous accepted set (temperature not recorded for both sessions: compared regardless)");
  const json j = json::parse(acceptance_to_json(a, "test", NoiseReport{}));
  EXPECT_EQ(j["change_reference"]["kind"], "previous");
}

TEST(Acceptance, AThermalModelsPredictionIsTheChangeReferenceWhenGiven) {
  // Predicted at the session's temperature: judged against it whatever the
  // previous session's temperature.
  ParameterSet r = result_at(0.5);
  r.value.accel_scale.y() = units::ppm(30);
  ChangeReference ref;
  ref.previous = ImuErrors{};
  ref.previous_temperature_c = 0.0;
  ref.session_temperature_c = 35.2;
  ImuErrors predicted;
  predicted.accel_scale.y() = units::ppm(28);
  ref.predicted = predicted;
  AcceptanceResult a = evaluate_acceptance(default_limits(), r, ref);
  EXPECT_TRUE(a.passed);
  EXPECT_EQ(a.change_reference, ChangeReferenceKind::Model);
  EXPECT_EQ(a.change_reason, "the thermal model at 35.2 degC");
  EXPECT_NEAR(*a.parameters[index_of("accel.scale.y")].change, units::ppm(2), 1e-15);
  predicted.accel_scale.y() = units::ppm(-28);
  ref.predicted = predicted;
  EXPECT_FALSE(evaluate_acceptance(default_limits(), r, ref).passed);
  EXPECT_EQ(json::parse(acceptance_to_json(a, "test", NoiseReport{}))["change_reference"]["kind"], "model");
}

namespace {

AcceptanceLimits with_guard_band(double k) {
  AcceptanceLimits l = default_limits();
  l.guard_band_sigma = k;
  return l;
}

}  // namespace

// gyro.bias.x near its change limit (0.02 deg/h): a change of 0.0155 with a
// 1-sigma of 0.004 meets it at k = 0 (0.0155) and k = 1 (0.0195), not at
// k = 2 (0.0235), where the guard band alone decides the row. The margins
// (0.0005 deg/h and more) are far above rounding.
TEST(Acceptance, GuardBandWidensTheChangeByKSigma) {
  ParameterSet r = result_at(0.5);
  const int x = index_of("gyro.bias.x"), y = index_of("gyro.bias.y"), z = index_of("gyro.bias.z");
  r.value.gyro_bias.x() = units::deg_per_h(0.0155);
  r.sigma->gyro_bias.x() = units::deg_per_h(0.004);
  r.value.gyro_bias.y() = units::deg_per_h(0.025);  // beyond the limit at any k
  r.value.gyro_bias.z() = units::deg_per_h(0.0155);
  r.sigma->gyro_bias.z() = units::deg_per_h(0.012);  // beyond its sigma limit, 0.01
  const ImuErrors previous;
  const AcceptanceResult k0 = evaluate_acceptance(with_guard_band(0), r, previous);
  const AcceptanceResult k1 = evaluate_acceptance(with_guard_band(1), r, previous);
  const AcceptanceResult k2 = evaluate_acceptance(with_guard_band(2), r, previous);
  EXPECT_TRUE(k0.parameters[x].passed);
  EXPECT_FALSE(k0.parameters[x].guard);
  EXPECT_EQ(k0.parameters[x].reason, "ok");
  EXPECT_TRUE(k1.parameters[x].passed);
  EXPECT_NEAR(*k1.parameters[x].guard, units::deg_per_h(0.004), 1e-20);
  EXPECT_EQ(k1.guard_decided_count(), 0);
  const ParamVerdict& v = k2.parameters[x];
  EXPECT_FALSE(v.passed);
  EXPECT_TRUE(v.change_failed);
  EXPECT_FALSE(v.sigma_failed);
  EXPECT_TRUE(v.guard_decided);
  EXPECT_NEAR(*v.guard, units::deg_per_h(0.008), 1e-20);
  EXPECT_EQ(v.reason, "|change| 0.0155 + 2 x 1-sigma 0.004 = 0.0235 exceeds 0.02 deg/h (guard band)");
  // Rows that fail at k = 0 as well are not the guard band's.
  for (const AcceptanceResult* a : {&k0, &k1, &k2}) {
    EXPECT_FALSE(a->parameters[y].passed);
    EXPECT_FALSE(a->parameters[y].guard_decided);
    EXPECT_EQ(a->parameters[y].reason, "change 0.025 exceeds 0.02 deg/h");
    EXPECT_FALSE(a->parameters[z].passed);
    EXPECT_FALSE(a->parameters[z].guard_decided);
  }
  EXPECT_EQ(k0.failed_count(), 2);
  EXPECT_EQ(k1.failed_count(), 2);
  EXPECT_EQ(k2.failed_count(), 3);
  EXPECT_EQ(k2.guard_decided_count(), 1);
  // The sigma limits are not guarded: z's 1-sigma alone fails it at every k.
  EXPECT_EQ(
      k2.parameters[z].reason,
      "1-sigma 0.012 > 0.01 deg/h; |change| 0.0155 + 2 x 1-sigma 0.012 = 0.0395 exceeds 0.02 deg/h (guard "
      "band)");
}

// k = 0 is the judgement without a guard band, down to the document: a
// missing sigma does not reach the change limits, and the acceptance JSON
// has no guard band members.
TEST(Acceptance, GuardBandZeroIsNoGuardBand) {
  ParameterSet r = result_at(0.5);
  r.value.gyro_bias.x() = units::deg_per_h(0.0155);
  const ImuErrors previous;
  const AcceptanceLimits zero = limits_from_json(
      R"({"format": "rinscal-limits/1", "guard_band_sigma": 0,
          "groups": {"gyro_bias": {"max_change": 0.02}}})");
  const AcceptanceLimits none =
      limits_from_json(R"({"format": "rinscal-limits/1", "groups": {"gyro_bias": {"max_change": 0.02}}})");
  EXPECT_EQ(acceptance_to_json(evaluate_acceptance(zero, r, previous), "l", NoiseReport{}),
            acceptance_to_json(evaluate_acceptance(none, r, previous), "l", NoiseReport{}));
  r.sigma.reset();
  EXPECT_TRUE(evaluate_acceptance(zero, r, previous).passed);
  // With a guard band a missing sigma cannot be guarded: the change limit fails.
  AcceptanceLimits two = zero;
  two.guard_band_sigma = 2;
  const ParamVerdict unguarded = evaluate_acceptance(two, r, previous).parameters[index_of("gyro.bias.x")];
  EXPECT_FALSE(unguarded.passed);
  EXPECT_TRUE(unguarded.guard_decided);
  EXPECT_EQ(unguarded.reason, "change 0.0155 deg/h within its limit, but no 1-sigma for the guard band");
}

TEST(Acceptance, JsonNamesTheGuardBandAndTheRowsItDecided) {
  ParameterSet r = result_at(0.5);
  r.value.gyro_bias.x() = units::deg_per_h(0.0155);
  r.sigma->gyro_bias.x() = units::deg_per_h(0.004);
  const AcceptanceResult a = evaluate_acceptance(with_guard_band(2), r, ImuErrors{});
  const json j = json::parse(acceptance_to_json(a, "test", NoiseReport{}));
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["guard_band"]["sigma"].get<double>(), 2.0);
  EXPECT_EQ(j["guard_band"]["decided"], json::array({"gyro.bias.x"}));
  const json& p = j["parameters"][index_of("gyro.bias.x")];
  EXPECT_EQ(p["guard_band"].get<double>(), 0.008);
  EXPECT_EQ(p["guard_band_decided"], true);
  EXPECT_EQ(j["parameters"][index_of("gyro.bias.y")]["guard_band_decided"], false);
  // In a document written without a previous set no change was widened.
  const json none = json::parse(
      acceptance_to_json(evaluate_acceptance(with_guard_band(2), r, std::nullopt), "test", NoiseReport{}));
  EXPECT_TRUE(none["parameters"][index_of("gyro.bias.x")]["guard_band"].is_null());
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

// The reader gives back what a reopened session needs from the writer's
// document: the limits' name, the set compared with (to the user-unit
// decimal's round trip, 1e-12 relative), the noise with its origins and the
// consistency problems.
TEST(Acceptance, JsonReadsBackWhatAReopenedSessionNeeds) {
  ParameterSet r = result_at(0.5);
  ImuErrors previous;
  previous.gyro_bias.x() = units::deg_per_h(0.02);
  previous.accel_scale.y() = units::ppm(-7.5);
  AcceptanceResult a = evaluate_acceptance(default_limits(), r, previous);
  a.consistency_problems = {"gyro noise 3x the configured"};
  NoiseReport noise;
  noise.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.0012);
  noise.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(35);
  noise.gyro_origin = NoiseOrigin::Identified;
  noise.accel_origin = NoiseOrigin::Settings;
  const StoredAcceptance s = acceptance_from_json(acceptance_to_json(a, "strict", noise));
  EXPECT_EQ(s.limits_name, "strict");
  ASSERT_TRUE(s.previous);
  const CalibVector want = previous.to_vector(), got = s.previous->to_vector();
  for (int i = 0; i < kNumCalibParams; ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * std::abs(want[i])) << i;
  ASSERT_TRUE(s.noise);
  EXPECT_NEAR(s.noise->report.gyro_arw_rad_sqrt_s, noise.gyro_arw_rad_sqrt_s,
              1e-12 * noise.gyro_arw_rad_sqrt_s);
  EXPECT_NEAR(s.noise->report.accel_vrw_m_s_sqrt_s, noise.accel_vrw_m_s_sqrt_s,
              1e-12 * noise.accel_vrw_m_s_sqrt_s);
  EXPECT_EQ(s.noise->report.gyro_origin, NoiseOrigin::Identified);
  EXPECT_EQ(s.noise->report.accel_origin, NoiseOrigin::Settings);
  EXPECT_FALSE(s.noise->consistency.ok);
  EXPECT_EQ(s.noise->consistency.problems, a.consistency_problems);

  // Not compared with a previous set, and from before the noise was recorded.
  const StoredAcceptance old = acceptance_from_json(
      R"({"format": "rinscal-acceptance/1", "limits": "default", "compared_with_previous": false})");
  EXPECT_FALSE(old.previous);
  EXPECT_FALSE(old.noise);
  EXPECT_THROW(acceptance_from_json("{not json"), std::runtime_error);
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
