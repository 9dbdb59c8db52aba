#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <set>

#include "rinscal/calibration/observability.h"
#include "rinscal/math/units.h"

using namespace rinscal;

namespace {

const Site kBeijing{units::deg(39.7), units::deg(116.3), 50.0};

std::string state_name(int k) {
  static const char* nav[9] = {"att.E", "att.N",   "att.U",   "vel.E", "vel.N",
                               "vel.U", "pos.lat", "pos.lon", "pos.h"};
  return k < idx::CALIB ? nav[k] : calibration_state_name(k);
}

void print(const ObservabilityResult& r) {
  for (int k = 0; k < kNumStates; ++k)
    std::printf("%-24s degree %9.2e  sigma ratio %8.4f\n", state_name(k).c_str(), r.degree[k],
                r.sigma_ratio[k]);
  for (const auto& dir : r.unobservable) {
    std::printf("unobservable:");
    for (const auto& [k, c] : dir) std::printf(" %s(%+.2f)", state_name(k).c_str(), c);
    std::printf("\n");
  }
}

}  // namespace

TEST(Observability, Table2ExcitesEveryCalibrationParameter) {
  const auto t0 = std::chrono::steady_clock::now();
  const ObservabilityResult r = analyse_observability(table2_path(), kBeijing);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  print(r);
  std::printf("analysis took %.2f s (timed by bench_core, BM_ObservabilityTable2)\n", secs);
  for (const auto& dir : r.unobservable)
    for (const auto& [k, c] : dir) EXPECT_LT(k, idx::CALIB) << state_name(k) << " unobservable on Table 2";
  // Every calibration sigma falls to a fifth of its prior or less (largest:
  // the gyro biases, about 0.07).
  for (int k = idx::CALIB; k < kStatesWithoutTemperature; ++k)
    EXPECT_LT(r.sigma_ratio[k], 0.2) << state_name(k);
  // The bias-temperature coefficients are studied only over a stated
  // temperature rise: without one, nothing is learnt and nothing is listed.
  for (int k = idx::BIAS_TEMP; k < kNumStates; ++k) EXPECT_EQ(r.sigma_ratio[k], 1.0) << state_name(k);
  for (int k : r.not_excited) EXPECT_LT(k, idx::BIAS_TEMP);
}

TEST(Observability, AccelerometerDelayIsObservableOnTable2AndNotWithoutRotations) {
  // The delay shows only through df/dt = f x w (docs/filter.md): Table 2's
  // rotations at 20 deg/s turn gravity by 0.35 rad/s, so 1 ms of delay is a
  // specific-force error of 3.4 mm/s^2 (350 ug) while they last. Without
  // rotations w is the Earth rate alone and the delay is a 0.07 ug error,
  // far under the noise: nothing is learnt.
  const ObservabilityResult t2 = analyse_observability(table2_path(), kBeijing);
  const double prior = default_filter_settings().prior_sigma.accel_delay_s;
  const double sigma_us = units::to_us(t2.sigma_ratio[idx::ACCEL_DELAY] * prior);
  const double predicted_us = units::to_us(t2.predicted_sigma.accel_delay_s);
  std::printf(
      "accelerometer delay on Table 2: noise-only sigma %.1f us, predicted for a calibration %.1f us, "
      "degree %.3g\n",
      sigma_us, predicted_us, t2.degree[idx::ACCEL_DELAY]);
  EXPECT_LT(sigma_us, 20.0);
  EXPECT_LT(predicted_us, 20.0);
  EXPECT_GT(t2.degree[idx::ACCEL_DELAY], 100.0);
  for (const auto& dir : t2.unobservable)
    for (const auto& [k, c] : dir) EXPECT_NE(k, idx::ACCEL_DELAY);

  const RotationPath still{"still", {}, 1800.0};
  const ObservabilityResult s = analyse_observability(still, kBeijing);
  std::printf("without rotations: sigma ratio %.4f, degree %.3g\n", s.sigma_ratio[idx::ACCEL_DELAY],
              s.degree[idx::ACCEL_DELAY]);
  EXPECT_GT(s.sigma_ratio[idx::ACCEL_DELAY], 0.99);
  EXPECT_LT(s.degree[idx::ACCEL_DELAY], 1.0);
  EXPECT_TRUE(std::find(s.not_excited.begin(), s.not_excited.end(), idx::ACCEL_DELAY) != s.not_excited.end());
}

namespace {
// The paper's Table 1 case: continuous rotation about the IMU y axis, which
// points north. The inner axis stands at 90 deg, so the outer axis (base x)
// is the IMU -y axis; the base is turned to a heading of 90 deg.
ObservabilityResult y_axis_only() {
  RotationPath p;
  p.steps.push_back({0.0, GimbalAxis::Outer, -36000.0, 20, 20});
  p.end_s = step_duration_s(p.steps[0]);
  ObservabilitySettings st;
  st.initial_inner_rad = units::deg(90);
  st.C_n_b = dcm_n_b_from_hpr(units::deg(90), 0, 0);
  return analyse_observability(p, kBeijing, st);
}
}  // namespace

TEST(Observability, RotationAboutYLeavesTheTable1PairsCoupled) {
  const ObservabilityResult r = y_axis_only();
  print(r);
  // Table 1: rotating about y, gyro zy with accel yz and accel xz with accel zx
  // propagate alike. Beyond the paper's model, the x size effect with the x
  // accelerometer bias: at a constant rate w about y the centripetal
  // w^2 l_x along x is constant, a bias but for the start and the stop.
  // Nothing else is coupled, though much is not excited.
  const int gzy = idx::GYRO_MATRIX + 4, ayz = idx::ACCEL_MATRIX + 7, axz = idx::ACCEL_MATRIX + 6,
            azx = idx::ACCEL_MATRIX + 2, lx = idx::INNER_LEVER, bx = idx::ACCEL_BIAS;
  const std::set<std::pair<int, int>> coupled(r.coupled.begin(), r.coupled.end());
  const std::set<std::pair<int, int>> expected = {{gzy, ayz}, {azx, axz}, {lx, bx}};
  EXPECT_EQ(coupled, expected);
  EXPECT_NEAR(r.correlation(gzy, ayz), -1.0, 1e-3);
  EXPECT_NEAR(r.correlation(axz, azx), -1.0, 1e-3);
  // No y-axis specific force: accel y scale, quadratic and size effect unseen.
  const std::set<int> unseen(r.not_excited.begin(), r.not_excited.end());
  for (int k : {idx::ACCEL_MATRIX + 4, idx::ACCEL_QUAD + 1, idx::INNER_LEVER + 1})
    EXPECT_TRUE(unseen.count(k)) << k;
  // Table 2 separates both pairs.
  const ObservabilityResult t = analyse_observability(table2_path(), kBeijing);
  EXPECT_TRUE(t.coupled.empty());
  EXPECT_TRUE(t.not_excited.empty());
  EXPECT_LT(t.sigma_ratio[gzy], 0.01);
  EXPECT_LT(t.sigma_ratio[ayz], 0.01);
}

// Not studied, the coefficients are left out of the covariance study's walk
// (its measurement updates on the other 40 states). Studied over a rise too
// small to tell them (1e-9 degC), the walk carries all 46 and the other
// states' figures are the same: to rounding and the coefficients'
// couplings, of order 1e-9 relative (measured 7e-11; 1e-8 bounds it).
TEST(Observability, LeavingTheCoefficientsOutChangesNoOtherState) {
  const ObservabilityResult out = analyse_observability(table2_path(), kBeijing);
  ObservabilitySettings st;
  st.temperature_span_c = 1e-9;
  const ObservabilityResult in = analyse_observability(table2_path(), kBeijing, st);
  ASSERT_TRUE(in.temperature_studied);
  double worst = 0.0;
  for (int i = 0; i < kStatesWithoutTemperature; ++i) {
    worst = std::max(worst, std::abs(out.sigma_ratio[i] / in.sigma_ratio[i] - 1.0));
    EXPECT_NEAR(out.sigma_ratio[i] / in.sigma_ratio[i], 1.0, 1e-8) << state_name(i);
    for (int j = 0; j < kStatesWithoutTemperature; ++j)
      EXPECT_NEAR(out.correlation(i, j), in.correlation(i, j), 1e-8) << state_name(i) << " " << state_name(j);
  }
  std::printf("sigma ratio without / with the coefficients - 1 at most %.2g\n", worst);
  for (int k = idx::BIAS_TEMP; k < kNumStates; ++k) {
    EXPECT_EQ(out.sigma_ratio[k], 1.0) << state_name(k);
    for (int j = 0; j < kNumStates; ++j) EXPECT_EQ(out.correlation(k, j), j == k ? 1.0 : 0.0);
  }
}
