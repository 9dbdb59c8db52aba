#include <gtest/gtest.h>

#include <cmath>

#include "rinscal/math/units.h"
#include "rinscal/nav/thermal.h"

namespace rinscal {
namespace {

TEST(Thermal, CoefficientsGiveTheQuadraticAboutTheReference) {
  ThermalCoefficients c;
  c.reference_c = 20.0;
  c.per_c.gyro_bias.x() = 0.002 * units::deg_per_h(1.0);
  c.per_c2.accel_bias.z() = 0.1 * units::ug(1.0);
  c.per_c.accel_delay_s = 1e-6;
  ImuErrors ref;
  ref.gyro_bias.x() = units::deg_per_h(0.01);
  ref.accel_bias.z() = units::ug(50.0);
  const ImuErrors e = c.at(ref, 50.0);  // 30 degC above the reference
  EXPECT_DOUBLE_EQ(e.gyro_bias.x(), units::deg_per_h(0.01) + 30.0 * 0.002 * units::deg_per_h(1.0));
  EXPECT_DOUBLE_EQ(e.accel_bias.z(), units::ug(50.0) + 900.0 * 0.1 * units::ug(1.0));
  EXPECT_DOUBLE_EQ(e.accel_delay_s, 30e-6);
  EXPECT_EQ(c.at(ref, 20.0), ref);
  EXPECT_FALSE(c.is_zero());
  EXPECT_TRUE(ThermalCoefficients{}.is_zero());
}

// A 30-minute ramp from 15 to 30 degC at 1000 Hz: the slope is the ramp's
// 30 degC/h, the mean its midpoint, whatever the time offset of the log.
TEST(Thermal, SessionTemperatureOfARampIsItsSlopeAndMidpoint) {
  SessionTemperatureAccumulator acc;
  const double t0 = 1.0e5;  // a log stamped with time of day
  for (int k = 0; k <= 1800000; ++k) {
    const double t = k * 1e-3;
    acc.add(t0 + t, 15.0 + 15.0 * t / 1800.0);
  }
  acc.add(t0 + 2000.0, std::nan(""));  // a sample without a reading is no sample
  const SessionTemperature s = acc.result();
  EXPECT_EQ(s.samples, 1800001u);
  EXPECT_NEAR(s.mean_c, 22.5, 1e-9);
  EXPECT_NEAR(s.rate_c_per_h, 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.min_c, 15.0);
  EXPECT_DOUBLE_EQ(s.max_c, 30.0);
  EXPECT_DOUBLE_EQ(s.span_c(), 15.0);
  EXPECT_FALSE(SessionTemperatureAccumulator{}.result().known());
}

}  // namespace
}  // namespace rinscal
