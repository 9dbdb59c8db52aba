// The simulator's temperature (rinscal-scenario/1 "temperature" and
// "thermal"): each effect against its closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "rinscal/io/document/embedded.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/simulation/simulator.h"

using namespace rinscal;

namespace {

std::vector<ImuSample> run(const Scenario& sc) {
  Simulator sim(sc);
  std::vector<ImuSample> out(sim.sample_count());
  for (auto& s : out) EXPECT_TRUE(sim.next(s));
  return out;
}

// Noise-free, unquantised, on a base at rest in ENU, 200 Hz: what the
// temperature adds is all that differs from the plain run.
Scenario static_scenario(double duration_s) {
  Scenario sc;
  sc.site = {units::deg(39.7), units::deg(116.3), 50.0};
  sc.rate_hz = 200.0;
  sc.duration_s = duration_s;
  sc.path.end_s = duration_s;
  return sc;
}

// A ramp whose corners fall inside sample intervals (the 200 Hz samples end
// at multiples of 5 ms), so that the quadrature must split there.
const TemperatureProfile kRamp = TemperatureProfile::ramp(-10.0, 30.0, 100.0025, 400.0025);

// The integral of T(t) - T_ref over [0, t] for kRamp.
double ramp_integral(double t, double reference_c) {
  const TemperatureProfile& p = kRamp;
  const double before = std::min(t, p.start_s);
  const double during = std::clamp(t - p.start_s, 0.0, p.end_s - p.start_s);
  const double after = std::max(t - p.end_s, 0.0);
  const double slope = (p.end_c - p.start_c) / (p.end_s - p.start_s);
  return (p.start_c - reference_c) * before + (p.start_c - reference_c) * during +
         0.5 * slope * during * during + (p.end_c - reference_c) * after;
}

std::string parse_error(const nlohmann::json& j) {
  try {
    scenario_from_json(j.dump());
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(TemperatureProfile, ValuesRatesAndChangesFollowTheirClosedForms) {
  const TemperatureProfile none;
  EXPECT_TRUE(std::isnan(none.temperature_c(10.0)));
  EXPECT_EQ(TemperatureProfile::constant(-40.0).temperature_c(123.0), -40.0);
  EXPECT_EQ(TemperatureProfile::constant(-40.0).rate_c_per_s(123.0), 0.0);
  EXPECT_EQ(kRamp.temperature_c(0.0), -10.0);
  EXPECT_EQ(kRamp.temperature_c(500.0), 30.0);
  EXPECT_DOUBLE_EQ(kRamp.temperature_c(250.0025), 10.0);
  EXPECT_DOUBLE_EQ(kRamp.rate_c_per_s(250.0), 40.0 / 300.0);
  EXPECT_EQ(kRamp.rate_c_per_s(50.0), 0.0);
  EXPECT_EQ(kRamp.rate_c_per_s(450.0), 0.0);
  EXPECT_EQ(kRamp.corners(), (std::vector<double>{100.0025, 400.0025}));
  // T = end + (start - end) exp(-t / tau), dT/dt = -(start - end) / tau exp(-t / tau).
  const TemperatureProfile w = TemperatureProfile::warm_up(20.0, 36.0, 600.0);
  EXPECT_EQ(w.temperature_c(0.0), 20.0);
  EXPECT_DOUBLE_EQ(w.temperature_c(600.0), 36.0 - 16.0 * std::exp(-1.0));
  EXPECT_DOUBLE_EQ(w.rate_c_per_s(600.0), 16.0 / 600.0 * std::exp(-1.0));
  EXPECT_DOUBLE_EQ(w.change_c(0.0, 1800.0), 16.0 * (1.0 - std::exp(-3.0)));
  EXPECT_EQ(w.temperature_c(-1.0), 20.0);  // before power-on
}

TEST(ThermalSimulation, ConstantTemperatureIsThePlainScenarioWithTheTruthAtThatTemperature) {
  // The example's whole thermal truth (every parameter, c1 and c2, and the
  // dT/dt term, which a constant temperature leaves at 0), with the noise
  // and quantisation on and rotations of both axes (Table 2 to 300 s):
  // the same increments. Both evaluate the same at() on the same numbers,
  // so "to rounding" is in fact bit for bit.
  Scenario thermal = at_plateau(thermal_example_scenario(), -20.0);
  thermal.rate_hz = 100.0;
  thermal.duration_s = 300.0;
  Scenario plain = thermal;
  plain.truth = thermal.thermal.at(thermal.truth, -20.0);
  plain.thermal = ThermalCoefficients{};
  const std::vector<ImuSample> a = run(thermal), b = run(plain);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differing += a[i].dtheta_rad != b[i].dtheta_rad || a[i].dv_m_s != b[i].dv_m_s;
    ASSERT_EQ(a[i].temperature_c, -20.0);
  }
  EXPECT_EQ(differing, 0u);
  // And the plateau is not the reference: the truth there differs.
  EXPECT_NE(plain.truth.accel_bias, thermal_example_scenario().truth.accel_bias);
}

TEST(ThermalSimulation, GyroBiasOnARampAddsItsIntegralToEveryIncrement) {
  // Only c1 of the gyro bias: each angle increment less the plain one is
  //   c1 * integral of (T(t) - T_ref) over the sample's interval,
  // whose closed form is ramp_integral(). The increments carry the Earth
  // rate (w_ie dt = 4e-7 rad); their differences keep its round-off, a few
  // 1e-23 rad: 1e-19 rad is 5e-11 of the thermal part of a sample (2e-9
  // rad), and a quadrature across a corner without a split would be off by
  // 4e-7 of it.
  Scenario plain = static_scenario(500.0);
  plain.temperature = kRamp;
  Scenario warm = plain;
  warm.thermal.reference_c = 5.0;
  const Vec3 c1 = units::deg_per_h(1.0) * Vec3(0.002, -0.0015, 0.0025);
  warm.thermal.per_c.gyro_bias = c1;
  const std::vector<ImuSample> a = run(warm), b = run(plain);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double t1 = a[i].t_s, t0 = t1 - 1.0 / warm.rate_hz;
    const Vec3 expected = c1 * (ramp_integral(t1, 5.0) - ramp_integral(t0, 5.0));
    const Vec3 err = (a[i].dtheta_rad - b[i].dtheta_rad) - expected;
    worst = std::max(worst, err.cwiseAbs().maxCoeff());
    ASSERT_LT(err.cwiseAbs().maxCoeff(), 1e-19) << "sample at " << t1 << " s";
    ASSERT_EQ(a[i].dv_m_s, b[i].dv_m_s);
    ASSERT_EQ(a[i].temperature_c, kRamp.temperature_c(t1));  // the profile at the sample's end
  }
  std::printf("gyro bias c1 on a ramp: increments within %.2g rad of the closed form\n", worst);
}

TEST(ThermalSimulation, AccelBiasOnAWarmUpAddsItsIntegral) {
  // c1 of the accelerometer bias on the warm-up: the summed velocity
  // increment less the plain one is
  //   c1 [(end - T_ref) D + (start - end) tau (1 - exp(-D / tau))].
  // Two Gauss-Legendre nodes integrate the exponential over 5 ms to
  // (dt / tau)^4 / 4320 relative, 1e-19; what remains is the summation
  // of 1e5 increments of gravity's size (5e-2 m/s) in long double.
  Scenario plain = static_scenario(500.0);
  plain.temperature = TemperatureProfile::warm_up(20.0, 36.0, 150.0);
  Scenario warm = plain;
  const Vec3 c1 = units::ug(1.0) * Vec3(12.0, -8.0, 15.0);
  warm.thermal.per_c.accel_bias = c1;
  const std::vector<ImuSample> a = run(warm), b = run(plain);
  long double sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) sum[k] += a[i].dv_m_s[k] - b[i].dv_m_s[k];
  const double D = warm.duration_s, tau = 150.0;
  const double integral = (36.0 - 20.0) * D + (20.0 - 36.0) * tau * (1.0 - std::exp(-D / tau));
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(static_cast<double>(sum[k]), c1[k] * integral, 1e-10 * std::abs(c1[k] * integral)) << k;
}

TEST(ThermalSimulation, RateTermShiftsTheGyroBiasByKTimesTheSlope) {
  // Only the dT/dt term k: over the ramp the bias is k * slope, outside it
  // 0; a sample across a corner gets k times its share of the change.
  Scenario plain = static_scenario(500.0);
  plain.temperature = kRamp;
  Scenario warm = plain;
  const Vec3 k = units::deg_per_h(60.0) * Vec3(0.005, -0.004, 0.006);  // deg/h per degC/min
  warm.thermal.gyro_bias_per_c_per_s = k;
  const std::vector<ImuSample> a = run(warm), b = run(plain);
  const double dt = 1.0 / warm.rate_hz, slope = 40.0 / 300.0;
  long double sum[3] = {0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double t1 = a[i].t_s, t0 = t1 - dt;
    const Vec3 shift = (a[i].dtheta_rad - b[i].dtheta_rad) / dt;
    for (int j = 0; j < 3; ++j) sum[j] += a[i].dtheta_rad[j] - b[i].dtheta_rad[j];
    const bool inside = t0 >= kRamp.start_s && t1 <= kRamp.end_s;
    const bool outside = t1 <= kRamp.start_s || t0 >= kRamp.end_s;
    // 1e-10 of the shift (0.04 deg/h): the change of temperature over a
    // sample, 7e-4 degC, is a difference of temperatures near 10 degC, good
    // to 5e-12 of itself.
    if (inside) {
      ASSERT_LT((shift - k * slope).norm(), 1e-10 * (k * slope).norm()) << t1;
    }
    if (outside) {
      ASSERT_LT(shift.norm(), 1e-10 * (k * slope).norm()) << t1;
    }
  }
  // The whole session: k (T_end - T_start).
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(static_cast<double>(sum[j]), k[j] * 40.0, 1e-9 * std::abs(k[j] * 40.0));
}

TEST(ThermalSimulation, PathGrownLiveKeepsTheRampsCorners) {
  // The emulator appends each gimbal command when it arrives; the
  // quadrature's splits are then rebuilt and must keep the ramp's corners:
  // bit for bit the samples of the path given up front.
  Scenario full = thermal_example_scenario();
  full.rate_hz = 100.0;
  full.duration_s = 460.0;
  full.temperature = kRamp;
  full.path.steps.resize(4);  // Table 2's first four, from 180 s to 455 s
  // Unquantised: a pulse output would hide a difference in its remainder.
  full.sensors.gyro_quantum_rad = full.sensors.accel_quantum_m_s = 0.0;
  Scenario live = full;
  live.path.steps.clear();
  Simulator a(full), b(live);
  std::size_t next_step = 0, differing = 0;
  ImuSample sa, sb;
  while (a.next(sa)) {
    while (next_step < full.path.steps.size() && full.path.steps[next_step].start_s <= b.time_s())
      ASSERT_TRUE(b.append_step(full.path.steps[next_step++]));
    ASSERT_TRUE(b.next(sb));
    differing +=
        sa.dtheta_rad != sb.dtheta_rad || sa.dv_m_s != sb.dv_m_s || sa.temperature_c != sb.temperature_c;
  }
  EXPECT_EQ(next_step, 4u);
  EXPECT_EQ(differing, 0u);
}

TEST(ThermalSimulation, WithoutATemperatureTheSamplesCarryNoneAndAThermalTruthIsRefused) {
  Scenario sc = static_scenario(1.0);
  for (const ImuSample& s : run(sc)) ASSERT_TRUE(std::isnan(s.temperature_c));
  sc.thermal.per_c.gyro_bias.x() = 1e-9;
  EXPECT_THROW(Simulator{sc}, std::invalid_argument);
  sc.temperature = TemperatureProfile::constant(20.0);
  sc.thermal.per_c.outer_lever_arm.x() = 1e-6;
  EXPECT_THROW(Simulator{sc}, std::invalid_argument);
}

TEST(ThermalScenario, SectionsAreReadInTheirUnitsAndErrorsNameTheField) {
  const nlohmann::json plain =
      nlohmann::json::parse(std::string(embedded_resource("scenarios/default.json")));
  EXPECT_FALSE(scenario_from_json(plain.dump()).temperature.known());
  EXPECT_FALSE(simulated_header(default_scenario()).has_temperature);  // its logs as before
  EXPECT_TRUE(simulated_header(thermal_example_scenario()).has_temperature);
  const nlohmann::json example =
      nlohmann::json::parse(std::string(embedded_resource("scenarios/thermal-example.json")));
  const Scenario ex = thermal_example_scenario();
  EXPECT_EQ(ex.temperature.kind, TemperatureProfile::Kind::WarmUp);
  EXPECT_EQ(ex.temperature.end_c, 36.0);
  EXPECT_EQ(ex.thermal.reference_c, 20.0);
  // 0.002 deg/h/degC, 12 ug/degC, 0.006 ppm/degC^2, 0.005 deg/h per degC/min (= 0.3 deg/h per degC/s).
  EXPECT_DOUBLE_EQ(ex.thermal.per_c.gyro_bias.x(), units::deg_per_h(0.002));
  EXPECT_DOUBLE_EQ(ex.thermal.per_c.accel_bias.x(), units::ug(12.0));
  EXPECT_DOUBLE_EQ(ex.thermal.per_c2.accel_scale.x(), units::ppm(0.006));
  EXPECT_DOUBLE_EQ(ex.thermal.gyro_bias_per_c_per_s.x(), units::deg_per_h(0.3));
  EXPECT_EQ(ex.truth.accel_bias, scenario_from_json(plain.dump()).truth.accel_bias);
  nlohmann::json no_c2 = example;
  no_c2["thermal"].erase("per_c2");
  EXPECT_EQ(scenario_from_json(no_c2.dump()).thermal.per_c2, ImuErrors{});
  nlohmann::json ramp = plain;
  ramp["temperature"] = {
      {"profile", "ramp"}, {"start_c", -10}, {"end_c", 30}, {"start_s", 60}, {"end_s", 300}};
  const TemperatureProfile r = scenario_from_json(ramp.dump()).temperature;
  EXPECT_EQ(r.kind, TemperatureProfile::Kind::Ramp);
  EXPECT_EQ(r.start_s, 60.0);
  EXPECT_EQ(r.end_c, 30.0);

  const auto temperature_error = [&](const nlohmann::json& section) {
    nlohmann::json bad = plain;
    bad["temperature"] = section;
    return parse_error(bad);
  };
  EXPECT_EQ(temperature_error({{"c", 20}}), "temperature: missing field \"profile\"");
  EXPECT_EQ(temperature_error({{"profile", "sine"}}),
            "temperature.profile: expected \"constant\", \"ramp\" or \"warm_up\"");
  EXPECT_EQ(temperature_error({{"profile", "constant"}}), "temperature: missing field \"c\"");
  EXPECT_EQ(temperature_error({{"profile", "constant"}, {"c", 20}, {"tau_s", 5}}),
            "temperature.tau_s: unknown field (expected profile, c)");
  EXPECT_EQ(temperature_error({{"profile", "constant"}, {"c", 300}}),
            "temperature.c: must lie within -100 to 200 degC");
  EXPECT_EQ(
      temperature_error({{"profile", "ramp"}, {"start_c", 0}, {"end_c", 10}, {"start_s", 50}, {"end_s", 50}}),
      "temperature.end_s: must be after start_s");
  EXPECT_EQ(temperature_error({{"profile", "warm_up"}, {"start_c", 0}, {"end_c", 10}, {"tau_s", 0}}),
            "temperature.tau_s: must be positive");
  EXPECT_EQ(temperature_error({{"profile", "warm_up"}, {"start_c", "0"}, {"end_c", 10}, {"tau_s", 5}}),
            "temperature.start_c: expected a finite number");

  nlohmann::json orphan = example;
  orphan.erase("temperature");
  EXPECT_EQ(parse_error(orphan),
            "thermal: needs a \"temperature\" section, the profile the parameters follow");
  const auto thermal_error = [&](const auto& edit) {
    nlohmann::json bad = example;
    edit(bad["thermal"]);
    return parse_error(bad);
  };
  using J = nlohmann::json;
  EXPECT_EQ(thermal_error([](J& t) { t.erase("reference_c"); }), "thermal: missing field \"reference_c\"");
  EXPECT_EQ(
      thermal_error([](J& t) { t["per_c1"] = t["per_c"]; }),
      "thermal.per_c1: unknown field (expected reference_c, per_c, per_c2, gyro_bias_dph_per_c_per_min)");
  EXPECT_EQ(thermal_error([](J& t) { t.erase("per_c"); }), "thermal: missing field \"per_c\"");
  EXPECT_EQ(thermal_error([](J& t) { t["per_c"]["gyro"].erase("bias_dph"); }),
            "thermal.per_c.gyro.bias_dph: missing");
  EXPECT_EQ(thermal_error([](J& t) {
              t["per_c2"]["accel"]["bias_ppm"] = J::array({1, 2, 3});
            }),
            "thermal.per_c2.accel.bias_ppm: unknown field");
  EXPECT_EQ(thermal_error([](J& t) {
              t["per_c"]["outer_lever_arm_mm"] = J::array({0.1, 0, 0});
            }),
            "thermal.per_c.outer_lever_arm_mm: must be zero (the simulator holds the outer lever arm fixed)");
  EXPECT_EQ(thermal_error([](J& t) {
              t["per_c"]["timing"] = {{"accel_delay_us", 1}};
            }),
            "thermal.per_c.timing: the simulated accelerometer delay does not follow temperature");
  EXPECT_EQ(thermal_error([](J& t) {
              t["gyro_bias_dph_per_c_per_min"] = J::array({1, 2});
            }),
            "thermal.gyro_bias_dph_per_c_per_min: expected an array of 3 finite numbers (x, y, z)");
}
