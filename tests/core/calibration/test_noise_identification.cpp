// The calibrator's use of the Allan deviation (rinscal/calibration/noise_identification.h):
// dwells found from the data, the fallback without them, and the consistency
// check of a run's noise and innovations.
#include <gtest/gtest.h>

#include <random>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/calibration/noise_identification.h"
#include "rinscal/math/units.h"

using namespace rinscal;

namespace {

// 100 Hz: static, or turning about z at rate_deg_s, for seconds_s; white
// rate noise arw (rad/sqrt(s)) and specific-force noise vrw (m/s^2/sqrt(Hz)).
void append(SampleStore& s, double seconds_s, double rate_deg_s, double arw, double vrw,
            std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 0.01;
  double t = s.size() == 0 ? 0.0 : s.back().t_s;
  for (int k = 0; k < static_cast<int>(seconds_s / dt + 0.5); ++k) {
    ImuSample x;
    t += dt;
    x.t_s = t;
    x.dtheta_rad =
        Vec3(n(rng), n(rng), n(rng)) * arw * std::sqrt(dt) + Vec3(0, 0, units::kDeg * rate_deg_s * dt);
    x.dv_m_s = Vec3(n(rng), n(rng), n(rng)) * vrw * std::sqrt(dt) + Vec3(0, 0, units::kG0 * dt);
    s.push(x);
  }
}

}  // namespace

TEST(NoiseIdentification, DwellsAreTheStillRunsOfTheDataLessTheirSettling) {
  std::mt19937_64 rng(7);
  SampleStore s;
  const double arw = units::deg_per_sqrt_h(0.0005), vrw = units::ug_per_sqrt_hz(20);
  append(s, 30, 0, arw, vrw, rng);  // [0, 30]
  append(s, 5, 10, arw, vrw, rng);  // turning
  append(s, 8, 0, arw, vrw, rng);   // 8 s still: 6 s after settling, too short
  append(s, 2, 10, arw, vrw, rng);
  append(s, 40, 0, arw, vrw, rng);  // [45, 85]
  const auto d = static_dwells(s, s.size(), CalibrationSettings{}.static_rate_threshold_rad_s);
  ASSERT_EQ(d.size(), 2u);
  // Window edges (0.1 s) and the 1 s of settling: within one window of the truth.
  EXPECT_NEAR(d[0].t0_s, 1.0, 0.11);
  EXPECT_NEAR(d[0].t1_s, 29.0, 0.11);
  EXPECT_NEAR(d[1].t0_s, 46.0, 0.11);
  EXPECT_NEAR(d[1].t1_s, 84.0, 0.11);
}

TEST(NoiseIdentification, NoDwellMeansNothingIdentifiedAndSaysWhy) {
  std::mt19937_64 rng(8);
  SampleStore s;
  for (int k = 0; k < 6; ++k) {
    append(s, 8, 0, units::deg_per_sqrt_h(0.0005), units::ug_per_sqrt_hz(20), rng);
    append(s, 2, 10, units::deg_per_sqrt_h(0.0005), units::ug_per_sqrt_hz(20), rng);
  }
  const NoiseIdentification id =
      identify_noise(s, s.size(), CalibrationSettings{}.static_rate_threshold_rad_s);
  EXPECT_TRUE(id.dwells.empty());
  EXPECT_FALSE(id.gyro_usable || id.accel_usable);
  EXPECT_EQ(id.reason, "no static dwell of at least 10 s in the data to identify the noise from");
  EXPECT_FALSE(shows_more_noise(id, 0, 0.0));
}

TEST(NoiseIdentification, WhiteNoiseOfTwoDwellsIsIdentifiedAndUsable) {
  std::mt19937_64 rng(9);
  SampleStore s;
  const double arw = units::deg_per_sqrt_h(0.0015), vrw = units::ug_per_sqrt_hz(60);
  append(s, 600, 0, arw, vrw, rng);
  append(s, 9, 10, arw, vrw, rng);
  append(s, 600, 0, arw, vrw, rng);
  const NoiseIdentification id =
      identify_noise(s, s.size(), CalibrationSettings{}.static_rate_threshold_rad_s);
  ASSERT_EQ(id.dwells.size(), 2u);
  EXPECT_TRUE(id.gyro_usable);
  EXPECT_TRUE(id.accel_usable);
  // 1196 s at 100 Hz: the white noise to about 1 % (1-sigma); 5 % is 5 sigma.
  EXPECT_NEAR(id.gyro_arw_rad_sqrt_s / arw, 1.0, 0.05);
  EXPECT_NEAR(id.accel_vrw_m_s_sqrt_s / vrw, 1.0, 0.05);
  EXPECT_TRUE(shows_more_noise(id, 0, 0.7 * arw));
  EXPECT_FALSE(shows_more_noise(id, 0, arw));
}

TEST(NoiseIdentification, ConsistencyFailsOnNoiseTheFilterUnderstatesAndOnLargeInnovations) {
  NoiseIdentification id;
  id.dwells = {{0.0, 600.0}};
  const double arw = units::deg_per_sqrt_h(0.0005), vrw = units::ug_per_sqrt_hz(20);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    id.terms[a].white.value = a < 3 ? arw : 3.0 * vrw;  // accelerometers three times the filter's
    id.terms[a].white.sigma = 0.01 * id.terms[a].white.value;
  }
  const std::vector<PassNis> consistent = {{0.9, 0.05}, {1.0, 0.01}};
  const Consistency c = check_consistency(id, arw, vrw, consistent, 1e-4, 1e-3);
  ASSERT_EQ(c.problems.size(), 3u);
  EXPECT_FALSE(c.ok);
  EXPECT_EQ(c.problems[0].rfind("accelerometer x: the data show white noise 60", 0), 0u) << c.problems[0];
  // The same noise in the filter, and innovations of a consistent filter: no problem.
  EXPECT_TRUE(check_consistency(id, arw, 3.0 * vrw, consistent, 1e-4, 1e-3).ok);
  // 2 per velocity row: innovations sqrt(2) times larger than predicted,
  // though the mean over all six rows (1.0) would pass; the measurement
  // noise that would hold them, 1e-4 sqrt(2) m/s.
  const Consistency nis = check_consistency(id, arw, 3.0 * vrw, {{0.9, 0.05}, {2.0, 0.0}}, 1e-4, 1e-3);
  ASSERT_EQ(nis.problems.size(), 1u);
  EXPECT_EQ(
      nis.problems[0],
      "pass 2: the velocity innovations are 1.4 times larger than the filter predicts (NIS 2.00 per row, at "
      "most 1.5): the base moves more than measurement.velocity_sigma_m_s (0.0001 m/s) allows; it needs at "
      "least 0.00014 m/s");
  const Consistency position = check_consistency(id, arw, 3.0 * vrw, {{0.5, 4.0}}, 1e-4, 1e-3);
  ASSERT_EQ(position.problems.size(), 1u);
  EXPECT_EQ(position.problems[0].rfind("pass 1: the position innovations are 2.0 times larger", 0), 0u)
      << position.problems[0];
  EXPECT_NE(
      position.problems[0].find("measurement.position_sigma_m (0.001 m) allows; it needs at least 0.002 m"),
      std::string::npos)
      << position.problems[0];
}

TEST(NoiseIdentification, AFitThatMissesTheCurveKnowsItsWhiteNoiseByTheRootOfItsMisfitLess) {
  NoiseIdentification id;
  id.dwells = {{0.0, 100.0}};
  const double f = units::deg_per_sqrt_h(0.0005);
  NoiseTerms& t = id.terms[0];
  t.white.value = 4.0 * f;
  t.white.sigma = 0.2 * f;
  // A fit that describes the curve: 4 f - 2 (0.2 f) = 3.6 f above 1.25 f.
  t.chi2_per_dof = 1.0;
  EXPECT_DOUBLE_EQ(white_noise_sigma(t), 0.2 * f);
  EXPECT_TRUE(shows_more_noise(id, 0, f));
  // Misfit 9: the sigma 3 times the fit's, 4 f - 2 (0.6 f) = 2.8 f, still above 2 f.
  t.chi2_per_dof = 9.0;
  EXPECT_NEAR(white_noise_sigma(t), 0.6 * f, 1e-15 * f);
  EXPECT_TRUE(shows_more_noise(id, 0, f));
  // Misfit 36: 4 f - 2 (1.2 f) = 1.6 f, not beyond doubt above 2 f.
  t.chi2_per_dof = 36.0;
  EXPECT_FALSE(shows_more_noise(id, 0, f));
  const Consistency c = check_consistency(id, f, 1.0, {}, 1e-4, 1e-3);
  EXPECT_TRUE(c.ok);
  t.chi2_per_dof = 9.0;
  const Consistency poor = check_consistency(id, f, 1.0, {}, 1e-4, 1e-3);
  ASSERT_EQ(poor.problems.size(), 1u);
  EXPECT_EQ(
      poor.problems[0].rfind(
          "gyro x: the data show white noise 0.002 +- 0.0003 deg/sqrt(h), above the filter's 0.0005", 0),
      0u)
      << poor.problems[0];
}

TEST(NoiseIdentification, ResolveNoiseFollowsThePrecedence) {
  std::mt19937_64 rng(10);
  SampleStore s;
  const double arw = units::deg_per_sqrt_h(0.0015), vrw = units::ug_per_sqrt_hz(60);
  append(s, 600, 0, arw, vrw, rng);
  const NoiseIdentification id =
      identify_noise(s, s.size(), CalibrationSettings{}.static_rate_threshold_rad_s);
  ASSERT_TRUE(id.usable());
  CalibrationSettings settings;  // the defaults, identified from the data
  NoiseReport n = resolve_noise(settings, id);
  EXPECT_EQ(n.gyro_origin, NoiseOrigin::Identified);
  EXPECT_EQ(n.accel_origin, NoiseOrigin::Identified);
  EXPECT_EQ(n.gyro_arw_rad_sqrt_s, id.gyro_arw_rad_sqrt_s);
  EXPECT_EQ(n.accel_vrw_m_s_sqrt_s, id.accel_vrw_m_s_sqrt_s);
  // Without dwells: the configured noise, still Defaults.
  n = resolve_noise(settings, NoiseIdentification{});
  EXPECT_EQ(n.gyro_origin, NoiseOrigin::Defaults);
  EXPECT_EQ(n.gyro_arw_rad_sqrt_s, settings.filter.gyro_arw_rad_sqrt_s);
  // The unit's declaration and the settings win over the data.
  for (NoiseOrigin above : {NoiseOrigin::Unit, NoiseOrigin::Settings}) {
    settings.noise_origin = above;
    settings.filter.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.001);
    n = resolve_noise(settings, id);
    EXPECT_EQ(n.gyro_origin, above);
    EXPECT_EQ(n.accel_origin, above);
    EXPECT_EQ(n.gyro_arw_rad_sqrt_s, units::deg_per_sqrt_h(0.001));
  }
  // Gyro noise the data show beyond doubt to be larger without pinning it
  // down: a calibration takes it (conservative), a verification does not.
  settings = CalibrationSettings{};
  NoiseIdentification unpinned = id;
  unpinned.gyro_usable = false;
  EXPECT_EQ(resolve_noise(settings, unpinned).gyro_origin, NoiseOrigin::Identified);
  n = resolve_noise(settings, unpinned, UnpinnedNoise::Ignored);
  EXPECT_EQ(n.gyro_origin, NoiseOrigin::Defaults);
  EXPECT_EQ(n.gyro_arw_rad_sqrt_s, settings.filter.gyro_arw_rad_sqrt_s);
  EXPECT_EQ(n.accel_origin, NoiseOrigin::Identified);
  // --noise defaults: not identified.
  settings.identify_noise = false;
  EXPECT_EQ(resolve_noise(settings, id).accel_origin, NoiseOrigin::Defaults);
}
