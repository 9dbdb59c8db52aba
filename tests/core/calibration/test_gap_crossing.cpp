#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/calibration/gap_crossing.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/math/units.h"
#include "rinscal/nav/sample_gap.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/verification/free_navigation.h"

using namespace rinscal;

namespace {

// Samples at the given times, every one at rest (no increments).
std::vector<ImuSample> at_times(const std::vector<double>& t_s) {
  std::vector<ImuSample> out(t_s.size());
  for (std::size_t k = 0; k < t_s.size(); ++k) out[k].t_s = t_s[k];
  return out;
}

// 4 Hz: the interval 0.25 s and the gap threshold 0.375 s are exact in
// binary, and so are the time stamps below.
constexpr double kBoundaryRateHz = 4.0, kBoundaryDt = 0.25;
// A step of exactly 1.5 intervals (0.25 -> 0.625), then one of 1.5 intervals
// and 4 units in the last place (0.625 -> 1 + 2^-52).
const std::vector<double> kBoundaryTimes = {0.0, 0.25, 0.625, std::nextafter(1.0, 2.0)};

}  // namespace

TEST(GapRule, AStepOverOneAndAHalfIntervalsIsAGap) {
  const double dt = 0.005;
  EXPECT_FALSE(is_gap(dt, dt));
  EXPECT_FALSE(is_gap(1.5 * dt, dt));
  EXPECT_TRUE(is_gap(std::nextafter(1.5 * dt, 1.0), dt));
  EXPECT_TRUE(is_gap(2.0 * dt, dt));  // one dropped sample
}

TEST(GapRule, LogReadersCalibratorAndFreeNavigationShareTheBoundary) {
  const std::vector<ImuSample> samples = at_times(kBoundaryTimes);
  const std::vector<LogGap> gaps = find_gaps(samples, kBoundaryRateHz);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].after_t_s, 0.625);

  SampleStore store;
  for (const ImuSample& s : samples) store.push(s);
  EXPECT_EQ(gap_before_s(store, 0, kBoundaryDt), 0.0);
  EXPECT_EQ(gap_before_s(store, 1, kBoundaryDt), 0.0);
  EXPECT_EQ(gap_before_s(store, 2, kBoundaryDt), 0.0);
  EXPECT_EQ(gap_before_s(store, 3, kBoundaryDt), kBoundaryTimes[3] - 0.625 - kBoundaryDt);

  const auto free_navigation_error = [](std::size_t n) {
    FreeNavigation nav(default_scenario().site, kBoundaryRateHz, ImuErrors{}, VerificationSettings{});
    const std::vector<ImuSample> s = at_times(kBoundaryTimes);
    for (std::size_t k = 0; k < n; ++k) nav.push(s[k]);
    return nav.finish().error;
  };
  EXPECT_EQ(free_navigation_error(3).rfind("gap of", 0), std::string::npos) << free_navigation_error(3);
  EXPECT_EQ(free_navigation_error(4).rfind("gap of 0.125 s after t = 0.625 s", 0), 0u)
      << free_navigation_error(4);
}

namespace {

// The first 300 s of the default session at 200 Hz: a dwell to 180 s, the
// first turn, a dwell, and the second turn (180 deg of the outer axis, from
// 270 s).
class GapCrossingTest : public ::testing::Test {
 protected:
  static constexpr double kDt = 0.005;

  void SetUp() override {
    sc_ = default_scenario();
    sc_.rate_hz = 200.0;
    sc_.duration_s = 300.0;
    sc_.path.steps.resize(2);
    sc_.path.end_s = 300.0;
    Simulator sim(sc_);
    all_.resize(sim.sample_count());
    for (ImuSample& s : all_) sim.next(s);
  }

  // The session without the samples in (t0, t1], with or without encoders.
  void drop(double t0_s, double t1_s, bool encoders = true) {
    for (ImuSample s : all_) {
      if (!encoders) s.outer_rad = s.inner_rad = std::numeric_limits<double>::quiet_NaN();
      if (!(s.t_s > t0_s && s.t_s <= t1_s)) store_.push(s);
    }
  }

  std::size_t first_after(double t_s) const {
    std::size_t k = 0;
    while (store_[k].t_s <= t_s) ++k;
    return k;
  }

  // A forward filter aligned on the first 10 s.
  CalibrationFilter aligned_filter() const {
    const FilterSettings fs = default_filter_settings();
    const DwellAlignment a = align_on_dwell(store_, 0, 2000, kDt, sc_.site, ImuErrors{}, fs);
    return CalibrationFilter(fs, sc_.site, a.nav, ImuErrors{}, a.level_sigma_rad, a.heading_sigma_rad,
                             TimeDirection::Forward);
  }

  static double angle_rad(const Mat3& C) { return rotvec_from_dcm(C).norm(); }
  static double attitude_variance(const CalibrationFilter& f) {
    return f.covariance().diagonal().segment<3>(idx::ATT).sum();
  }

  Scenario sc_;
  std::vector<ImuSample> all_;
  SampleStore store_;
};

}  // namespace

TEST_F(GapCrossingTest, DroppedSamplesAreFilledAndTheFilterRunsOnAsWithoutTheGap) {
  // Two samples missing at 50 s: filled with increments between their
  // neighbours, the filter after the gap is where the complete data take it:
  // the velocity within 1e-4 m/s, where skipping the two samples' gravity
  // would leave it 0.1 m/s off.
  drop(50.0, 50.0125);
  SampleStore complete;
  for (const ImuSample& s : all_) complete.push(s);
  const std::size_t after = first_after(50.0);
  ASSERT_NEAR(gap_before_s(store_, after, kDt), 2 * kDt, 1e-12);
  CalibrationFilter gappy = aligned_filter(), whole = aligned_filter();
  for (std::size_t k = 2000; k < after; ++k) {
    ASSERT_TRUE(gappy.process(store_[k].dtheta_rad, store_[k].dv_m_s, kDt));
    ASSERT_TRUE(whole.process(complete[k].dtheta_rad, complete[k].dv_m_s, kDt));
  }
  ASSERT_EQ(cross_gap(gappy, store_, after, kDt), GapCrossing::Interpolated);
  for (std::size_t k = after; k < after + 3; ++k)
    ASSERT_TRUE(whole.process(complete[k].dtheta_rad, complete[k].dv_m_s, kDt));
  ASSERT_TRUE(gappy.process(store_[after].dtheta_rad, store_[after].dv_m_s, kDt));
  EXPECT_LT((gappy.nav().v_n - whole.nav().v_n).norm(), 1e-4);
}

TEST_F(GapCrossingTest, AGapInATurnIsCrossedWithTheEncodersRotation) {
  // 2 s missing in the middle of the second turn (274-276 s, 40 deg).
  drop(274.0, 276.0);
  const std::size_t after = first_after(274.0);
  ASSERT_NEAR(gap_before_s(store_, after, kDt), 2.0, 1e-9);
  CalibrationFilter f = aligned_filter();
  const Mat3 C_before = f.nav().C_n_I();
  const double variance_before = attitude_variance(f);
  ASSERT_EQ(cross_gap(f, store_, after, kDt), GapCrossing::Encoders);
  const ImuSample a = store_[after - 1], b = store_[after];
  const Mat3 turned = dcm_b_I(a.outer_rad, a.inner_rad).transpose() * dcm_b_I(b.outer_rad, b.inner_rad);
  EXPECT_GT(angle_rad(turned), units::deg(30.0));
  // The turn, and the Earth rate over 2 s (1.5e-4 rad) on top.
  EXPECT_LT(angle_rad(turned.transpose() * C_before.transpose() * f.nav().C_n_I()), 2e-4);
  // The encoders' 20 arcsec go into the covariance.
  EXPECT_GT(attitude_variance(f) - variance_before, std::pow(units::arcsec(20.0), 2));
}

TEST_F(GapCrossingTest, WithoutEncodersAGapIsCrossedAssumingRest) {
  drop(100.0, 100.5, false);
  const std::size_t after = first_after(100.0);
  CalibrationFilter f = aligned_filter();
  const Mat3 C_before = f.nav().C_n_I();
  ASSERT_EQ(cross_gap(f, store_, after, kDt), GapCrossing::AssumingRest);
  // Only the Earth rate over 0.5 s turns the attitude.
  EXPECT_LT(angle_rad(C_before.transpose() * f.nav().C_n_I()), 1e-4);
}
