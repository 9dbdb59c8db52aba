#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "rinscal/calibration/unit_history.h"

using namespace rinscal;

namespace {

bool has(const ControlChart& c, int point, ControlRule rule) {
  for (const ControlViolation& v : c.violations)
    if (v.point == point && v.rule == rule) return true;
  return false;
}

bool individuals(ControlRule rule) { return rule != ControlRule::EwmaBeyondLimit; }

// n sessions a day apart, every parameter drawn around 1e-4 with its own
// stated sigma (the estimate's), shifted by shift sigmas from session
// shiftFrom (0-based) on: parameter shifted alone, or all when it is -1.
std::vector<UnitSession> sessions(std::mt19937_64& rng, int n, int shiftFrom, double shift,
                                  const CalibVector& sigma, int shifted = -1) {
  std::normal_distribution<double> gauss;
  std::vector<UnitSession> out;
  for (int i = 0; i < n; ++i) {
    CalibVector x;
    for (int p = 0; p < kNumCalibParams; ++p)
      x[p] = 1e-4 + sigma[p] * (gauss(rng) + (i >= shiftFrom && (shifted < 0 || p == shifted) ? shift : 0.0));
    UnitSession s;
    s.label = std::to_string(i + 1);
    s.time_s = 86400.0 * i;
    s.estimate.value = ImuErrors::from_vector(x);
    s.estimate.sigma = ImuErrors::from_vector(sigma);
    s.accepted = true;
    out.push_back(std::move(s));
  }
  return out;
}

CalibVector sigmas() {
  CalibVector sigma;
  for (int p = 0; p < kNumCalibParams; ++p) sigma[p] = 1e-6 * (p + 1);
  return sigma;
}

// Half-width of a 3-sigma binomial band on a rate p over n trials.
double band(double p, double n) { return 3.0 * std::sqrt(p * (1.0 - p) / n); }

}  // namespace

// The limits are the closed forms over the first 8 values; the EWMA is its
// recursion; points after the baseline do not move them. The sessions' own
// sigma (0.5) is below the moving-range sigma, which sets the chart.
TEST(ControlChart, LimitsFromThePhaseOneBaseline) {
  const std::vector<double> x = {1, 3, 2, 4, 2, 3, 1, 2, 100, 2};
  const ControlChart c = control_chart(x, std::vector<double>(x.size(), 0.5));
  ASSERT_TRUE(c.has_limits());
  EXPECT_EQ(c.baseline, 8);
  EXPECT_DOUBLE_EQ(c.center, 18.0 / 8.0);
  // Moving ranges 2 1 2 2 1 2 1: mean 11/7.
  EXPECT_DOUBLE_EQ(c.moving_range_sigma, 11.0 / 7.0 / 1.128);
  EXPECT_DOUBLE_EQ(c.stated_sigma, 0.5);
  EXPECT_DOUBLE_EQ(c.sigma, c.moving_range_sigma);
  EXPECT_DOUBLE_EQ(c.ucl, c.center + 3.0 * c.sigma);
  EXPECT_DOUBLE_EQ(c.lcl, c.center - 3.0 * c.sigma);
  ASSERT_EQ(c.ewma.size(), x.size());
  double z = c.center;
  for (std::size_t i = 0; i < x.size(); ++i) {
    z = 0.2 * x[i] + 0.8 * z;
    const double half = 3.0 * c.sigma * std::sqrt(0.2 / 1.8 * (1.0 - std::pow(0.8, 2.0 * (i + 1))));
    EXPECT_NEAR(c.ewma[i], z, 1e-12);
    EXPECT_NEAR(c.ewma_ucl[i], c.center + half, 1e-12);
    EXPECT_NEAR(c.ewma_lcl[i], c.center - half, 1e-12);
  }
  EXPECT_TRUE(has(c, 8, ControlRule::Beyond3Sigma));
  EXPECT_TRUE(has(c, 8, ControlRule::EwmaBeyondLimit));
  EXPECT_FALSE(has(c, 9, ControlRule::Beyond3Sigma));
}

// The floor: sessions' sigmas above their scatter set the chart's sigma, the
// RMS of the baseline's sigmas (the points after it do not count), so a
// point 3 moving-range sigmas out but within 3 stated sigmas is no alarm.
TEST(ControlChart, TheSessionsOwnSigmaIsTheFloor) {
  const std::vector<double> x = {1, 3, 2, 4, 2, 3, 1, 2, 7, 2};
  std::vector<double> s = {2, 2, 2, 2, 4, 4, 4, 4, 100, 100};
  const ControlChart c = control_chart(x, s);
  ASSERT_TRUE(c.has_limits());
  EXPECT_DOUBLE_EQ(c.moving_range_sigma, 11.0 / 7.0 / 1.128);
  EXPECT_DOUBLE_EQ(c.stated_sigma, std::sqrt((4 * 4.0 + 4 * 16.0) / 8.0));
  EXPECT_DOUBLE_EQ(c.sigma, c.stated_sigma);
  EXPECT_DOUBLE_EQ(c.ucl, c.center + 3.0 * c.stated_sigma);
  // 7 is 4.75 above the centre: 3.4 moving-range sigmas, 1.5 stated ones.
  EXPECT_FALSE(has(c, 8, ControlRule::Beyond3Sigma));
  EXPECT_TRUE(has(control_chart(x, std::vector<double>(x.size(), 0.5)), 8, ControlRule::Beyond3Sigma));
}

TEST(ControlChart, NoLimitsBeforeEightPointsOrWithoutScatterOrSigma) {
  const ControlChart seven = control_chart({1, 2, 3, 4, 5, 6, 100}, std::vector<double>(7, 1.0));
  EXPECT_FALSE(seven.has_limits());
  EXPECT_TRUE(seven.violations.empty());
  EXPECT_TRUE(seven.ewma.empty());
  EXPECT_EQ(seven.values.size(), 7u);
  const std::vector<double> flat = {5, 5, 5, 5, 5, 5, 5, 5, 6};
  const ControlChart none = control_chart(flat, std::vector<double>(flat.size(), 0.0));
  EXPECT_FALSE(none.has_limits());
  EXPECT_TRUE(none.violations.empty());
  // Without scatter but with a sigma, the sigma sets the limits.
  const ControlChart stated = control_chart(flat, std::vector<double>(flat.size(), 0.25));
  ASSERT_TRUE(stated.has_limits());
  EXPECT_DOUBLE_EQ(stated.sigma, 0.25);
  EXPECT_TRUE(has(stated, 8, ControlRule::Beyond3Sigma));
}

// Each rule on a series made to break it alone, on centre 0 and sigma 1, at
// the point that completes the pattern.
TEST(ControlChart, EachRuleIsNamedAtThePointThatCompletesIt) {
  const auto only = [](const std::vector<double>& x, int point, ControlRule rule) {
    const ControlChart c = control_chart(x, 0.0, 1.0);
    bool others = false;
    for (const ControlViolation& v : c.violations)
      others |= v.rule != ControlRule::EwmaBeyondLimit && !(v.point == point && v.rule == rule);
    EXPECT_TRUE(has(c, point, rule)) << control_rule_text(rule);
    EXPECT_FALSE(others) << control_rule_text(rule);
  };
  only({0.5, -0.5, -3.2, 0.5}, 2, ControlRule::Beyond3Sigma);
  only({0.5, 2.5, 0.0, 2.4, -0.5}, 3, ControlRule::TwoOfThreeBeyond2Sigma);
  only({-1.5, -1.2, 0.5, -1.1, -1.8, 0.5}, 4, ControlRule::FourOfFiveBeyond1Sigma);
  only({0.1, 0.3, 0.2, 0.4, 0.1, 0.3, 0.2, 0.5, -0.1}, 7, ControlRule::EightOnOneSide);
  only({-0.9, -0.6, -0.3, 0.1, 0.2, 0.6, 0.0}, 5, ControlRule::SixTrending);
  // Two beyond 2 sigma on opposite sides break nothing; the point beyond is
  // the pattern's last.
  EXPECT_TRUE(control_chart({2.5, -2.5, 0.0}, 0.0, 1.0).violations.empty());
  EXPECT_FALSE(has(control_chart({2.5, 2.5, 0.0}, 0.0, 1.0), 2, ControlRule::TwoOfThreeBeyond2Sigma));
  // A shift of 1.4 sigma, the points alternately 0.5 sigma either side of
  // it: no individuals rule is broken in 7 points; the EWMA sees it.
  const ControlChart d = control_chart({1.9, 0.9, 1.9, 0.9, 1.9, 0.9, 1.9}, 0.0, 1.0);
  EXPECT_TRUE(has(d, 6, ControlRule::EwmaBeyondLimit));
  for (const ControlViolation& v : d.violations) EXPECT_EQ(v.rule, ControlRule::EwmaBeyondLimit);
}

// The rules' design: with the centre and sigma known, each rule's expected
// count of false alarms per point is a closed form (p1, p2, p3 the normal
// tails beyond 1, 2, 3 sigma): rule 1, 2 p3 = 0.27 %; 2 of 3, 2 p2 (1 -
// (1 - p2)^2); 4 of 5, 2 p1 (4 p1^3 (1 - p1) + p1^4); 8 on one side, 2 /
// 2^8; 6 trending, 2 / 6!. Over 20000 series of 20 points the mean count per
// series must be its expectation within 4 standard errors of that mean (the
// series are independent; the points of one are not, so the error is the
// series' own scatter, not a binomial one): a wrong window or side in a rule
// moves its count by far more.
TEST(ControlChart, FalseAlarmsOnKnownLimitsAreTheRulesClosedForms) {
  const double p1 = 0.5 * std::erfc(1.0 / std::sqrt(2.0)), p2 = 0.5 * std::erfc(2.0 / std::sqrt(2.0)),
               p3 = 0.5 * std::erfc(3.0 / std::sqrt(2.0));
  const int n = 20, series = 20000;
  // Per point, and the points of a series where a rule's window fits.
  const double perPoint[5] = {2 * p3, 2 * p2 * (1 - (1 - p2) * (1 - p2)),
                              2 * p1 * (4 * std::pow(p1, 3) * (1 - p1) + std::pow(p1, 4)), 2.0 / 256.0,
                              2.0 / 720.0};
  const int window[5] = {1, 3, 5, 8, 6};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss;
  double sum[kNumControlRules] = {}, sum2[kNumControlRules] = {};
  int alarmed = 0;
  for (int s = 0; s < series; ++s) {
    std::vector<double> x(n);
    for (double& xi : x) xi = gauss(rng);
    int count[kNumControlRules] = {};
    const ControlChart c = control_chart(x, 0.0, 1.0);
    alarmed += !c.violations.empty();
    for (const ControlViolation& v : c.violations) ++count[static_cast<int>(v.rule)];
    for (int r = 0; r < kNumControlRules; ++r) {
      sum[r] += count[r];
      sum2[r] += count[r] * count[r];
    }
  }
  for (int r = 0; r < 5; ++r) {
    const double mean = sum[r] / series, sd = std::sqrt(sum2[r] / series - mean * mean);
    const double expected = perPoint[r] * (n - window[r] + 1);
    EXPECT_NEAR(mean, expected, 4.0 * sd / std::sqrt(series))
        << control_rule_text(static_cast<ControlRule>(r));
    std::printf("known limits, %-36s %.5f false alarms per point (closed form %.5f)\n",
                control_rule_text(static_cast<ControlRule>(r)), sum[r] / series / (n - window[r] + 1),
                perPoint[r]);
  }
  std::printf("known limits, %-36s %.5f false alarms per point (simulated)\n",
              control_rule_text(ControlRule::EwmaBeyondLimit), sum[5] / series / n);
  std::printf("known limits, any rule in %.2f %% of 20-point series (simulated)\n", 100.0 * alarmed / series);
}

// The chart as the unit history draws it, limits from the first 8 sessions:
// a bias step of 5 of its sigma after session 8 is flagged by the
// individuals chart at session 9 or 10. One unit's 20 sessions, every
// parameter drawn with the sigma its estimate states, accel.bias.x stepped;
// then the rate over 1000 units with every parameter stepped (30000
// series). The estimated limits miss it sometimes: with known ones rule 1
// alone misses both sessions with probability P(z < -2)^2 = 0.05 %; with 8
// sessions' limits the rate simulated once over 10^6 series is 0.93 %, and
// 30000 series must give it within its 3-sigma binomial band.
TEST(ControlChart, AFiveSigmaStepAfterEightSessionsIsFlaggedAtTheNinthOrTenth) {
  const CalibVector sigma = sigmas();
  const auto flaggedAtTheStep = [](const ControlChart& c) {
    for (const ControlViolation& v : c.violations)
      if (individuals(v.rule) && (v.point == 8 || v.point == 9)) return true;
    return false;
  };
  std::mt19937_64 rng(33);
  int biasX = 0;
  while (std::string(calib_param_names()[biasX]) != "accel.bias.x") ++biasX;
  const UnitHistory one = unit_history(sessions(rng, 20, 8, 5.0, sigma, biasX));
  ASSERT_EQ(one.charted.size(), 20u);
  ASSERT_TRUE(one.charts[biasX].has_limits());
  EXPECT_TRUE(flaggedAtTheStep(one.charts[biasX]));
  int missed = 0, total = 0;
  for (int s = 0; s < 1000; ++s) {
    const UnitHistory h = unit_history(sessions(rng, 20, 8, 5.0, sigma));
    for (const ControlChart& c : h.charts) {
      missed += !flaggedAtTheStep(c);
      ++total;
    }
  }
  std::printf("5-sigma step after 8 sessions: missed at sessions 9 and 10 in %d of %d series (%.2f %%)\n",
              missed, total, 100.0 * missed / total);
  EXPECT_NEAR(static_cast<double>(missed) / total, 0.0095, band(0.0095, total));
}

// 20 unshifted sessions, limits from the first 8 with the sessions' sigma
// their floor: the share of series with at least one violation, per rule and
// of all, against the rates simulated once over 3 x 10^6 series
// (docs/control-charts.md), each within the 3-sigma binomial band of 30000
// independent series (1000 units of 30 parameters). The floor keeps the
// limits from being narrower than the scatter, so rule 1 (3.6 %) alarms less
// often than with known limits (5.3 % of 20-point series); 8 on one side
// (9.0 %) is what it was, since it sees only the centre, which 8 sessions
// give to 0.35 sigma. Then per unit, its 30 parameters independent: the
// share with a flag somewhere is 1 - (1 - 21.5 %)^30 = 99.9 %, and the share
// with rule 1 at the newest session 8.7 % (simulated over 10^5 units), both
// within the 3-sigma binomial band of 1000 units.
TEST(ControlChart, FalseAlarmsOnTwentyUnshiftedSessionsMatchTheDesign) {
  // Share of 20-session series with the rule broken at least once.
  const double design[kNumControlRules + 1] = {0.0356, 0.0355, 0.0703, 0.0901, 0.0358, 0.0631, 0.2153};
  const double unitFlagged = 1.0 - std::pow(1.0 - design[kNumControlRules], kNumCalibParams),
               unitNewestBeyond3Sigma = 0.0869;
  const CalibVector sigma = sigmas();
  std::mt19937_64 rng(20);
  int any[kNumControlRules + 1] = {};
  int total = 0, units = 0, flaggedUnits = 0, newestBeyond3Sigma = 0;
  for (int s = 0; s < 1000; ++s) {
    const UnitHistory h = unit_history(sessions(rng, 20, 20, 0.0, sigma));
    bool unitBroken = false, unitNewest = false;
    for (const ControlChart& c : h.charts) {
      bool broken[kNumControlRules + 1] = {};
      for (const ControlViolation& v : c.violations) {
        broken[static_cast<int>(v.rule)] = broken[kNumControlRules] = true;
        unitNewest |= v.point == 19 && v.rule == ControlRule::Beyond3Sigma;
      }
      for (int r = 0; r <= kNumControlRules; ++r) any[r] += broken[r];
      unitBroken |= broken[kNumControlRules];
      ++total;
    }
    ++units;
    flaggedUnits += unitBroken;
    newestBeyond3Sigma += unitNewest;
  }
  for (int r = 0; r <= kNumControlRules; ++r) {
    const char* name = r < kNumControlRules ? control_rule_text(static_cast<ControlRule>(r)) : "any rule";
    const double rate = static_cast<double>(any[r]) / total;
    std::printf("20 unshifted sessions, %-36s in %.2f %% of series (design %.2f %%)\n", name, 100.0 * rate,
                100.0 * design[r]);
    EXPECT_NEAR(rate, design[r], band(design[r], total)) << name;
  }
  const double flagged = static_cast<double>(flaggedUnits) / units,
               newest = static_cast<double>(newestBeyond3Sigma) / units;
  std::printf("20 unshifted sessions, units of 30 parameters flagged somewhere: %.2f %% (design %.2f %%)\n",
              100.0 * flagged, 100.0 * unitFlagged);
  std::printf("20 unshifted sessions, units with rule 1 at the newest session: %.2f %% (design %.2f %%)\n",
              100.0 * newest, 100.0 * unitNewestBeyond3Sigma);
  EXPECT_NEAR(flagged, unitFlagged, band(unitFlagged, units));
  EXPECT_NEAR(newest, unitNewestBeyond3Sigma, band(unitNewestBeyond3Sigma, units));
}
