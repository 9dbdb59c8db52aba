#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rinscal/calibration/unit_history.h"

using namespace rinscal;

namespace {

// Index of a parameter by name.
int param(const char* name) {
  const auto& names = calib_param_names();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (std::string(names[i]) == name) return i;
  ADD_FAILURE() << name;
  return 0;
}

UnitSession session(double t, const CalibVector& value, const CalibVector& sigma, bool accepted) {
  UnitSession s;
  s.label = std::to_string(static_cast<int>(t));
  s.time_s = t;
  s.estimate.value = ImuErrors::from_vector(value);
  s.estimate.sigma = ImuErrors::from_vector(sigma);
  s.accepted = accepted;
  return s;
}

}  // namespace

// Four accepted sessions with x = 1, 2, 3, 4 (given out of order) and one
// rejected far away: mean 2.5, sd sqrt(5/3) (n - 1), the sigma's RMS.
TEST(UnitHistory, StatisticsAreTheClosedFormsOverTheAcceptedSessions) {
  const int p = param("gyro.bias.x");
  std::vector<UnitSession> in;
  const double x[] = {3, 1, 4, 2};
  const double sigma[] = {0.5, 0.5, 1.0, 1.0};
  for (int i = 0; i < 4; ++i) {
    CalibVector v = CalibVector::Zero(), s = CalibVector::Constant(1.0);
    v[p] = x[i];
    s[p] = sigma[i];
    in.push_back(session(100.0 * x[i], v, s, true));
  }
  CalibVector far = CalibVector::Zero();
  far[p] = 1000.0;
  in.push_back(session(50.0, far, CalibVector::Constant(1.0), false));
  const UnitHistory h = unit_history(in);
  ASSERT_EQ(h.sessions.size(), 5u);
  EXPECT_EQ(h.sessions[0].label, "50");  // oldest first
  EXPECT_EQ(h.sessions[1].label, "100");
  const Repeatability& r = h.parameters[p];
  EXPECT_EQ(r.sessions, 4);
  EXPECT_DOUBLE_EQ(r.mean, 2.5);
  EXPECT_DOUBLE_EQ(r.sd, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(r.mean_sigma, std::sqrt((0.25 + 0.25 + 1.0 + 1.0) / 4.0));
  EXPECT_DOUBLE_EQ(r.ratio, r.sd / r.mean_sigma);
  EXPECT_TRUE(r.outliers.empty());  // 1..4 against a median of 2.5: within 5 x max(MAD spread, sigma)
  // A parameter identical in every session: no scatter, ratio 0.
  EXPECT_EQ(h.parameters[param("gyro.scale.y")].sd, 0.0);
  EXPECT_EQ(h.parameters[param("gyro.scale.y")].ratio, 0.0);
}

// 20 sessions drawn around a truth with their stated sigma, one of them 30
// sigma off in one parameter: that session alone is flagged, and left out,
// and every ratio is 1 within the sampling error of a standard deviation of
// 19 values (relative standard error 1/sqrt(2 x 18) = 0.17; the bound
// [0.5, 1.5] is 3 of them).
TEST(UnitHistory, HonestSigmasGiveRatiosNearOneAndAnOutlierIsFlagged) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n;
  CalibVector sigma;
  for (int p = 0; p < kNumCalibParams; ++p) sigma[p] = 1e-6 * (p + 1);
  const int bad = param("accel.bias.y");
  std::vector<UnitSession> in;
  for (int i = 0; i < 20; ++i) {
    CalibVector v;
    for (int p = 0; p < kNumCalibParams; ++p) v[p] = 1e-4 + sigma[p] * n(rng);
    if (i == 7) v[bad] += 30.0 * sigma[bad];
    in.push_back(session(86400.0 * i, v, sigma, true));
  }
  const UnitHistory h = unit_history(in);
  for (int p = 0; p < kNumCalibParams; ++p) {
    const Repeatability& r = h.parameters[p];
    if (p == bad) {
      ASSERT_EQ(r.outliers, std::vector<int>{7});
      EXPECT_EQ(r.sessions, 19);
    } else {
      EXPECT_TRUE(r.outliers.empty()) << calib_param_names()[p];
      EXPECT_EQ(r.sessions, 20);
    }
    EXPECT_GT(r.ratio, 0.5) << calib_param_names()[p];
    EXPECT_LT(r.ratio, 1.5) << calib_param_names()[p];
    EXPECT_NEAR(r.mean_sigma, sigma[p], 1e-18);
  }
}

TEST(UnitHistory, TwoSessionsFlagNothing) {
  const int p = param("gyro.bias.z");
  CalibVector a = CalibVector::Zero(), b = CalibVector::Zero();
  b[p] = 1.0;
  const UnitHistory h = unit_history(
      {session(1, a, CalibVector::Constant(1e-9), true), session(2, b, CalibVector::Constant(1e-9), true)});
  EXPECT_TRUE(h.parameters[p].outliers.empty());
  EXPECT_EQ(h.parameters[p].sessions, 2);
  EXPECT_DOUBLE_EQ(h.parameters[p].sd, std::sqrt(0.5));
}
