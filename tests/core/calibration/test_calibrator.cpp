#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "calibration_targets.h"
#include "filter_step.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"

using namespace rinscal;

namespace {

// The CTest version of the default session: 200 Hz IMU, 50 Hz covariance updates
// (the 1000 Hz, 100 Hz run is the bench's).
Scenario short_scenario() {
  Scenario sc = default_scenario();
  sc.rate_hz = 200.0;
  return sc;
}

std::vector<ImuSample> simulate(const Scenario& sc) {
  Simulator sim(sc);
  std::vector<ImuSample> samples(sim.sample_count());
  for (auto& s : samples) sim.next(s);
  return samples;
}

// The tests that check how data faults are handled, not the accuracy of the
// default 3 rounds, run one round (reverse then forward): it already beats
// the traditional single pass that reaches within 3x of the targets.
CalibrationSettings settings(Scheme scheme = Scheme::Backtracking,
                             int rounds = CalibrationSettings{}.rounds) {
  CalibrationSettings cs;
  cs.scheme = scheme;
  cs.rounds = rounds;
  cs.filter.filter_rate_hz = 50.0;
  // The run alone: the model check doubles a calibration's work and has its
  // own tests here (checked()).
  cs.check_model = false;
  return cs;
}

CalibrationSettings checked() {
  CalibrationSettings cs = settings();
  cs.check_model = true;
  return cs;
}

CalibrationResult calibrate(const Scenario& sc, const CalibrationSettings& cs) {
  Calibrator cal(sc.site, cs);
  for (const ImuSample& s : simulate(sc)) cal.push(s);
  return cal.run();
}

// check_targets() (tests/support/calibration_targets.h), its noise-limited
// parameters printed.
void check(const CalibrationResult& r, const ImuErrors& truth, double target_factor) {
  ASSERT_TRUE(r.ok) << r.error;
  const test::TargetCheck c = test::check_targets(r, truth, target_factor);
  for (const std::string& line : c.noise_limited) std::printf("%s\n", line.c_str());
  for (const std::string& failure : c.failures) ADD_FAILURE() << failure;
}

}  // namespace

TEST(Calibrator, BacktrackingMeetsTheTargetsOnTheDefaultSession) {
  const Scenario sc = short_scenario();
  const CalibrationResult r = calibrate(sc, settings());
  check(r, sc.truth, 1.0);
  // The default 3 rounds: reverse, forward, three times.
  ASSERT_EQ(r.passes.size(), 6u);
  for (std::size_t p = 0; p < r.passes.size(); ++p) {
    EXPECT_EQ(r.passes[p].direction, p % 2 == 0 ? TimeDirection::Reverse : TimeDirection::Forward);
    EXPECT_EQ(r.passes[p].round, static_cast<int>(p / 2 + 1));
  }
  // The result is the last pass's estimate.
  EXPECT_EQ(r.passes.back().estimate.to_vector(), r.estimate.to_vector());
  // 1800 s at 10 Hz per pass.
  EXPECT_EQ(r.passes[0].measurements, 18000);
  // History: one point per second per pass, reverse first with falling time.
  ASSERT_GE(r.history.size(), 3600u);
  EXPECT_EQ(r.history.front().direction, TimeDirection::Reverse);
  EXPECT_GT(r.history.front().t_s, r.history[10].t_s);
  EXPECT_EQ(r.history.back().direction, TimeDirection::Forward);
}

TEST(Calibrator, ReversePassAloneFindsTheGyroBiasesWithTheirSign) {
  // The reverse pass feeds the negated gyro output; if the bias column of F
  // had the wrong sign the estimates would converge to minus the truth
  // (0.02-0.04 deg/h away, ten sigma and more).
  const Scenario sc = short_scenario();
  const CalibrationResult r = calibrate(sc, settings(Scheme::Backtracking, 1));
  ASSERT_TRUE(r.ok);
  const HistoryPoint* last_reverse = nullptr;
  for (const HistoryPoint& h : r.history)
    if (h.direction == TimeDirection::Reverse) last_reverse = &h;
  ASSERT_NE(last_reverse, nullptr);
  for (int a = 0; a < 3; ++a) {
    const double est = last_reverse->estimate[idx::GYRO_BIAS + a];
    const double sig = last_reverse->sigma[idx::GYRO_BIAS + a];
    EXPECT_NEAR(est, sc.truth.gyro_bias[a], 4.0 * sig) << "axis " << a;
    EXPECT_GT(est * sc.truth.gyro_bias[a], 0.0) << "axis " << a;
  }
}

TEST(Calibrator, TraditionalSinglePassRunsTheSameFilterForward) {
  const Scenario sc = short_scenario();
  const CalibrationResult r = calibrate(sc, settings(Scheme::Traditional));
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.passes.size(), 1u);
  EXPECT_EQ(r.passes[0].direction, TimeDirection::Forward);
  // The single pass reaches within 3x of the targets (its linearisation
  // error is what the backtracking removes).
  check(r, sc.truth, 3.0);
}

TEST(Calibrator, GeneralisesToAnotherPathLatitudeAndHeading) {
  // Table 2 run backwards (each step negated, in reverse order) at 15 deg/s,
  // at 60 deg S with a base heading of 35 deg and a small tilt.
  Scenario sc = short_scenario();
  RotationPath p;
  p.name = "Table 2 reversed, 15 deg/s";
  const RotationPath t2 = table2_path();
  for (int i = 17; i >= 0; --i) {
    RotationStep s = t2.steps[i];
    s.start_s = 180.0 + 90.0 * (17 - i);
    s.angle_deg = -s.angle_deg;
    s.rate_deg_s = 15.0;
    p.steps.push_back(s);
  }
  p.end_s = 1800.0;
  ASSERT_TRUE(validate(p, default_gimbal_limits(), 1800.0).empty());
  EXPECT_EQ(attitude_letters_per_step(p).back(), "ENU");
  sc.path = p;
  sc.site = {units::deg(-60.0), units::deg(-70.0), 400.0};
  sc.heading_rad = units::deg(35.0);
  sc.pitch_rad = units::deg(0.8);
  sc.roll_rad = units::deg(-0.5);
  check(calibrate(sc, settings()), sc.truth, 3.0);
}

TEST(Calibrator, StopFlagCancelsWithWhatWasComputed) {
  Scenario sc = short_scenario();
  sc.duration_s = 400.0;
  sc.path.steps.resize(2);
  sc.path.end_s = 400.0;
  CalibrationSettings cs;
  Calibrator cal(sc.site, cs);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  struct Stopper : CalibrationObserver {
    std::atomic<bool> stop{false};
    void on_progress(const CalibrationProgress& p) override {
      if (p.phase == Phase::Reverse && p.round == 1 && p.fraction > 0.25 / p.rounds) stop = true;
    }
  } obs;
  const CalibrationResult r = cal.run(&obs, &obs.stop);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.passes.empty());
  EXPECT_FALSE(r.history.empty());
  // No pass completed: the sigma is the covariance where the run stopped.
  EXPECT_EQ(r.sigma.to_vector(), r.filter_sigma.to_vector());
  EXPECT_TRUE(r.estimate.to_vector().allFinite());
}

TEST(Calibrator, AStoppedAndACompletedRunAreFilledInAlike) {
  // One round of a 400 s session with one absurd sample, run to its end and
  // stopped in the middle of its forward pass. Both results hold the filter
  // where it ended, the rejected sample, and the sigma after the first
  // complete pass, the reverse one: the same in both, bit for bit.
  Scenario sc = short_scenario();
  sc.duration_s = 400.0;
  sc.path.steps.resize(2);
  sc.path.end_s = 400.0;
  std::vector<ImuSample> all = simulate(sc);
  all[20000].dtheta_rad.x() = 1e6 * 0.005;
  Calibrator cal(sc.site, settings(Scheme::Backtracking, 1));
  for (const ImuSample& s : all) cal.push(s);
  struct Stopper : CalibrationObserver {
    std::atomic<bool> stop{false};
    void on_progress(const CalibrationProgress& p) override {
      if (p.phase == Phase::Forward && p.fraction > 0.75) stop = true;
    }
  } obs;
  const CalibrationResult complete = cal.run();
  const CalibrationResult stopped = cal.run(&obs, &obs.stop);
  ASSERT_TRUE(complete.ok) << complete.error;
  EXPECT_FALSE(complete.cancelled);
  ASSERT_TRUE(stopped.cancelled) << stopped.error;
  EXPECT_FALSE(stopped.ok);
  EXPECT_TRUE(stopped.error.empty());
  ASSERT_EQ(complete.passes.size(), 2u);
  ASSERT_EQ(stopped.passes.size(), 1u);
  EXPECT_EQ(stopped.passes[0].estimate.to_vector(), complete.passes[0].estimate.to_vector());
  EXPECT_EQ(stopped.sigma.to_vector(), complete.sigma.to_vector());
  // Where the stopped run ended: part of the way through the forward pass.
  EXPECT_NE(stopped.estimate.to_vector(), complete.estimate.to_vector());
  EXPECT_NE(stopped.filter_sigma.to_vector(), stopped.sigma.to_vector());
  EXPECT_TRUE(stopped.estimate.to_vector().allFinite());
  EXPECT_TRUE(stopped.filter_sigma.to_vector().allFinite());
  EXPECT_NEAR(stopped.final_nav.position.latitude_rad, sc.site.latitude_rad, 1e-5);
  EXPECT_LT(stopped.history.size(), complete.history.size());
  ASSERT_EQ(complete.warnings.size(), 1u);
  EXPECT_EQ(complete.warnings[0].rfind("sample rejected at t = 100.005000 s: angular rate", 0), 0u)
      << complete.warnings[0];
  EXPECT_EQ(stopped.warnings, complete.warnings);
}

TEST(Calibrator, StoppedWhileWaitingForOnlineDataCancelsWithNothingComputed) {
  CalibrationSettings cs = settings();
  cs.online = true;
  cs.t_c_s = 1000.0;
  const Scenario sc = short_scenario();
  Calibrator cal(sc.site, cs);
  Simulator sim(sc);
  ImuSample s;
  for (int i = 0; i < 1000 && sim.next(s); ++i) cal.push(s);
  const std::atomic<bool> stop{true};
  const CalibrationResult r = cal.run(nullptr, &stop);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.error.empty());
  EXPECT_TRUE(r.passes.empty());
  EXPECT_TRUE(r.history.empty());
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.estimate.to_vector(), CalibVector::Zero());
}

TEST(Calibrator, TooFewSamplesAreRefused) {
  const Scenario sc = short_scenario();
  Calibrator cal(sc.site, settings());
  Simulator sim(sc);
  ImuSample s;
  for (std::size_t i = 0; i + 1 < Calibrator::kMinSamples && sim.next(s); ++i) cal.push(s);
  const CalibrationResult r = cal.run();
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.cancelled);
  EXPECT_EQ(r.error, "too few samples to calibrate (99)");
  EXPECT_TRUE(r.history.empty());
}

TEST(Calibrator, DataWithoutADwellToAlignOnAreRefused) {
  // Backtracking aligns on the dwell at the end of the data, the traditional
  // scheme on the one at the start: data that end, or start, in the middle of
  // the second turn (270-280 s) have none.
  Scenario sc = short_scenario();
  sc.duration_s = 300.0;
  sc.path.steps.resize(2);
  sc.path.end_s = 300.0;
  Calibrator ends_turning(sc.site, settings(Scheme::Backtracking, 1));
  Calibrator starts_turning(sc.site, settings(Scheme::Traditional));
  for (const ImuSample& s : simulate(sc)) (s.t_s <= 275.0 ? ends_turning : starts_turning).push(s);
  const CalibrationResult e = ends_turning.run(), b = starts_turning.run();
  EXPECT_FALSE(e.ok);
  EXPECT_EQ(e.error,
            "no static dwell at the end of the data to align on (needed: at least 10 samples without gimbal "
            "motion)");
  EXPECT_TRUE(e.history.empty());
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.error,
            "no static dwell at the start of the data to align on (needed: at least 10 samples without "
            "gimbal motion)");
}

TEST(Calibrator, GapsAreCrossedNotIntegratedOver) {
  // 0.5 s missing in a dwell and 2 s in the middle of the 180 deg turn of
  // step 2 (270-280 s): the encoders give the rotation over the gap.
  const Scenario sc = short_scenario();
  const std::vector<ImuSample> all = simulate(sc);
  const CalibrationSettings cs = settings(Scheme::Backtracking, 1);
  Calibrator gappy(sc.site, cs);
  for (const ImuSample& s : all)
    if (!(s.t_s > 100.0 && s.t_s <= 100.5) && !(s.t_s > 274.0 && s.t_s <= 276.0)) gappy.push(s);
  ASSERT_EQ(gappy.samples().size(), all.size() - 500);
  const CalibrationResult r = gappy.run();
  EXPECT_TRUE(r.warnings.empty());
  check(r, sc.truth, 3.0);

  // Without encoder angles a dwell gap is crossed assuming rest, and said so.
  Calibrator blind(sc.site, cs);
  for (ImuSample s : all) {
    s.outer_rad = s.inner_rad = std::numeric_limits<double>::quiet_NaN();
    if (!(s.t_s > 100.0 && s.t_s <= 100.5)) blind.push(s);
  }
  const CalibrationResult rb = blind.run();
  ASSERT_EQ(rb.warnings.size(), 1u);
  EXPECT_NE(rb.warnings[0].find("crossed without encoder angles"), std::string::npos) << rb.warnings[0];
  check(rb, sc.truth, 3.0);
}

TEST(Calibrator, DroppedSamplesAreInterpolated) {
  // One sample in 200 lost (the device link's 0.5 % drop rate): each hole is
  // filled from its neighbours. With pulse-quantised output the lost
  // remainders are a real loss (a random walk of about 1e-6 rad per hole, more
  // than the ARW here), which the filter's covariance takes in: the result
  // stays within the loose limits and within 3 of its own sigmas of the truth
  // (check()).
  const Scenario sc = short_scenario();
  const std::vector<ImuSample> all = simulate(sc);
  const CalibrationSettings cs = settings(Scheme::Backtracking, 1);
  Calibrator dropped(sc.site, cs);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i % 200 != 137) dropped.push(all[i]);
  const CalibrationResult r = dropped.run();
  EXPECT_TRUE(r.warnings.empty());
  check(r, sc.truth, 3.0);
}

using StepFixture = rinscal::testing::FilterStep;

TEST(Calibrator, StructuredCovarianceStepsEqualTheDenseOnes) {
  // Ten time updates of a gimbal turning 0.35 rad/s, with process noise, as
  // ten dense steps and as one composed CovarianceInterval, then one
  // measurement update: the same arithmetic with the exact zeros skipped and
  // reassociated, so equal to round-off: 1e-12 of each entry's scale for the
  // time updates; 1e-9 for the multiplied-out Joseph form, whose terms cancel
  // to the posterior (the prior entries are 1e3 times larger).
  // With the bias-temperature coefficients estimated (a temperature offset
  // that changes from step to step) and left out (the structured products
  // then run on the other 40 states).
  for (bool temperature : {false, true}) {
    SCOPED_TRACE(temperature ? "temperature coefficients" : "without");
    StepFixture f(temperature);
    StateMatrix Pd = f.P, Ps = f.P;
    const double T = 0.01, qa = 1e-14, qv = 1e-8;
    CovarianceInterval interval;
    for (int k = 0; k < 10; ++k) {
      LinearisationPoint lp = f.lp;
      lp.C_n_I = f.lp.C_n_I * dcm_from_rotvec(f.lp.w_I * T * k);
      lp.f_I = lp.C_n_I.transpose() * Vec3(0, 0, 9.80);
      if (temperature) lp.temperature_offset_c = -4.0 + 0.7 * k;
      propagate_covariance(Pd, error_dynamics(lp), T, true);
      Pd.diagonal().segment<3>(idx::ATT).array() += qa;
      Pd.diagonal().segment<3>(idx::VEL).array() += qv;
      interval.add_step(error_dynamics_blocks(lp), T, qa, qv);
    }
    interval.apply(Ps);
    EXPECT_TRUE(interval.empty());
    EXPECT_LT(StepFixture::difference(Pd, Ps), 1e-12);
    // One step through propagate_covariance: the same as its dense form.
    StateMatrix P1d = f.P, P1s = f.P;
    propagate_covariance(P1d, f.F, T, true);
    propagate_covariance(P1s, f.F, T, false);
    EXPECT_LT(StepFixture::difference(P1d, P1s), 1e-12);
    GainMatrix Kd, Ks;
    Innovation Sd, Ss;
    ASSERT_TRUE(update_covariance(Pd, f.H, f.r, true, Kd, Sd));
    ASSERT_TRUE(update_covariance(Ps, f.H, f.r, false, Ks, Ss));
    EXPECT_LT(StepFixture::difference(Pd, Ps), 1e-9);
    EXPECT_LT((Kd - Ks).norm() / Kd.norm(), 1e-12);
    // Left out, the coefficients stay out: zero rows and gains.
    if (!temperature) {
      EXPECT_EQ(Ps.middleRows<6>(idx::BIAS_TEMP).cwiseAbs().maxCoeff(), 0.0);
      EXPECT_EQ(Ks.middleRows<6>(idx::BIAS_TEMP).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

// The process-wide kernel choice for one scope, restored after.
struct KernelsFor {
  CovarianceKernels before = covariance_kernels();
  explicit KernelsFor(CovarianceKernels k) { EXPECT_TRUE(set_covariance_kernels(k)); }
  ~KernelsFor() { set_covariance_kernels(before); }
};

TEST(Calibrator, Avx2KernelsEqualThePortableOnesToRounding) {
  // The interval and the measurement update of a turning gimbal through the
  // portable SSE2 products and the AVX2/FMA ones: the same sums in another
  // order, with fused multiply-adds, so equal to round-off, with the
  // tolerances of the structured-against-dense test above. The portable
  // path is the one a CPU without AVX2 runs (and what
  // RINSCAL_COVARIANCE_KERNELS=portable forces).
  if (!avx2_fma_available()) GTEST_SKIP() << "this CPU has no AVX2/FMA: only the portable kernels run";
  const StepFixture f;
  StateMatrix P[2] = {f.P, f.P}, predicted[2];
  GainMatrix K[2];
  for (int k = 0; k < 2; ++k) {
    const KernelsFor use(k == 0 ? CovarianceKernels::Portable : CovarianceKernels::Avx2Fma);
    CovarianceInterval interval;
    for (int step = 0; step < 10; ++step) {
      LinearisationPoint lp = f.lp;
      lp.C_n_I = f.lp.C_n_I * dcm_from_rotvec(f.lp.w_I * 0.01 * step);
      lp.f_I = lp.C_n_I.transpose() * Vec3(0, 0, 9.80);
      interval.add_step(error_dynamics_blocks(lp), 0.01, 1e-14, 1e-8);
    }
    interval.add_bias_drift(1e-20, 1e-12);
    interval.apply(P[k]);
    predicted[k] = P[k];
    Innovation S;
    ASSERT_TRUE(update_covariance(P[k], f.H, f.r, false, K[k], S));
  }
  EXPECT_LT(StepFixture::difference(predicted[0], predicted[1]), 1e-12);
  EXPECT_LT(StepFixture::difference(P[0], P[1]), 1e-9);
  EXPECT_LT((K[0] - K[1]).norm() / K[0].norm(), 1e-12);
  // The left-out temperature coefficients stay exactly zero, and P symmetric.
  EXPECT_EQ(P[1].middleRows<6>(idx::BIAS_TEMP).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(K[1].middleRows<6>(idx::BIAS_TEMP).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(P[1] == P[1].transpose());
}

TEST(Calibrator, Avx2KernelsMatchThePortableOnesOverARun) {
  // A closed-loop 600 s round with either kernels: rounding differences fed
  // back through the measurement updates stay far below the 0.01 sigma that
  // the fast-against-dense test allows (measured: about 1e-8 sigma).
  if (!avx2_fma_available()) GTEST_SKIP() << "this CPU has no AVX2/FMA: only the portable kernels run";
  Scenario sc = short_scenario();
  sc.duration_s = 600.0;
  sc.path.steps.resize(6);
  sc.path.end_s = 600.0;
  const std::vector<ImuSample> samples = simulate(sc);
  CalibrationResult r[2];
  for (int k = 0; k < 2; ++k) {
    const KernelsFor use(k == 0 ? CovarianceKernels::Portable : CovarianceKernels::Avx2Fma);
    Calibrator cal(sc.site, settings(Scheme::Backtracking, 1));
    for (const auto& s : samples) cal.push(s);
    r[k] = cal.run();
    ASSERT_TRUE(r[k].ok) << r[k].error;
  }
  const CalibVector a = r[0].estimate.to_vector(), b = r[1].estimate.to_vector();
  const CalibVector sa = r[0].sigma.to_vector(), sb = r[1].sigma.to_vector();
  double worst = 0.0;
  for (int i = 0; i < kNumCalibParams; ++i) {
    worst = std::max({worst, std::abs(a[i] - b[i]) / sa[i], std::abs(sa[i] - sb[i]) / sa[i]});
    EXPECT_LE(std::abs(a[i] - b[i]), 1e-6 * sa[i]) << calib_param_names()[i];
    EXPECT_LE(std::abs(sa[i] - sb[i]), 1e-6 * sa[i]) << calib_param_names()[i];
  }
  std::printf("AVX2/FMA vs portable kernels: %.2g sigma at most\n", worst);
}

TEST(Calibrator, BiasTemperatureColumnsAreTheBiasColumnsTimesTheTemperatureOffset) {
  // b(T) = b + k (T - T_ref): a coefficient error dk acts as a bias error
  // dk (T - T_ref), so its columns of F are the bias's times the offset, in
  // both time directions (the gyro bias's changes sign in reverse, Eq. 20).
  for (TimeDirection dir : {TimeDirection::Forward, TimeDirection::Reverse}) {
    StepFixture f;
    f.lp.direction = dir;
    f.lp.temperature_offset_c = 7.5;
    const StateMatrix F = error_dynamics(f.lp);
    const Mat3 gyro = F.block<3, 3>(idx::ATT, idx::GYRO_BIAS),
               accel = F.block<3, 3>(idx::VEL, idx::ACCEL_BIAS);
    EXPECT_TRUE((F.block<3, 3>(idx::ATT, idx::GYRO_BIAS_TEMP) == 7.5 * gyro));
    EXPECT_TRUE((F.block<3, 3>(idx::VEL, idx::ACCEL_BIAS_TEMP) == 7.5 * accel));
    // Nothing else: no other rows, and H does not see them.
    const double total = F.middleCols<6>(idx::BIAS_TEMP).cwiseAbs().sum();
    EXPECT_EQ(total, 7.5 * (gyro.cwiseAbs().sum() + accel.cwiseAbs().sum()));
    EXPECT_EQ(f.H.middleCols<6>(idx::BIAS_TEMP).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_NEAR(error_dynamics_blocks(F).temperature_offset_c, 7.5, 1e-14);
  }
}

TEST(Calibrator, FastTimeUpdatesMatchTheDenseReferenceOverARun) {
  // A closed-loop round (reverse, forward) of 600 s, the fast time updates
  // (two-speed mechanisation, composed covariance steps) against the dense
  // reference (each sample mechanised alone, dense 39x39 steps). The
  // covariance arithmetic alone agrees to round-off (the test above; over a
  // whole run 8e-9 sigma). What differs is the mechanisation's truncation
  // between 1 and 4 samples per navigation update, third order in the
  // rotation over a step (Navigation.ErrorFreeTable2SessionStaysOnTruth):
  // 6e-4 sigma at most, measured. The bound, 1e-2 sigma, is far below what
  // matters (a calibration's error is about one sigma) and catches a real
  // difference of method, such as the second-order rotation term (0.1
  // sigma without it).
  Scenario sc = short_scenario();
  sc.duration_s = 600.0;
  sc.path.steps.resize(6);
  sc.path.end_s = 600.0;
  Simulator sim(sc);
  std::vector<ImuSample> samples(sim.sample_count());
  for (auto& s : samples) sim.next(s);
  CalibrationResult r[2];
  for (int dense = 0; dense < 2; ++dense) {
    CalibrationSettings cs = settings(Scheme::Backtracking, 1);
    cs.filter.dense_reference = dense == 1;
    Calibrator cal(sc.site, cs);
    for (const auto& s : samples) cal.push(s);
    r[dense] = cal.run();
    ASSERT_TRUE(r[dense].ok) << r[dense].error;
  }
  const CalibVector a = r[0].estimate.to_vector(), b = r[1].estimate.to_vector();
  const CalibVector sa = r[0].sigma.to_vector(), sb = r[1].sigma.to_vector();
  double worst_rel = 0.0, worst_sigma = 0.0;
  for (int i = 0; i < kNumCalibParams; ++i) {
    worst_rel = std::max(worst_rel, std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), sb[i]));
    worst_sigma = std::max(worst_sigma, std::abs(a[i] - b[i]) / sb[i]);
    EXPECT_LE(std::abs(a[i] - b[i]), 1e-2 * sb[i]) << calib_param_names()[i];
    EXPECT_LE(std::abs(sa[i] - sb[i]), 1e-2 * sb[i]) << calib_param_names()[i];
  }
  std::printf("fast vs dense: %.2g relative, %.2g sigma at most\n", worst_rel, worst_sigma);
}

TEST(Calibrator, OnlineBacktrackingCatchesUpWithLiveData) {
  // Section 4 online: samples arrive from another thread while the calibrator
  // works; the reverse pass starts when the data reach t_c = 1000 s and the
  // forward pass then follows the live stream to its end.
  const Scenario sc = short_scenario();
  Simulator sim(sc);
  std::vector<ImuSample> all(sim.sample_count());
  for (auto& s : all) sim.next(s);
  CalibrationSettings cs;
  cs.filter.filter_rate_hz = 50.0;
  cs.online = true;
  cs.t_c_s = 1000.0;
  Calibrator cal(sc.site, cs);
  struct Watch : CalibrationObserver {
    double most_behind = 0.0;
    void on_progress(const CalibrationProgress& p) override {
      if (p.phase == Phase::Forward) most_behind = std::max(most_behind, p.behind_s);
    }
  } watch;
  std::thread producer([&] {
    for (std::size_t i = 0; i < all.size(); ++i) {
      cal.push(all[i]);
      // After t_c, 1000 samples (5 s of data) per millisecond: faster than
      // real time, slow enough that the forward pass waits for data.
      if (all[i].t_s > 1000.0 && i % 1000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    cal.finish();
  });
  const CalibrationResult r = cal.run(&watch);
  producer.join();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.passes.size(), 6u);
  // Reverse over the 1000 s there were at t_c, then every pass over all 1800 s.
  EXPECT_EQ(r.passes[0].measurements, 10000);
  for (std::size_t p = 1; p < r.passes.size(); ++p)
    EXPECT_EQ(r.passes[p].measurements, 18000) << "pass " << p;
  EXPECT_GT(watch.most_behind, 1.0);
  check(r, sc.truth, 3.0);
}

TEST(Calibrator, AbsurdSamplesAreExcludedAndReported) {
  // A spike of 1e6 rad/s and a NaN mid-log: both kept out, named with their
  // time, crossed as gaps; the parameters stay finite and within the loose limits.
  const Scenario sc = short_scenario();
  const std::vector<ImuSample> all = simulate(sc);
  const CalibrationSettings cs = settings(Scheme::Backtracking, 1);
  Calibrator cal(sc.site, cs);
  for (ImuSample s : all) {
    if (std::abs(s.t_s - 500.0) < 1e-9) s.dtheta_rad.x() = 1e6 * 0.005;
    if (std::abs(s.t_s - 900.0) < 1e-9) s.dv_m_s.z() = std::numeric_limits<double>::quiet_NaN();
    cal.push(s);
  }
  const CalibrationResult r = cal.run();
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0].rfind("sample rejected at t = 500.000000 s: angular rate 1000000", 0), 0u)
      << r.warnings[0];
  EXPECT_EQ(r.warnings[1], "sample rejected at t = 900.000000 s: non-finite value");
  EXPECT_TRUE(r.estimate.to_vector().allFinite());
  check(r, sc.truth, 3.0);

  // Mostly garbage: rejected with a message, not calibrated.
  Calibrator bad(sc.site, cs);
  for (std::size_t i = 0; i < 20000; ++i) {
    ImuSample s = all[i];
    if (i % 50 == 0) s.dtheta_rad.setConstant(std::numeric_limits<double>::infinity());
    bad.push(s);
  }
  const CalibrationResult rb = bad.run();
  EXPECT_FALSE(rb.ok);
  EXPECT_EQ(rb.error.rfind(
                "the data are not usable: 400 of 20000 samples are invalid, the first at t = 0.005000 s", 0),
            0u)
      << rb.error;
}

TEST(Calibrator, AccelerometerDelayIsEstimatedAndTheMisalignmentsStayAtTheCleanLevel) {
  // 0.5 ms of delay on the default session: state 39 finds it within 3 of
  // its sigma (6.7 us predicted on Table 2), and every parameter's error
  // stays within 3 sigma as on a clean log. Without the state the delay
  // pushes the misalignments out (rinscal-bench model: 2.8 and 3.2 RMS
  // error/sigma over 10 seeds); here the largest error is checked to exceed
  // 3 sigma, so the test also shows the effect is there.
  Scenario sc = short_scenario();
  sc.timing.accel_delay_s = units::us(500.0);
  const CalibrationResult on = calibrate(sc, checked());
  ASSERT_TRUE(on.ok) << on.error;
  const double delay_z = (on.estimate.accel_delay_s - sc.timing.accel_delay_s) / on.sigma.accel_delay_s;
  const CalibVector z_on =
      (on.estimate.to_vector() - sc.truth.to_vector()).cwiseQuotient(on.sigma.to_vector());
  CalibrationSettings off_settings = checked();
  off_settings.filter.estimate_accel_delay = false;
  const CalibrationResult off = calibrate(sc, off_settings);
  ASSERT_TRUE(off.ok) << off.error;
  const CalibVector z_off =
      (off.estimate.to_vector() - sc.truth.to_vector()).cwiseQuotient(off.sigma.to_vector());
  std::printf(
      "delay %.1f us, sigma %.1f us (%.2f sigma); largest |error/sigma| %.2f with the state, %.2f without\n",
      units::to_us(on.estimate.accel_delay_s), units::to_us(on.sigma.accel_delay_s), delay_z,
      z_on.cwiseAbs().maxCoeff(), z_off.cwiseAbs().maxCoeff());
  EXPECT_LT(std::abs(delay_z), 3.0);
  EXPECT_LT(on.sigma.accel_delay_s, units::us(20.0));
  EXPECT_LT(z_on.cwiseAbs().maxCoeff(), 3.0);
  EXPECT_GT(z_off.cwiseAbs().maxCoeff(), 3.0);
  EXPECT_EQ(off.sigma.accel_delay_s, 0.0);
  EXPECT_EQ(off.estimate.accel_delay_s, 0.0);
  // The model check: the delay's model passes; the one without it finds the
  // delay in the data beyond kMaxDelayZ, and the verdict is a rejection.
  std::printf("model check without the state: %s\n", off.model_check.reason.c_str());
  EXPECT_TRUE(on.model_check.made && on.model_check.passed) << on.model_check.reason;
  EXPECT_TRUE(off.model_check.delay_tested);
  EXPECT_GT(off.model_check.delay_z, kMaxDelayZ);
  EXPECT_NEAR(off.model_check.delay_s, sc.timing.accel_delay_s, units::us(30.0));
  EXPECT_FALSE(off.model_check.passed);
  EXPECT_FALSE(judge_calibration(default_limits(), off, std::nullopt).passed);
  EXPECT_TRUE(judge_calibration(default_limits(), on, std::nullopt).passed);
}

TEST(Calibrator, BiasDriftFoundInTheDataGivesTheEndOfSessionBiases) {
  // The linear warm-up of docs/accuracy.md: 0.01 deg/h and 20 ug over the
  // 30 minutes. With the defaults the model check finds it (its chi^2 over
  // the six biases beyond kMaxDriftChi2), the biases are then estimated as
  // random walks and the reported ones are those at the end, within 3 sigma.
  // Held constant ("off"), the accelerometer biases land between the start
  // and the end and miss the end by more (rinscal-bench model: 12 RMS
  // error/sigma over 10 seeds): the check rejects that run. On a clean log
  // the check passes and leaves the constant-bias result.
  Scenario sc = short_scenario();
  sc.gyro_warm_up.rate_per_s = Vec3::Constant(units::deg_per_h(0.01) / sc.duration_s);
  sc.accel_warm_up.rate_per_s = Vec3::Constant(units::ug(20.0) / sc.duration_s);
  ImuErrors end = sc.truth;
  end.gyro_bias += sc.gyro_warm_up.rate_per_s * sc.duration_s;
  end.accel_bias += sc.accel_warm_up.rate_per_s * sc.duration_s;
  CalibrationSettings constant = checked();
  constant.filter.estimate_bias_drift = false;
  const CalibrationResult found = calibrate(sc, checked());
  const CalibrationResult off = calibrate(sc, constant);
  const CalibrationResult clean = calibrate(short_scenario(), checked());
  ASSERT_TRUE(found.ok && off.ok && clean.ok);
  const Vec3 z_found = (found.estimate.accel_bias - end.accel_bias).cwiseQuotient(found.sigma.accel_bias);
  const Vec3 z_off = (off.estimate.accel_bias - end.accel_bias).cwiseQuotient(off.sigma.accel_bias);
  const CalibVector all =
      (found.estimate.to_vector() - end.to_vector()).cwiseQuotient(found.sigma.to_vector());
  std::printf(
      "accel bias error/sigma against the end: drift found %.2f %.2f %.2f, constant %.2f %.2f %.2f; "
      "largest of all with drift %.2f; chi2 %.1f drifting, %.1f clean (bound %.1f)\n",
      z_found.x(), z_found.y(), z_found.z(), z_off.x(), z_off.y(), z_off.z(), all.cwiseAbs().maxCoeff(),
      found.model_check.drift_chi2, clean.model_check.drift_chi2, kMaxDriftChi2);
  EXPECT_TRUE(found.model_check.drift_found);
  EXPECT_TRUE(found.model_check.passed);
  EXPECT_LT(all.cwiseAbs().maxCoeff(), 3.0);
  EXPECT_GT(z_off.cwiseAbs().maxCoeff(), 3.0);
  EXPECT_FALSE(off.model_check.passed);
  EXPECT_GT(off.model_check.drift_chi2, kMaxDriftChi2);
  EXPECT_NE(off.model_check.reason.find("the biases drift"), std::string::npos) << off.model_check.reason;
  EXPECT_FALSE(judge_calibration(default_limits(), off, std::nullopt).passed);
  EXPECT_TRUE(clean.model_check.made && clean.model_check.passed);
  EXPECT_FALSE(clean.model_check.drift_found);
  EXPECT_LT(clean.model_check.drift_chi2, kMaxDriftChi2);
}

// The zero-velocity rows assume the base moves by at most the default
// measurement noise (0.3 mm/s per axis). A base vibrating by that much
// reads about 1 per velocity row and passes the consistency check; one
// vibrating by 1 mm/s reads about 10 and fails it, the problem naming the
// setting and at least the size the innovations ask for.
TEST(Calibrator, ABaseMovingMoreThanTheMeasurementNoiseFailsTheConsistencyCheck) {
  Scenario sc = short_scenario();
  sc.rate_hz = 100.0;
  const double assumed = FilterSettings{}.meas_velocity_sigma_m_s;
  for (const double vibration : {assumed, 1e-3}) {
    sc.base_vibration.velocity_rms_m_s = vibration;
    const CalibrationResult r = calibrate(sc, settings(Scheme::Backtracking, 1));
    ASSERT_TRUE(r.ok) << r.error;
    const double nis = r.passes.back().velocity_nis();
    std::printf("base %.1f mm/s: velocity NIS %.2f per row, %zu problem(s)\n", vibration * 1e3, nis,
                r.consistency.problems.size());
    if (vibration == assumed) {
      // White measurement noise of the assumed size reads 1, less the part
      // the filter's own velocity error takes (0.1 on a still base).
      EXPECT_GT(nis, 0.7);
      EXPECT_LT(nis, kMaxNisPerRow);
      EXPECT_TRUE(r.consistency.ok) << r.consistency.problems.front();
      continue;
    }
    EXPECT_GT(nis, 5.0);
    ASSERT_FALSE(r.consistency.ok);
    EXPECT_NE(r.consistency.problems.front().find("velocity innovations"), std::string::npos)
        << r.consistency.problems.front();
    EXPECT_NE(r.consistency.problems.front().find("measurement.velocity_sigma_m_s (0.0003 m/s)"),
              std::string::npos)
        << r.consistency.problems.front();
  }
}
