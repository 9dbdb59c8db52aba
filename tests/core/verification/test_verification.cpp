#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "default_calibration.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/verification/verifier.h"

using namespace rinscal;

namespace {

// The CTest version of the shipped verification scenario: its first hour at
// 100 Hz (the 4-hour 200 Hz log is the bench's, rinscal-bench verify).
Scenario one_hour_verification() {
  Scenario sc = verification_scenario();
  sc.rate_hz = 100.0;
  sc.duration_s = 3600.0;
  sc.path = truncated(sc.path, sc.duration_s);
  return sc;
}

// Both navigations over one stream of the simulation, as the batch job runs them.
Verification verify(const Scenario& sc, const ImuErrors& params, const VerificationSettings& settings) {
  Verifier verifier(simulated_header(sc), params, settings);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) verifier.push(s);
  return verifier.finish();
}

void print(const char* what, const VerificationResult& r) {
  const VerificationSummary& s = r.summary;
  std::printf(
      "%-14s drift %.4f nmi/h (predicted RMS %.4f), max %.0f m, final %.0f m, final heading %.1f arcsec\n",
      what, units::to_nmi_per_h(s.drift_m_s), units::to_nmi_per_h(s.predicted_drift_m_s),
      s.max_position_error_m, s.final_position_error_m, units::to_arcsec(s.final_heading_error_rad));
}

// The noise-limited expectation is the covariance prediction: the 9-state
// navigation error covariance after the fine alignment, propagated with the
// sensors' ARW and VRW alone (FreeNavigation). The radial error of a 2-D
// Gaussian exceeds 3x its RMS with probability exp(-9 r^2 / (2 s^2)) <=
// exp(-4.5) = 1 % (equal axes: 1e-4), and the drift, a weighted mean of
// r(t)/t, is bounded likewise: so 3x the predicted RMS drift.
constexpr double kNoiseBound = 3.0;

TEST(Verification, RepeatedCycleExpandsToTheModulationSequence) {
  const Scenario sc = verification_scenario();
  // 14 whole 960 s cycles of 16 positions from 600 s fit before 14400 s.
  ASSERT_EQ(sc.path.steps.size(), 14u * 16u);
  EXPECT_EQ(sc.path.steps.front().start_s, 600.0);
  EXPECT_EQ(sc.path.steps.back().start_s, 600.0 + 13 * 960.0 + 15 * 60.0);
  EXPECT_TRUE(validate(sc.path, default_gimbal_limits(), sc.duration_s).empty());
  // Each cycle turns both axes back to where they started.
  const auto [outer, inner] = gimbal_angles_after(sc.path, 16);
  EXPECT_EQ(outer, 0.0);
  EXPECT_EQ(inner, 0.0);
}

TEST(Verification, TruthCompensationDriftsWithinTheNoiseAndUncompensatedIsTenTimesWorse) {
  const Scenario sc = one_hour_verification();
  const Verification r = verify(sc, sc.truth, test::declared(sc));
  ASSERT_TRUE(r.compensated.ok) << r.compensated.error;
  ASSERT_TRUE(r.uncompensated.ok) << r.uncompensated.error;
  EXPECT_EQ(r.samples, 360000u);  // 1 h at 100 Hz
  EXPECT_DOUBLE_EQ(r.duration_s, 3600.0);
  print("truth", r.compensated);
  print("uncompensated", r.uncompensated);
  const VerificationSummary& c = r.compensated.summary;
  EXPECT_TRUE(r.compensated.attitude_from_log);
  EXPECT_NEAR(c.navigation_s, 3600.0 - r.compensated.alignment_s, 2.0);
  EXPECT_GT(c.predicted_drift_m_s, 0.0);
  EXPECT_LE(c.drift_m_s, kNoiseBound * c.predicted_drift_m_s);
  EXPECT_LE(c.max_position_error_m, kNoiseBound * c.predicted_final_radial_rms_m * 1.5);
  EXPECT_GE(r.uncompensated.summary.drift_m_s, 10.0 * c.drift_m_s);
  EXPECT_GE(r.uncompensated.summary.drift_m_s, 10.0 * kNoiseBound * c.predicted_drift_m_s);
  // The heading within 3 sigma of the covariance.
  EXPECT_LE(std::abs(c.final_heading_error_rad),
            3.0 * r.compensated.series.back().predicted_heading_sigma_rad);
}

TEST(Verification, CalibratedEstimateDriftsWithinTheNoise) {
  // Calibrate the default 30-minute session (at 200 Hz, as test_calibrator),
  // then verify with that estimate.
  const CalibrationResult calibration = test::calibrate_default_session_at_200hz();
  ASSERT_TRUE(calibration.ok) << calibration.error;

  const Scenario sc = one_hour_verification();
  const Verification r = verify(sc, calibration.estimate, test::declared(sc));
  ASSERT_TRUE(r.compensated.ok) << r.compensated.error;
  print("calibrated", r.compensated);
  EXPECT_LE(r.compensated.summary.drift_m_s, kNoiseBound * r.compensated.summary.predicted_drift_m_s);
  EXPECT_GE(r.uncompensated.summary.drift_m_s, 10.0 * r.compensated.summary.drift_m_s);
}

TEST(Verification, TheExpectationRestsOnTheNoiseTheDwellShows) {
  // A unit three times noisier than the defaults, without the pulse
  // quantization that at 100 Hz hides the gyros' white noise: the Allan
  // deviation of the 600 s initial dwell gives the noise of the prediction
  // (about 600 independent 1 s clusters: a few percent; bound 15 %), and the
  // truth then drifts within the bound. Held at the default noise, the
  // expectation is about three times smaller (the alignment's heading error,
  // which dominates it, scales with the ARW) and the same unit fails it.
  Scenario sc = one_hour_verification();
  sc.sensors.gyro_arw_rad_sqrt_s *= 3.0;
  sc.sensors.accel_vrw_m_s_sqrt_s *= 3.0;
  sc.sensors.gyro_quantum_rad = sc.sensors.accel_quantum_m_s = 0.0;
  const Verification id = verify(sc, sc.truth, {});  // the defaults: identified
  ASSERT_TRUE(id.compensated.ok) << id.compensated.error;
  print("identified", id.compensated);
  const NoiseReport& n = id.compensated.noise;
  EXPECT_EQ(n.gyro_origin, NoiseOrigin::Identified);
  EXPECT_EQ(n.accel_origin, NoiseOrigin::Identified);
  EXPECT_NEAR(n.gyro_arw_rad_sqrt_s / sc.sensors.gyro_arw_rad_sqrt_s, 1.0, 0.15);
  EXPECT_NEAR(n.accel_vrw_m_s_sqrt_s / sc.sensors.accel_vrw_m_s_sqrt_s, 1.0, 0.15);
  const VerificationSummary& c = id.compensated.summary;
  EXPECT_LE(c.drift_m_s, kNoiseBound * c.predicted_drift_m_s);

  VerificationSettings defaults;
  defaults.identify_noise = false;
  const Verification fixed = verify(sc, sc.truth, defaults);
  ASSERT_TRUE(fixed.compensated.ok) << fixed.compensated.error;
  print("default noise", fixed.compensated);
  EXPECT_EQ(fixed.compensated.noise.gyro_origin, NoiseOrigin::Defaults);
  const double ratio = c.predicted_drift_m_s / fixed.compensated.summary.predicted_drift_m_s;
  std::printf("expectation with the identified noise / with the defaults: %.2f\n", ratio);
  EXPECT_GT(ratio, 2.0);
  EXPECT_LT(ratio, 4.0);
  EXPECT_GT(fixed.compensated.summary.drift_m_s, kNoiseBound * fixed.compensated.summary.predicted_drift_m_s);
}

TEST(Verification, LogsItCannotNavigateSayWhy) {
  Scenario sc = one_hour_verification();
  sc.duration_s = 700.0;  // the dwell only: nothing after the alignment
  sc.path.steps.clear();
  sc.path.end_s = sc.duration_s;
  FreeNavigation still(sc.site, sc.rate_hz, sc.truth, {});
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) still.push(s);
  const VerificationResult r = still.finish();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("never leaves its initial static dwell"), std::string::npos) << r.error;

  FreeNavigation gap(sc.site, sc.rate_hz, sc.truth, {});
  Simulator sim2(sc);
  for (int k = 0; sim2.next(s); ++k)
    if (k != 5000) gap.push(s);
  EXPECT_NE(gap.finish().error.find("gap of 0.010 s after t = 50.000 s"), std::string::npos);
}

}  // namespace

namespace {

// A unit whose parameters follow its temperature, from the simulated one
// whose truth does not: each increment compensated with the truth (the
// rate and force the unit felt, to 1e-12 relative, imu.h) and put through
// the error model at the sample's temperature. Only linear terms follow
// the temperature here (and the delay), so the forward model is exact (the
// delay to first order, as Compensation undoes it).
ThermalModel thermal_truth(const ImuErrors& truth_at_reference) {
  ThermalModel m;
  m.coefficients.reference_c = 20.0;
  m.at_reference = truth_at_reference;
  m.at_reference.accel_delay_s = 5e-5;  // not the simulated unit's: the unit here is p(T)
  ImuErrors& c1 = m.coefficients.per_c;
  c1.gyro_bias = Vec3(2.0, -1.5, 1.0) * units::deg_per_h(1e-3);
  c1.gyro_scale = Vec3(0.5, -0.3, 0.4) * 1e-6;
  c1.accel_bias = Vec3(-2.0, 1.0, 3.0) * units::ug(1.0);
  c1.accel_scale = Vec3(1.0, 0.5, -0.5) * 1e-6;
  m.coefficients.per_c2.accel_bias = Vec3(0.05, 0.0, -0.05) * units::ug(1.0);
  m.coefficients.per_c.accel_delay_s = 2e-6;  // 80 us over the 40 degC
  m.min_c = 10.0;
  m.max_c = 50.0;
  return m;
}

Verification verify_thermal_unit(const Scenario& sc, const ThermalModel& unit, double from_c, double to_c,
                                 const std::function<Verifier(const LogHeader&)>& make) {
  Verifier verifier = make(simulated_header(sc));
  Simulator sim(sc);
  const Compensation truth(sc.truth);
  const double dt = 1.0 / sc.rate_hz;
  ImuSample s;
  while (sim.next(s)) {
    s.temperature_c = from_c + (to_c - from_c) * s.t_s / sc.duration_s;
    Vec3 dtheta, dv;
    truth.apply(s.dtheta_rad, s.dv_m_s, dt, dtheta, dv);
    const ImuErrors p = unit.at(s.temperature_c);
    const Vec3 w = dtheta / dt, f = dv / dt;
    s.dtheta_rad = measured_rate(p, w) * dt;
    s.dv_m_s = measured_force(p, f - p.accel_delay_s * f.cross(w), w) * dt;  // the delay to first order
    verifier.push(s);
  }
  return verifier.finish();
}

}  // namespace

// The parameters of a thermal model follow each sample's temperature: a unit
// heating from 10 to 50 degC, verified with its own thermal model, navigates
// as the unit at one temperature does with its truth (the same compensated
// increments to 1e-12, so the same errors to a millimetre), and better than
// with the parameters at the session's mean temperature.
TEST(Verification, ThermalModelFollowsTheTemperatureSampleBySample) {
  Scenario sc = one_hour_verification();
  sc.duration_s = 1200.0;
  sc.path = truncated(sc.path, sc.duration_s);
  const VerificationSettings vs = test::declared(sc);
  const ThermalModel unit = thermal_truth(sc.truth);
  const Verification reference = verify(sc, sc.truth, vs);
  const Verification thermal =
      verify_thermal_unit(sc, unit, 10.0, 50.0, [&](const LogHeader& h) { return Verifier(h, unit, vs); });
  const Verification at_mean = verify_thermal_unit(
      sc, unit, 10.0, 50.0, [&](const LogHeader& h) { return Verifier(h, unit.at(30.0), vs); });
  ASSERT_TRUE(thermal.compensated.ok) << thermal.compensated.error;
  ASSERT_TRUE(at_mean.compensated.ok) << at_mean.compensated.error;
  print("one temperature", reference.compensated);
  print("thermal model", thermal.compensated);
  print("at the mean", at_mean.compensated);
  EXPECT_TRUE(thermal.thermal);
  EXPECT_FALSE(at_mean.thermal);
  EXPECT_EQ(thermal.temperature.samples, thermal.samples);
  EXPECT_NEAR(thermal.temperature.mean_c, 30.0, 0.01);
  EXPECT_NEAR(thermal.temperature.rate_c_per_h, 40.0 / 1200.0 * 3600.0, 1e-6);
  ASSERT_EQ(thermal.compensated.series.size(), reference.compensated.series.size());
  double worst_m = 0.0;
  for (std::size_t i = 0; i < thermal.compensated.series.size(); ++i)
    worst_m = std::max(worst_m, (thermal.compensated.series[i].position_error_m -
                                 reference.compensated.series[i].position_error_m)
                                    .norm());
  std::printf("largest position difference from the unit at one temperature: %.2g m\n", worst_m);
  EXPECT_LT(worst_m, 1e-3);
  EXPECT_GT(at_mean.compensated.summary.max_position_error_m,
            2.0 * thermal.compensated.summary.max_position_error_m);
}

// A log without a temperature navigates with the model at its reference
// temperature, and says it had none.
TEST(Verification, ThermalModelOfALogWithoutTemperatureStaysAtTheReference) {
  Scenario sc = one_hour_verification();
  sc.duration_s = 700.0;
  sc.path = truncated(sc.path, sc.duration_s);
  const VerificationSettings vs = test::declared(sc);
  const ThermalModel unit = thermal_truth(sc.truth);
  Verifier thermal(simulated_header(sc), unit, vs);  // no temperature in the simulated samples
  Verifier reference(simulated_header(sc), unit.at_reference, vs);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) {
    thermal.push(s);
    reference.push(s);
  }
  const Verification a = thermal.finish(), b = reference.finish();
  EXPECT_FALSE(a.temperature.known());
  ASSERT_TRUE(a.compensated.ok) << a.compensated.error;
  EXPECT_EQ(a.compensated.summary.drift_m_s, b.compensated.summary.drift_m_s);
}
