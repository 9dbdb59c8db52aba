#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>

#include "rinscal/calibration/observability.h"
#include "rinscal/calibration/path_design.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulator.h"

using namespace rinscal;

namespace {

const Site kSite = default_scenario().site;

// The calibrator's reported sigma on a simulated session of `path` (200 Hz:
// the sigma depends on the filter and measurement rates, not the IMU's).
CalibVector calibrator_sigma(const RotationPath& path, Scheme scheme) {
  Scenario sc = default_scenario();
  sc.path = path;
  sc.duration_s = path.end_s;
  sc.rate_hz = 200.0;
  Simulator sim(sc);
  CalibrationSettings cs;
  cs.scheme = scheme;
  cs.rounds = 1;              // the reported sigma is that of the first pass
  cs.identify_noise = false;  // the prediction has no data to identify from
  Calibrator cal(sc.site, cs);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  const CalibrationResult r = cal.run();
  EXPECT_TRUE(r.ok) << r.error;
  return r.sigma.to_vector();
}

// A path of fast rotations of both axes at the gimbal's limits.
RotationPath fast_path() {
  DesignConstraints c;
  c.rate_deg_s = c.gimbal.max_rate_deg_s;
  c.accel_deg_s2 = c.gimbal.max_accel_deg_s2;
  PathPlan plan;
  plan.rotations = {{GimbalAxis::Outer, 90},  {GimbalAxis::Inner, 180}, {GimbalAxis::Outer, -90},
                    {GimbalAxis::Inner, -90}, {GimbalAxis::Outer, 180}, {GimbalAxis::Inner, 90}};
  plan.dwells_s = {30, 20, 20, 25, 20, 20, 40};
  return plan_path(plan, c, "fast");
}

}  // namespace

TEST(SigmaPrediction, IsWhatTheCalibratorReports) {
  for (const RotationPath& path : {table2_path(), fast_path()})
    for (Scheme scheme : {Scheme::Backtracking, Scheme::Traditional}) {
      const CalibVector reported = calibrator_sigma(path, scheme);
      SigmaPredictionSettings st;
      st.calibration.scheme = scheme;
      const CalibVector exact = predict_calibration_sigma(path, kSite, st).to_vector();
      st.dwell_step_s = 1.0;
      const CalibVector coarse = predict_calibration_sigma(path, kSite, st).to_vector();
      const CalibVector e = exact.cwiseQuotient(reported), k = coarse.cwiseQuotient(reported);
      std::printf("%s, %s: predicted / reported %.4f..%.4f, with 1 s dwell steps %.4f..%.4f\n",
                  path.name.c_str(), scheme == Scheme::Backtracking ? "backtracking" : "traditional",
                  e.minCoeff(), e.maxCoeff(), k.minCoeff(), k.maxCoeff());
      for (int i = 0; i < kNumCalibParams; ++i) {
        // The same equations along the nominal instead of the estimated
        // motion, with the dwell found in the data: measured within 0.6 %.
        EXPECT_NEAR(e[i], 1.0, 0.01) << calib_param_names()[i];
        // Lumping 10 measurements into one is optimistic (DesignSettings::
        // search_dwell_step_s): one update of R / 10 a second holds the
        // velocity as ten of R only while the velocity random walk over the
        // second (0.2 mm/s at 20 ug/sqrt(Hz)) is small against sqrt(R), 0.3
        // mm/s by default. Measured 0.73 at worst (0.96 at 1 mm/s); 0.65 and
        // never 2 % pessimistic bound it.
        EXPECT_GT(k[i], 0.65) << calib_param_names()[i];
        EXPECT_LT(k[i], 1.02) << calib_param_names()[i];
      }
    }
}

// The maps (SigmaPredictor) against the direct recursion with the filter's
// dense products: the same equations, so they agree to rounding (measured
// within 6e-9 relative after the thousands of updates and the squarings of a
// long dwell; 1e-7 bounds it). A predictor that kept the maps of other paths
// gives the same figures.
TEST(SigmaPrediction, MapsAreTheDirectRecursion) {
  PathPlan plan;
  plan.rotations = {{GimbalAxis::Inner, 90}, {GimbalAxis::Outer, -180}, {GimbalAxis::Inner, 90}};
  plan.dwells_s = {15, 10, 35, 12.5};
  const RotationPath designed = plan_path(plan, DesignConstraints{}, "designed");
  for (Scheme scheme : {Scheme::Backtracking, Scheme::Traditional})
    for (double step : {0.1, 1.0}) {
      SigmaPredictionSettings st;
      st.calibration.scheme = scheme;
      st.dwell_step_s = step;
      SigmaPredictionSettings dense = st;
      dense.calibration.filter.dense_reference = true;
      const SigmaPredictor shared(kSite, st);
      for (const RotationPath& path : {table2_path(), fast_path(), designed}) {
        const CalibVector ref = predict_calibration_sigma(path, kSite, dense).to_vector();
        const CalibVector maps = predict_calibration_sigma(path, kSite, st).to_vector();
        const CalibVector kept = shared.predict(path).to_vector();
        const double worst = (maps - ref).cwiseQuotient(ref).cwiseAbs().maxCoeff();
        std::printf("%s, %s, %.1f s steps: maps / direct - 1 at most %.2g\n", path.name.c_str(),
                    scheme == Scheme::Backtracking ? "backtracking" : "traditional", step, worst);
        for (int i = 0; i < kNumCalibParams; ++i) {
          EXPECT_NEAR(maps[i] / ref[i], 1.0, 1e-7) << path.name << " " << calib_param_names()[i];
          EXPECT_NEAR(kept[i] / ref[i], 1.0, 1e-7) << path.name << " " << calib_param_names()[i];
        }
      }
    }
}

// The filter leaves the temperature coefficients out by default, and the
// prediction then runs on the other 40 states. On all 46 with the
// coefficients' prior zero (what leaving them out is) the equations are the
// same, so the figures agree to rounding (measured within 1.3e-10 relative;
// 1e-9 bounds it). With their priors the coefficients stay apart too: the
// prediction's path keeps one temperature, so F's coefficient columns (the
// biases' times the offset) are zero.
TEST(SigmaPrediction, OnTheFortyStatesIsTheFortySixWithTheCoefficientsOff) {
  for (Scheme scheme : {Scheme::Backtracking, Scheme::Traditional}) {
    SigmaPredictionSettings off;
    off.calibration.scheme = scheme;
    ASSERT_FALSE(off.calibration.filter.estimate_bias_temperature);
    SigmaPredictionSettings zero_prior = off;
    zero_prior.calibration.filter.estimate_bias_temperature = true;
    zero_prior.calibration.filter.gyro_bias_per_c_prior_rad_s = 0.0;
    zero_prior.calibration.filter.accel_bias_per_c_prior_m_s2 = 0.0;
    SigmaPredictionSettings on = off;
    on.calibration.filter.estimate_bias_temperature = true;
    ASSERT_GT(on.calibration.filter.gyro_bias_per_c_prior_rad_s, 0.0);
    const SigmaPredictor kept40(kSite, off), kept46(kSite, zero_prior);
    for (const RotationPath& path : {table2_path(), fast_path()}) {
      const CalibVector s40 = predict_calibration_sigma(path, kSite, off).to_vector();
      const CalibVector s46 = predict_calibration_sigma(path, kSite, zero_prior).to_vector();
      const CalibVector with_prior = predict_calibration_sigma(path, kSite, on).to_vector();
      const CalibVector k40 = kept40.predict(path).to_vector(), k46 = kept46.predict(path).to_vector();
      std::printf("%s, %s: 40 / 46 states - 1 at most %.2g, with the coefficients' priors %.2g\n",
                  path.name.c_str(), scheme == Scheme::Backtracking ? "backtracking" : "traditional",
                  std::max((s40 - s46).cwiseQuotient(s46).cwiseAbs().maxCoeff(),
                           (k40 - k46).cwiseQuotient(k46).cwiseAbs().maxCoeff()),
                  (with_prior - s46).cwiseQuotient(s46).cwiseAbs().maxCoeff());
      // The same equations on 40 and 46 states: rounding, summed in another
      // order and grown over thousands of updates by the covariance's
      // conditioning (measured up to 1.2e-9 at the default measurement
      // noise, 3e-10 at ten times its variance).
      for (int i = 0; i < kNumCalibParams; ++i) {
        EXPECT_NEAR(s40[i] / s46[i], 1.0, 5e-9) << path.name << " " << calib_param_names()[i];
        EXPECT_NEAR(with_prior[i] / s46[i], 1.0, 5e-9) << path.name << " " << calib_param_names()[i];
        EXPECT_NEAR(k40[i] / k46[i], 1.0, 5e-9) << path.name << " " << calib_param_names()[i];
      }
    }
  }
}

namespace {

// A search space small enough to enumerate: 50 s sessions of minimum dwells
// of 10 s on a 5 s grid hold one or two rotations (8 choices each; two
// 180-degree rotations do not fit), 136 plans.
DesignSettings tiny_space() {
  DesignSettings st;
  st.constraints.duration_s = 50.0;
  st.constraints.min_dwell_s = 10.0;
  st.constraints.dwell_grid_s = 5.0;
  st.starts = 3;
  st.iterations = 25;
  st.candidates = 6;
  // Both score at the same step, so the designer's figure and brute force's compare exactly.
  st.prediction.dwell_step_s = st.search_dwell_step_s = 1.0;
  return st;
}

// Every plan of the space, its score, the best.
double brute_force(const DesignSettings& st, PathPlan& best, int& count) {
  const DesignConstraints& c = st.constraints;
  std::vector<PlannedRotation> choices;
  for (GimbalAxis axis : {GimbalAxis::Outer, GimbalAxis::Inner})
    for (double a : c.angles_deg) choices.push_back({axis, a});
  double best_ratio = 1e300;
  count = 0;
  const auto score = [&](const PathPlan& plan) {
    ++count;
    const RotationPath path = plan_path(plan, c, "");
    const double r = worst_sigma_ratio(st.limits, predict_calibration_sigma(path, kSite, st.prediction));
    if (r < best_ratio) {
      best_ratio = r;
      best = plan;
    }
  };
  const auto rotation_s = [&](const PlannedRotation& r) {
    return step_duration_s({0.0, r.axis, r.angle_deg, c.rate_deg_s, c.accel_deg_s2});
  };
  for (const PlannedRotation& a : choices) {
    // One rotation: 2 dwells.
    const double free1 = *c.duration_s - 2 * c.min_dwell_s - rotation_s(a);
    const int u1 = static_cast<int>(std::floor(free1 / c.dwell_grid_s + 1e-9));
    for (int i = 0; i <= u1; ++i) {
      PathPlan p{{a}, {c.min_dwell_s + i * c.dwell_grid_s, c.min_dwell_s + (u1 - i) * c.dwell_grid_s}};
      p.dwells_s.back() += free1 - u1 * c.dwell_grid_s;
      score(p);
    }
    // Two rotations: 3 dwells.
    for (const PlannedRotation& b : choices) {
      const double free2 = *c.duration_s - 3 * c.min_dwell_s - rotation_s(a) - rotation_s(b);
      if (free2 < 0) continue;
      const int u2 = static_cast<int>(std::floor(free2 / c.dwell_grid_s + 1e-9));
      for (int i = 0; i <= u2; ++i)
        for (int j = 0; i + j <= u2; ++j) {
          PathPlan p{{a, b},
                     {c.min_dwell_s + i * c.dwell_grid_s, c.min_dwell_s + j * c.dwell_grid_s,
                      c.min_dwell_s + (u2 - i - j) * c.dwell_grid_s}};
          p.dwells_s.back() += free2 - u2 * c.dwell_grid_s;
          score(p);
        }
    }
  }
  return best_ratio;
}

}  // namespace

TEST(PathDesign, FindsTheBruteForceOptimumOfATinySpace) {
  const DesignSettings st = tiny_space();
  PathPlan best;
  int count = 0;
  const double optimum = brute_force(st, best, count);
  const PathDesign d = design_path(kSite, st);
  ASSERT_TRUE(d.ok) << d.error;
  std::printf("brute force: %d plans, best %.6f with %zu rotation(s); designer %.6f after %ld evaluations\n",
              count, optimum, best.rotations.size(), d.worst_ratio, d.evaluations);
  // The designer does not enumerate (it scores random mutations of its
  // current plans, repeats included), yet it ends at the optimum: the same
  // score, to rounding.
  EXPECT_GT(count, 100);
  EXPECT_NEAR(d.worst_ratio, optimum, 1e-12 * optimum);
  EXPECT_EQ(d.plan.rotations.size(), best.rotations.size());
}

TEST(PathDesign, IsDeterministicForASeedOnAnyNumberOfThreads) {
  DesignSettings st = tiny_space();
  st.constraints.duration_s = 120.0;
  st.starts = 1;
  st.iterations = 6;
  st.threads = 1;
  const PathDesign one = design_path(kSite, st);
  st.threads = 2;
  const PathDesign two = design_path(kSite, st);
  ASSERT_TRUE(one.ok && two.ok);
  EXPECT_EQ(one.path, two.path);
  EXPECT_EQ(one.worst_ratio, two.worst_ratio);
  st.seed = 2;
  const PathDesign other = design_path(kSite, st);
  // Another seed starts elsewhere (a check that the seed is used at all).
  EXPECT_FALSE(other.path == one.path);
}

TEST(PathDesign, ShortestMeetsTheLimitsAndPassesValidation) {
  DesignSettings st;
  st.constraints.duration_s.reset();
  st.starts = 2;
  st.iterations = 10;
  // Loose limits, so that the shortest session is short and the test quick.
  AcceptanceLimits loose;
  loose.groups[static_cast<int>(ParamGroup::GyroBias)].max_sigma = units::deg_per_h(0.05);
  loose.groups[static_cast<int>(ParamGroup::AccelBias)].max_sigma = units::ug(20);
  st.limits = loose;
  std::vector<DesignProgress> seen;
  const PathDesign d = design_path(kSite, st, [&](const DesignProgress& p) { seen.push_back(p); });
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_TRUE(d.meets_limits);
  EXPECT_LE(d.worst_ratio, 1.0);
  std::printf("shortest: %.0f s, %zu rotations, worst ratio %.3f, %ld evaluations\n", d.path.end_s,
              d.path.steps.size(), d.worst_ratio, d.evaluations);
  EXPECT_TRUE(validate(d.path, st.constraints.gimbal).empty());
  // A multiple of the duration step.
  EXPECT_NEAR(std::remainder(d.path.end_s, st.constraints.duration_step_s), 0.0, 1e-6);
  // Every dwell at least the minimum.
  double t = 0.0;
  for (const RotationStep& s : d.path.steps) {
    EXPECT_GE(s.start_s - t, st.constraints.min_dwell_s - 1e-9);
    t = s.start_s + step_duration_s(s);
  }
  EXPECT_GE(d.path.end_s - t, st.constraints.min_dwell_s - 1e-9);
  // The reported sigma is the prediction of the returned path.
  EXPECT_EQ(d.sigma, predict_calibration_sigma(d.path, kSite, st.prediction));
  // Progress rises to 1.
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].fraction, seen[i - 1].fraction);
  EXPECT_EQ(seen.back().fraction, 1.0);
}

TEST(PathDesign, SaysWhyItCannotDesign) {
  DesignSettings st;
  st.constraints.duration_s = 15.0;
  PathDesign d = design_path(kSite, st);
  EXPECT_FALSE(d.ok);
  EXPECT_EQ(
      d.error,
      "a session of 15 s is too short: a path needs at least 31 s (two dwells of 12.5 s and a rotation)");
  st.constraints.duration_s = 60.0;
  st.constraints.rate_deg_s = st.constraints.gimbal.max_rate_deg_s + 1.0;
  d = design_path(kSite, st);
  EXPECT_FALSE(d.ok);
  EXPECT_EQ(d.error, "the rotation rate or acceleration exceeds the gimbal's limits");
  st.constraints.rate_deg_s = 0.0;
  st.limits = AcceptanceLimits{};
  d = design_path(kSite, st);
  EXPECT_FALSE(d.ok);
  EXPECT_EQ(d.error, "the acceptance limits set no maximum 1-sigma: there is nothing to design for");
}

TEST(PathDesign, StopsWhenCancelled) {
  DesignSettings st;
  st.constraints.duration_s = 300.0;
  std::atomic<bool> stop{false};
  int calls = 0;
  const PathDesign d = design_path(
      kSite, st,
      [&](const DesignProgress&) {
        if (++calls == 2) stop = true;
      },
      &stop);
  EXPECT_TRUE(d.cancelled);
  EXPECT_FALSE(d.ok);
  // It stops within the iteration that saw the flag.
  EXPECT_LE(calls, 3);
}
