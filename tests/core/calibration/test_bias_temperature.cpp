// The biases' temperature coefficients (filter states 40-45; docs/filter.md,
// "Bias temperature") on simulated warm-ups with a known truth.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulator.h"

namespace rinscal {
namespace {

// A short session (the first steps of the default path, 200 Hz) warming up
// by `rise_c` with the truth's biases following the temperature.
Scenario warm_up(double rise_c) {
  Scenario sc = default_scenario();
  sc.rate_hz = 200.0;
  sc.duration_s = 600.0;
  sc.path.steps.resize(6);
  sc.path.end_s = 600.0;
  // end + (start - end) exp(-t / tau): +rise_c at the end of the session.
  const double tau = 300.0, start = 20.0;
  sc.temperature =
      TemperatureProfile::warm_up(start, start + rise_c / (1.0 - std::exp(-sc.duration_s / tau)), tau);
  sc.thermal.reference_c = 25.0;
  sc.thermal.per_c.gyro_bias = units::deg_per_h(1.0) * Vec3(0.004, -0.006, 0.003);
  sc.thermal.per_c.accel_bias = units::ug(1.0) * Vec3(30.0, -20.0, 25.0);
  return sc;
}

CalibrationResult calibrate(const Scenario& sc, bool states) {
  CalibrationSettings cs;
  cs.rounds = 2;
  cs.check_model = false;
  cs.filter.filter_rate_hz = 50.0;
  cs.filter.estimate_bias_temperature = states;
  Calibrator cal(sc.site, cs);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  return cal.run();
}

TEST(BiasTemperature, WarmUpRecoversTheCoefficientsWithinThreeSigma) {
  // 15 degC of warm-up over 600 s. The biases the run reports are those at
  // its reference, the session's mean temperature: the truth's at that
  // temperature. Each coefficient and each bias within 3 sigma; a
  // coefficient whose sigma is above half its prior is said so in the
  // warnings rather than judged.
  const Scenario sc = warm_up(15.0);
  const CalibrationResult r = calibrate(sc, true);
  ASSERT_TRUE(r.ok) << r.error;
  const BiasTemperatureResult& b = r.bias_temperature;
  ASSERT_TRUE(b.estimated);
  EXPECT_NEAR(r.temperature.span_c(), 15.0, 0.1);
  EXPECT_NEAR(b.coefficients.reference_c, r.temperature.mean_c, 1e-9);
  const ImuErrors at_mean = sc.thermal.at(sc.truth, b.coefficients.reference_c);
  for (int i = 0; i < 3; ++i) {
    const double zg =
        (b.coefficients.per_c.gyro_bias[i] - sc.thermal.per_c.gyro_bias[i]) / b.sigma_per_c.gyro_bias[i];
    const double za =
        (b.coefficients.per_c.accel_bias[i] - sc.thermal.per_c.accel_bias[i]) / b.sigma_per_c.accel_bias[i];
    std::printf(
        "axis %d: gyro k %.5f (truth %.5f, sigma %.5f deg/h/degC, z %+.2f), accel k %.2f (truth %.2f, "
        "sigma %.2f ug/degC, z %+.2f)\n",
        i, units::to_deg_per_h(b.coefficients.per_c.gyro_bias[i]),
        units::to_deg_per_h(sc.thermal.per_c.gyro_bias[i]), units::to_deg_per_h(b.sigma_per_c.gyro_bias[i]),
        zg, units::to_ug(b.coefficients.per_c.accel_bias[i]), units::to_ug(sc.thermal.per_c.accel_bias[i]),
        units::to_ug(b.sigma_per_c.accel_bias[i]), za);
    if (b.determined[i]) {
      EXPECT_LT(std::abs(zg), 3.0) << "gyro " << i;
    }
    if (b.determined[3 + i]) {
      EXPECT_LT(std::abs(za), 3.0) << "accel " << i;
    }
    EXPECT_LT(std::abs(r.estimate.gyro_bias[i] - at_mean.gyro_bias[i]), 3.0 * r.sigma.gyro_bias[i]) << i;
    EXPECT_LT(std::abs(r.estimate.accel_bias[i] - at_mean.accel_bias[i]), 3.0 * r.sigma.accel_bias[i]) << i;
  }
  int undetermined = 0;
  for (bool d : b.determined) undetermined += !d;
  int said = 0;
  for (const std::string& w : r.warnings) said += w.find("not determined by the data") != std::string::npos;
  EXPECT_EQ(said, undetermined);
}

TEST(BiasTemperature, TooSmallATemperatureSpanIsSaidAndLeavesTheStatesOut) {
  // 0.5 degC: the coefficients would be meaningless, so they are not estimated.
  Scenario sc = warm_up(0.5);
  sc.duration_s = sc.path.end_s = 200.0;
  sc.path.steps.resize(2);
  const CalibrationResult r = calibrate(sc, true);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.bias_temperature.estimated);
  bool said = false;
  for (const std::string& w : r.warnings)
    said = said || w.find("not observable and not estimated") != std::string::npos;
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace rinscal
