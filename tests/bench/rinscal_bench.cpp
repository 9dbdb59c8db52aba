// rinscal-bench accuracy [--seeds N] [--rate HZ]: the default 30-minute
// session through the backtracking and the traditional scheme, seed after
// seed, printing a Table 4-shaped table for the first seed and, over all
// seeds, the RMS error and RMS(error/sigma) per parameter for both schemes.
//
// rinscal-bench perf: the covariance time and measurement updates of one
// measurement interval and the mechanisation per sample, fast and dense
// reference (ratios in the same run); the 30-minute session end to end at
// 200, 1000 and 2000 Hz (backtracking with 3 and 1 rounds, traditional, and
// at 1000 Hz the dense reference; samples per second, real-time factor) with
// the split of the 1000 Hz run by stage; simulator throughput, peak resident
// memory, log reader speeds, and the scaling with session length.
//
// rinscal-bench verify: the shipped 4-hour 200 Hz verification scenario
// written to a native log (streamed), then verified from the file as
// rinscal --batch --verify does (both navigations in one pass over the
// streamed log): wall time and peak resident memory; the figures with the
// estimate of the default 30-minute session (calibrated at 200 Hz as
// the CTest version, tests/support/default_calibration.h), without
// compensation, and, in a second pass, with the simulated truth.
//
// rinscal-bench noise [--seeds N] [--rate HZ] [--rounds N]: consistency
// outside the default noise. The default session with its white noise scaled
// by 0.3, 1 and 3, each seed calibrated with the filter's noise fixed at the
// defaults and with the noise it identifies from the log (the simulator's
// noise is never told to the filter); RMS(error/sigma) per parameter group and
// overall, the largest |error/sigma|, and how many sessions the default
// limits accept, and of those how many with an error beyond 3 sigma.
// --with-truth adds the filter told the simulated noise (what identification
// could at best do).
//
// rinscal-bench rounds [--seeds N] [--rate HZ] [--rounds MAX]: the gain per
// backtracking round (1 to MAX, default 4) at 0.3, 1 and 3 times the default
// noise: RMS error per group and RMS(error/sigma), and the time per round.
//
// rinscal-bench design [--seeds N] [--rate HZ] [--rounds MAX]: the shortest path the
// designer finds that meets the default limits' 1-sigma at the default noise
// (rinscal/calibration/path_design.h), its predicted sigma per group beside
// Table 2's, and a Monte Carlo of it: N seeds (default 10) simulated with
// the default scenario's truth and calibrated by the real Calibrator
// (default settings, noise identified, MAX rounds, default 5: the estimate
// after each round is shown), per group RMS(error / predicted sigma) after
// each round and RMS(error / reported sigma) after the default 3; Table 2
// calibrated with the same seeds beside it (the default rounds), and of
// each how many seeds the default limits accept and the gyro noise the
// filter took.
//
// rinscal-bench model [--seeds N] [--rate HZ] [--case NAME] [--model NAME] [--drift-scale S]: real units'
// effects beyond the error model (simulation/simulator.h: SensorTiming,
// WarmUpDrift, GimbalErrors) on the default session, each case over N seeds
// (default 10) at 200 Hz by default, calibrated three ways: "defaults" (the
// accelerometer delay as state 39, the biases constant), "both" (the biases
// as random walks too) and "off" (settings "model": {"accel_delay": "off",
// "bias_drift": "off"}, the paper's 39 states); --model NAME runs one of
// them; --drift-scale S multiplies the bias drift's default strengths. Reported: RMS(error/sigma) per
// parameter group and overall (the 30 parameters), the largest |error/sigma|, the accept rate of the default
// limits and how many of those accepted have an error beyond 3 sigma, the NIS per row, and the delay's RMS
// error, its mean sigma and RMS(error/sigma); below each row the RMS error per group in its user unit
// (group_name). The biases are judged against the truth at the end of the session. --case runs one case:
// clean, delay-0.1ms, delay-0.5ms, delay-1ms, drift-linear, drift-exp, non-orthogonal, encoder-scale,
// encoder-delay.
//
// rinscal-bench thermal [--seeds N] [--rate HZ]: N campaigns (default 4) of
// five plateaus fitted by the thermal fit, a prediction at an unseen
// temperature and a verification there (thermal_study.cpp).
//
// rinscal-bench repeatability [--seeds N] [--rate HZ] [--meas-velocity-sigma
// M_S] [--meas-position-sigma M]: N sessions (default 20) of one unit with
// different noise, the sd of each parameter over them against its mean sigma
// (repeatability_study.cpp).
// rinscal-bench archive [--sessions N ...] [--backend sqlite|pg|both]: the
// session archive filled with N sessions (default 10,000 and 100,000) on an
// SQLite file and a private PostgreSQL server; the archive browser, the unit
// filter, --list-sessions --unit, --unit-history, --db-push and the size per
// session, schema 6 against schema 7 (archive_study.cpp).
//
// rinscal-bench traditional-time [--seeds N] [--rate HZ]: how long a session
// the traditional scheme needs to reach the accuracy backtracking reaches in
// 30 minutes: Table 2 repeated 1, 2 and 3 times (30, 60, 90 minutes), RMS
// error per parameter group over the seeds.
#include <sys/resource.h>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/native_log.h"

#include "archive_study.h"
#include "default_calibration.h"
#include "filter_step.h"
#include "repeatability_study.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/calibration/path_design.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/verification/free_navigation.h"
#include "thermal_study.h"

using namespace rinscal;

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: rinscal-bench accuracy|traditional-time [--seeds N] [--rate HZ] | perf\n"
               "       rinscal-bench noise [--seeds N] [--rate HZ] [--rounds N] [--with-truth] "
               "[--meas-velocity-sigma M_S]"
               " [--meas-position-sigma M]\n"
               "       rinscal-bench rounds [--seeds N] [--rate HZ] [--rounds MAX]\n"
               "       rinscal-bench design [--seeds N] [--rate HZ] [--rounds MAX]\n"
               "       rinscal-bench model [--seeds N] [--rate HZ] [--case NAME] [--model defaults|both|off] "
               "[--drift-scale S]\n"
               "       rinscal-bench thermal [--seeds N] [--rate HZ]\n"
               "       rinscal-bench repeatability [--seeds N] [--rate HZ] [--meas-velocity-sigma M_S] "
               "[--meas-position-sigma M] [--base-vibration M_S]\n"
               "       rinscal-bench archive [--sessions N ...] [--backend sqlite|pg|both]\n"
               "       rinscal-bench verify\n");
  return 2;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in kB on Linux
}

// Simulates `sc` straight into a calibrator (no copy) and runs it.
struct EndToEnd {
  double simulate_s = 0.0, calibrate_s = 0.0, identify_s = 0.0;
  std::size_t samples = 0;
  int passes = 0;
};
EndToEnd end_to_end(const Scenario& sc, Scheme scheme, int rounds = CalibrationSettings{}.rounds,
                    bool dense = false) {
  EndToEnd e;
  CalibrationSettings cs;
  cs.scheme = scheme;
  cs.rounds = rounds;
  cs.filter.dense_reference = dense;
  Calibrator cal(sc.site, cs);
  Simulator sim(sc);
  auto t0 = std::chrono::steady_clock::now();
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  e.simulate_s = seconds_since(t0);
  e.samples = cal.samples().size();
  t0 = std::chrono::steady_clock::now();
  const CalibrationResult r = cal.run();
  e.calibrate_s = seconds_since(t0);
  if (!r.ok) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    std::exit(3);
  }
  e.passes = static_cast<int>(r.passes.size());
  // The noise identification run() starts with, timed again on its own.
  t0 = std::chrono::steady_clock::now();
  identify_noise(cal.samples(), e.samples, cs.static_rate_threshold_rad_s);
  e.identify_s = seconds_since(t0);
  return e;
}

template <class F>
double per_call_us(int calls, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < calls; ++i) f();
  return seconds_since(t0) / calls * 1e6;
}

int perf() {
  // Per measurement interval of the default filter (10 covariance steps of
  // 10 ms, one measurement update) and per sample of the mechanisation:
  // a covariance with the filter's scales, F and H of a turning gimbal.
  // Index 0: the fast updates with the kernels this CPU runs (AVX2/FMA
  // where it has them), 1: the dense reference, 2: the fast updates with the
  // portable kernels.
  const CovarianceKernels kernels = covariance_kernels();
  const bool avx2 = kernels == CovarianceKernels::Avx2Fma;
  double interval_us[3], update_us[3], mech_ns[2];
  {
    const rinscal::testing::FilterStep step;
    for (int run = 0; run < 3; ++run) {
      const bool dense = run == 1;
      set_covariance_kernels(run == 2 ? CovarianceKernels::Portable : kernels);
      StateMatrix P = step.P;
      CovarianceInterval interval;
      interval_us[run] = per_call_us(2000, [&] {
        step.interval_time_updates(P, dense, interval);
        P = step.P;  // keep the numbers in range
      });
      GainMatrix K;
      Innovation S;
      update_us[run] = per_call_us(20000, [&] {
        P = step.P;
        update_covariance(P, step.H, step.r, dense, K, S);
      });
    }
    set_covariance_kernels(kernels);
    // The mechanisation of a turning gimbal at 1000 Hz, with the compensation:
    // each sample its own update (dense reference) or 10 per update.
    const Compensation comp(default_scenario().truth);
    for (int dense = 0; dense < 2; ++dense) {
      NavState init;
      init.position = default_scenario().site;
      Strapdown ins(init, TimeDirection::Forward);
      const Vec3 w(0.17, 0.01, 0.0), f(0.1, 0.2, 9.8);
      long k = 0;
      mech_ns[dense] = 1e3 * per_call_us(2000000, [&] {
                         Vec3 dth, dv;
                         comp.apply(w * 1e-3, f * 1e-3, 1e-3, dth, dv);
                         ins.add_sample(dth, dv, 1e-3);
                         if (dense || ++k % 10 == 0) ins.complete_update();
                       });
    }
    std::printf("per measurement interval (10 covariance steps of 10 ms, one update) and per sample:\n");
    std::printf("  (fast: %s kernels)\n", avx2 ? "AVX2/FMA" : "portable, this CPU has no AVX2/FMA");
    std::printf(
        "  covariance time updates: dense %7.2f us, fast %7.2f us, %.1fx; portable kernels %7.2f us\n",
        interval_us[1], interval_us[0], interval_us[1] / interval_us[0], interval_us[2]);
    std::printf(
        "  measurement update:      dense %7.2f us, fast %7.2f us, %.1fx; portable kernels %7.2f us\n",
        update_us[1], update_us[0], update_us[1] / update_us[0], update_us[2]);
    std::printf("  mechanisation:           one sample per update %5.0f ns, 10 per update %5.0f ns, %.1fx\n",
                mech_ns[1], mech_ns[0], mech_ns[1] / mech_ns[0]);
  }

  // End to end: the default 30-minute session at 200, 1000 and 2000 Hz.
  const Scenario base = default_scenario();
  std::printf(
      "\n30-minute session, the default 3 rounds unless said (time in the calibrator, not simulating):\n");
  std::printf("%7s %-28s %9s %8s %14s %11s\n", "rate", "run", "samples", "time_s", "M_samples/s*pass",
              "real_time");
  for (double rate : {200.0, 1000.0, 2000.0}) {
    Scenario sc = base;
    sc.rate_hz = rate;
    struct Run {
      const char* name;
      Scheme scheme;
      int rounds;
      bool dense;
      bool portable = false;  // the portable kernels where the CPU has AVX2/FMA: the figure before them
    };
    std::vector<Run> runs = {{"backtracking", Scheme::Backtracking, 3, false},
                             {"backtracking, 1 round", Scheme::Backtracking, 1, false},
                             {"traditional", Scheme::Traditional, 1, false}};
    if (rate == 1000.0 && avx2)
      runs.push_back({"backtracking, portable kernels", Scheme::Backtracking, 3, false, true});
    if (rate == 1000.0) runs.push_back({"backtracking, dense reference", Scheme::Backtracking, 3, true});
    for (const Run& run : runs) {
      set_covariance_kernels(run.portable ? CovarianceKernels::Portable : kernels);
      const EndToEnd e = end_to_end(sc, run.scheme, run.rounds, run.dense);
      set_covariance_kernels(kernels);
      std::printf("%5.0f Hz %-28s %9zu %8.2f %14.2f %10.0fx\n", rate, run.name, e.samples, e.calibrate_s,
                  e.passes * e.samples / e.calibrate_s / 1e6, sc.duration_s / e.calibrate_s);
      if (rate == 1000.0 && run.rounds == 3 && !run.dense && !run.portable) {
        // Where the time goes: the per-call figures above times the calls.
        const double passes = e.passes, seconds = sc.duration_s;
        const double mech = passes * e.samples * mech_ns[0] * 1e-9;
        const double tu = passes * seconds * 10.0 * interval_us[0] * 1e-6;
        const double mu = passes * seconds * 10.0 * update_us[0] * 1e-6;
        std::printf(
            "         split, estimated as the per-call figures above times the calls: mechanisation %.2f s,"
            " covariance time updates %.2f s, measurement updates %.2f s, noise identification %.2f s"
            " (timed); %.2f s of the %.2f s measured\n",
            mech, tu, mu, e.identify_s, mech + tu + mu + e.identify_s, e.calibrate_s);
      }
    }
  }

  const EndToEnd bt = end_to_end(base, Scheme::Backtracking);
  std::printf(
      "  simulator: %.2f M samples/s; peak resident memory of this bench (the 2000 Hz session: 3.6 M "
      "samples): %.0f MB\n",
      bt.samples / bt.simulate_s / 1e6, peak_rss_mb());

  // Log readers on the same session.
  {
    Simulator sim(base);
    ImuLog log;
    log.header.rate_hz = base.rate_hz;
    log.header.site = base.site;
    log.header.has_gimbal = true;
    log.samples.resize(sim.sample_count());
    for (auto& s : log.samples) sim.next(s);
    const std::string dir = std::filesystem::temp_directory_path().string();
    const std::string rlog = dir + "/rinscal-bench.rlog", csv = dir + "/rinscal-bench.csv";
    write_native_log(log, rlog);
    write_imu_csv(log, csv);
    for (const auto& [name, file] : {std::pair{"native log", rlog}, std::pair{"IMU CSV   ", csv}}) {
      const double mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
      const auto t0 = std::chrono::steady_clock::now();
      const ImuLog back = read_log(file);
      const double secs = seconds_since(t0);
      std::printf("  %s reader: %.0f MB in %.2f s, %.0f MB/s (%zu samples)\n", name, mb, secs, mb / secs,
                  back.samples.size());
      std::filesystem::remove(file);
    }
  }

  // Scaling: processing time must grow linearly with samples.
  std::printf("\nscaling (backtracking, one round)\n%10s %8s %12s %10s %14s\n", "length", "rate", "samples",
              "time_s", "us_per_sample");
  const RotationPath t2 = table2_path();
  for (const auto& [minutes, rate] : {std::pair{10, 1000.0}, std::pair{30, 1000.0}, std::pair{60, 1000.0}}) {
    Scenario sc = base;
    sc.rate_hz = rate;
    sc.duration_s = sc.path.end_s = 60.0 * minutes;
    sc.path.steps.clear();
    // Table 2's steps, repeated or cut to the length.
    for (int rep = 0; rep * 1800.0 < sc.duration_s; ++rep)
      for (RotationStep st : t2.steps) {
        st.start_s += 1800.0 * rep;
        if (st.start_s + step_duration_s(st) < sc.duration_s - 60.0) sc.path.steps.push_back(st);
      }
    const EndToEnd e = end_to_end(sc, Scheme::Backtracking, 1);
    std::printf("%7d min %6.0f Hz %12zu %10.2f %14.3f\n", minutes, rate, e.samples, e.calibrate_s,
                e.calibrate_s / (e.passes * e.samples) * 1e6);
  }
  return 0;
}

Scenario seeded(const Scenario& base, int seed, double rate_hz) {
  Scenario sc = base;
  sc.rate_hz = rate_hz;
  const auto b = static_cast<std::uint64_t>(seed);
  sc.seeds = {4 * b + 1, 4 * b + 2, 4 * b + 3, 4 * b + 4};
  return sc;
}

CalibrationResult calibrate(const Site& site, Scheme scheme, const std::vector<ImuSample>& samples,
                            std::size_t n, double* seconds) {
  CalibrationSettings cs;
  cs.scheme = scheme;
  Calibrator cal(site, cs);
  for (std::size_t i = 0; i < n; ++i) cal.push(samples[i]);
  const auto t0 = std::chrono::steady_clock::now();
  CalibrationResult r = cal.run();
  if (seconds) *seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r.ok) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    std::exit(3);
  }
  return r;
}

const char* group_name(ParamGroup g) {
  switch (g) {
    case ParamGroup::GyroScale:
      return "gyro scale (ppm)";
    case ParamGroup::GyroMisalignment:
      return "gyro misalignment (arcsec)";
    case ParamGroup::GyroBias:
      return "gyro bias (deg/h)";
    case ParamGroup::AccelScale:
      return "accel scale (ppm)";
    case ParamGroup::AccelMisalignment:
      return "accel misalignment (arcsec)";
    case ParamGroup::AccelQuadratic:
      return "accel quadratic (ug/g^2)";
    case ParamGroup::InnerLever:
      return "inner lever arm (mm)";
    case ParamGroup::AccelBias:
      return "accel bias (ug)";
    case ParamGroup::OuterLever:
      return "outer lever arm (mm)";
  }
  return "";
}

int traditional_time(int seeds, double rate_hz) {
  Scenario base = default_scenario();
  // Table 2 again after each 1800 s: it ends where it starts (ENU).
  const RotationPath t2 = table2_path();
  for (int rep = 1; rep < 3; ++rep)
    for (RotationStep s : t2.steps) {
      s.start_s += 1800.0 * rep;
      base.path.steps.push_back(s);
    }
  base.path.end_s = base.duration_s = 5400.0;
  const CalibVector truth = base.truth.to_vector();
  constexpr int kGroups = 9;
  // [0]: backtracking 30 min; [1..3]: traditional 30, 60, 90 min.
  double sq[4][kGroups] = {};
  int count[kGroups] = {};
  for (int i = 0; i < kNumCalibParams; ++i) ++count[static_cast<int>(calib_param_units()[i].group)];
  std::printf("traditional vs backtracking, %.0f Hz, %d seed(s)\n", rate_hz, seeds);
  for (int seed = 0; seed < seeds; ++seed) {
    const Scenario sc = seeded(base, seed, rate_hz);
    Simulator sim(sc);
    std::vector<ImuSample> samples(sim.sample_count());
    for (auto& s : samples) sim.next(s);
    const std::size_t per30 = samples.size() / 3;
    const CalibrationResult runs[4] = {calibrate(sc.site, Scheme::Backtracking, samples, per30, nullptr),
                                       calibrate(sc.site, Scheme::Traditional, samples, per30, nullptr),
                                       calibrate(sc.site, Scheme::Traditional, samples, 2 * per30, nullptr),
                                       calibrate(sc.site, Scheme::Traditional, samples, 3 * per30, nullptr)};
    for (int m = 0; m < 4; ++m) {
      const CalibVector e = runs[m].estimate.to_vector() - truth;
      for (int i = 0; i < kNumCalibParams; ++i) {
        const ParamUnit& u = calib_param_units()[i];
        sq[m][static_cast<int>(u.group)] += std::pow(e[i] / u.si_per_unit, 2);
      }
    }
    std::fprintf(stderr, "seed %d done\n", seed);
  }
  std::printf("%-28s %12s %12s %12s %12s  %s\n", "RMS error per group", "backtr 30'", "trad 30'", "trad 60'",
              "trad 90'", "traditional reaches backtracking at");
  for (int g = 0; g < kGroups; ++g) {
    double rms[4];
    for (int m = 0; m < 4; ++m) rms[m] = std::sqrt(sq[m][g] / (count[g] * seeds));
    const char* reach = rms[1] <= rms[0]   ? "30 min"
                        : rms[2] <= rms[0] ? "60 min"
                        : rms[3] <= rms[0] ? "90 min"
                                           : "> 90 min";
    std::printf("%-28s %12.5f %12.5f %12.5f %12.5f  %s\n", group_name(static_cast<ParamGroup>(g)), rms[0],
                rms[1], rms[2], rms[3], reach);
  }
  return 0;
}

// Truth: the filter is told the simulated noise (the best identification could do).
enum class NoiseMode { Defaults, Identified, Truth };
const char* mode_name(NoiseMode m) {
  return m == NoiseMode::Defaults     ? "fixed defaults"
         : m == NoiseMode::Identified ? "identified"
                                      : "told truth";
}

int noise_study(int seeds, double rate_hz, int rounds, double meas_v, double meas_p, bool with_truth) {
  constexpr int kGroups = 9;
  const double scales[] = {0.3, 1.0, 3.0};
  const NoiseMode modes[] = {NoiseMode::Defaults, NoiseMode::Identified, NoiseMode::Truth};
  constexpr int kModes = 3;
  const AcceptanceLimits limits = default_limits();
  std::printf("noise study: default session at %.0f Hz, %d seed(s) per noise level, %d round(s)\n", rate_hz,
              seeds, rounds);
  std::printf("%5s %-15s", "noise", "filter noise");
  for (int g = 0; g < kGroups; ++g) std::printf(" %6.6s", group_name(static_cast<ParamGroup>(g)));
  std::printf(" %7s %7s %8s %9s %8s %8s %8s\n", "overall", "max|z|", "accepted", "acc>3sig", "NIS/row",
              "NIS vel", "NIS pos");
  for (double scale : scales) {
    Scenario base = default_scenario();
    base.sensors.gyro_arw_rad_sqrt_s *= scale;
    base.sensors.accel_vrw_m_s_sqrt_s *= scale;
    const CalibVector truth = base.truth.to_vector();
    double sq[kModes][kGroups] = {}, sq_all[kModes] = {}, zmax[kModes] = {}, nis[kModes] = {},
           nis_v[kModes] = {}, nis_p[kModes] = {};
    int accepted[kModes] = {}, contradicted[kModes] = {}, count[kGroups] = {};
    for (int i = 0; i < kNumCalibParams; ++i) ++count[static_cast<int>(calib_param_units()[i].group)];
    for (int seed = 0; seed < seeds; ++seed) {
      const Scenario sc = seeded(base, 100 + seed, rate_hz);
      Simulator sim(sc);
      std::vector<ImuSample> samples(sim.sample_count());
      for (auto& smp : samples) sim.next(smp);
      for (int m = 0; m < kModes; ++m) {
        if (modes[m] == NoiseMode::Truth && !with_truth) continue;
        CalibrationSettings cs;
        cs.identify_noise = modes[m] == NoiseMode::Identified;
        cs.rounds = rounds;
        if (meas_v > 0) cs.filter.meas_velocity_sigma_m_s = meas_v;
        if (meas_p > 0) cs.filter.meas_position_sigma_m = meas_p;
        if (modes[m] == NoiseMode::Truth) match_sensor_noise(cs, sc.sensors);
        Calibrator cal(sc.site, cs);
        for (const ImuSample& smp : samples) cal.push(smp);
        const CalibrationResult r = cal.run();
        if (!r.ok) {
          std::fprintf(stderr, "%s\n", r.error.c_str());
          return 3;
        }
        const CalibVector z = (r.estimate.to_vector() - truth).cwiseQuotient(r.sigma.to_vector());
        for (int i = 0; i < kNumCalibParams; ++i)
          sq[m][static_cast<int>(calib_param_units()[i].group)] += z[i] * z[i];
        sq_all[m] += z.squaredNorm();
        const double zm = z.cwiseAbs().maxCoeff();
        zmax[m] = std::max(zmax[m], zm);
        // The verdict as rinscal gives it: the limits, and the sigma's consistency with the data.
        const AcceptanceResult verdict = judge_calibration(limits, r, std::nullopt);
        const bool ok = verdict.passed;
        accepted[m] += ok;
        contradicted[m] += ok && zm > 3.0;
        const double passes = static_cast<double>(r.passes.size());
        for (const PassSummary& p : r.passes) {
          nis[m] += p.mean_nis / kMeasurementRows / passes;
          nis_v[m] += p.velocity_nis() / passes;
          nis_p[m] += p.position_nis() / passes;
        }
      }
      std::fprintf(stderr, "noise x%.1f seed %d done\n", scale, seed);
    }
    for (int m = 0; m < kModes; ++m) {
      if (modes[m] == NoiseMode::Truth && !with_truth) continue;
      std::printf("%4.1fx %-15s", scale, mode_name(modes[m]));
      for (int g = 0; g < kGroups; ++g) std::printf(" %6.2f", std::sqrt(sq[m][g] / (count[g] * seeds)));
      std::printf(" %7.2f %7.1f %5d/%-2d %9d %8.3f %8.3f %8.3f\n",
                  std::sqrt(sq_all[m] / (kNumCalibParams * seeds)), zmax[m], accepted[m], seeds,
                  contradicted[m], nis[m] / seeds, nis_v[m] / seeds, nis_p[m] / seeds);
    }
    std::fflush(stdout);
  }
  return 0;
}

// The gain per backtracking round: each seed calibrated once with
// `max_rounds` rounds, the estimate read at the end of every forward pass
// (round k ends there exactly as a run with k rounds would). Per noise level
// and round, the RMS error per group in its unit, RMS(error/sigma) overall
// (sigma is the first pass's, the same for every number of rounds) and the
// largest |error/sigma|.
int rounds_study(int seeds, double rate_hz, int max_rounds) {
  constexpr int kGroups = 9;
  std::printf("rounds study: default session at %.0f Hz, %d seed(s) per noise level, identified noise\n",
              rate_hz, seeds);
  std::printf("%5s %6s", "noise", "rounds");
  for (int g = 0; g < kGroups; ++g) std::printf(" %6.6s", group_name(static_cast<ParamGroup>(g)));
  std::printf(" %7s %7s\n", "z_all", "max|z|");
  int count[kGroups] = {};
  for (int i = 0; i < kNumCalibParams; ++i) ++count[static_cast<int>(calib_param_units()[i].group)];
  double seconds = 0.0;
  int runs = 0;
  for (double scale : {0.3, 1.0, 3.0}) {
    Scenario base = default_scenario();
    base.sensors.gyro_arw_rad_sqrt_s *= scale;
    base.sensors.accel_vrw_m_s_sqrt_s *= scale;
    const CalibVector truth = base.truth.to_vector();
    std::vector<std::array<double, kGroups>> sq(max_rounds);
    std::vector<double> sq_z(max_rounds, 0.0), z_max(max_rounds, 0.0);
    for (int seed = 0; seed < seeds; ++seed) {
      const Scenario sc = seeded(base, 200 + seed, rate_hz);
      Simulator sim(sc);
      std::vector<ImuSample> samples(sim.sample_count());
      for (auto& smp : samples) sim.next(smp);
      CalibrationSettings cs;
      cs.rounds = max_rounds;
      Calibrator cal(sc.site, cs);
      for (const ImuSample& smp : samples) cal.push(smp);
      const auto t0 = std::chrono::steady_clock::now();
      const CalibrationResult r = cal.run();
      seconds += seconds_since(t0);
      ++runs;
      if (!r.ok) {
        std::fprintf(stderr, "%s\n", r.error.c_str());
        return 3;
      }
      for (int k = 0; k < max_rounds; ++k) {
        const CalibVector e = r.passes[2 * k + 1].estimate.to_vector() - truth;
        const CalibVector z = e.cwiseQuotient(r.sigma.to_vector());
        for (int i = 0; i < kNumCalibParams; ++i) {
          const ParamUnit& u = calib_param_units()[i];
          sq[k][static_cast<int>(u.group)] += std::pow(e[i] / u.si_per_unit, 2);
        }
        sq_z[k] += z.squaredNorm();
        z_max[k] = std::max(z_max[k], z.cwiseAbs().maxCoeff());
      }
      std::fprintf(stderr, "noise x%.1f seed %d done\n", scale, seed);
    }
    for (int k = 0; k < max_rounds; ++k) {
      std::printf("%4.1fx %6d", scale, k + 1);
      for (int g = 0; g < kGroups; ++g) std::printf(" %6.3f", std::sqrt(sq[k][g] / (count[g] * seeds)));
      std::printf(" %7.2f %7.1f\n", std::sqrt(sq_z[k] / (kNumCalibParams * seeds)), z_max[k]);
    }
    std::fflush(stdout);
  }
  std::printf("calibration time: %.2f s per run of %d rounds, %.2f s per round\n", seconds / runs, max_rounds,
              seconds / runs / max_rounds);
  return 0;
}

int accuracy(int seeds, double rate_hz) {
  const Scenario base = default_scenario();
  const CalibVector truth = base.truth.to_vector();
  CalibVector sq_err[2], sq_z[2];
  for (auto& v : sq_err) v.setZero();
  for (auto& v : sq_z) v.setZero();
  double seconds[2] = {0, 0};
  std::printf("default scenario at %.0f Hz, %d seed(s)\n", rate_hz, seeds);
  for (int seed = 0; seed < seeds; ++seed) {
    const Scenario sc = seeded(base, seed, rate_hz);
    Simulator sim(sc);
    std::vector<ImuSample> samples(sim.sample_count());
    for (auto& s : samples) sim.next(s);
    CalibrationResult r[2];
    for (int m = 0; m < 2; ++m) {
      r[m] = calibrate(sc.site, m == 0 ? Scheme::Backtracking : Scheme::Traditional, samples, samples.size(),
                       &seconds[m]);
      const CalibVector e = r[m].estimate.to_vector() - truth;
      sq_err[m] += e.cwiseAbs2();
      sq_z[m] += e.cwiseQuotient(r[m].sigma.to_vector()).cwiseAbs2();
    }
    if (seed == 0) {
      std::printf("\nseed 0, Table 4 shape (user units)\n%-24s %11s %11s %11s %9s %9s %9s %7s\n", "parameter",
                  "truth", "backtrack", "tradition", "err_bt", "err_tr", "sigma", "unit");
      const CalibVector bt = r[0].estimate.to_vector(), tr = r[1].estimate.to_vector(),
                        sg = r[0].sigma.to_vector();
      for (int i = 0; i < kNumCalibParams; ++i) {
        const double k = calib_param_units()[i].si_per_unit;
        std::printf("%-24s %11.4f %11.4f %11.4f %9.4f %9.4f %9.4f %7s\n", calib_param_names()[i],
                    truth[i] / k, bt[i] / k, tr[i] / k, (bt[i] - truth[i]) / k, (tr[i] - truth[i]) / k,
                    sg[i] / k, calib_param_units()[i].unit);
      }
    }
    std::fflush(stdout);
  }
  std::printf("\nover %d seed(s): RMS error and RMS(error/sigma)\n%-24s %10s %10s %8s %8s %7s\n", seeds,
              "parameter", "rms_bt", "rms_tr", "z_bt", "z_tr", "unit");
  for (int i = 0; i < kNumCalibParams; ++i) {
    const double k = calib_param_units()[i].si_per_unit;
    std::printf("%-24s %10.4f %10.4f %8.2f %8.2f %7s\n", calib_param_names()[i],
                std::sqrt(sq_err[0][i] / seeds) / k, std::sqrt(sq_err[1][i] / seeds) / k,
                std::sqrt(sq_z[0][i] / seeds), std::sqrt(sq_z[1][i] / seeds), calib_param_units()[i].unit);
  }
  std::printf("\nprocessing time per seed: backtracking %.2f s, traditional %.2f s\n", seconds[0] / seeds,
              seconds[1] / seeds);
  return 0;
}

// One case of the model study: what the scenario adds to the default session.
struct ModelCase {
  const char* name;
  void (*apply)(Scenario&);
};

// The warm-up of docs/accuracy.md: the gyro biases move by 0.01 deg/h and
// the accelerometer biases by 20 ug over the 30 minutes, either at a
// constant rate or settling with tau = 600 s (95 % of the way at the end).
const ModelCase kModelCases[] = {
    {"clean", [](Scenario&) {}},
    {"delay-0.1ms", [](Scenario& sc) { sc.timing.accel_delay_s = units::us(100.0); }},
    {"delay-0.5ms", [](Scenario& sc) { sc.timing.accel_delay_s = units::us(500.0); }},
    {"delay-1ms", [](Scenario& sc) { sc.timing.accel_delay_s = units::us(1000.0); }},
    {"drift-linear",
     [](Scenario& sc) {
       sc.gyro_warm_up.rate_per_s = Vec3::Constant(units::deg_per_h(0.01) / sc.duration_s);
       sc.accel_warm_up.rate_per_s = Vec3::Constant(units::ug(20.0) / sc.duration_s);
     }},
    {"drift-exp",
     [](Scenario& sc) {
       const double tau = 600.0, reached = 1.0 - std::exp(-sc.duration_s / tau);
       sc.gyro_warm_up.amplitude = Vec3::Constant(units::deg_per_h(0.01) / reached);
       sc.accel_warm_up.amplitude = Vec3::Constant(units::ug(20.0) / reached);
       sc.gyro_warm_up.tau_s = sc.accel_warm_up.tau_s = tau;
     }},
    {"non-orthogonal",
     [](Scenario& sc) { sc.gimbal_errors.inner_non_orthogonality_rad = units::arcsec(30.0); }},
    {"encoder-scale",
     [](Scenario& sc) {
       sc.gimbal_errors.outer_encoder_scale = sc.gimbal_errors.inner_encoder_scale = units::ppm(50.0);
     }},
    {"encoder-delay", [](Scenario& sc) { sc.gimbal_errors.encoder_delay_s = units::ms(2.0); }},
};

// The truth the unit navigates with after the session: the biases moved by
// the warm-up (the mean over the last sample of the drift's integral).
ImuErrors end_of_session_truth(const Scenario& sc) {
  ImuErrors t = sc.truth;
  const double end = sc.duration_s, dt = 1.0 / sc.rate_hz;
  t.gyro_bias += sc.gyro_warm_up.integral(end - dt, end) / dt;
  t.accel_bias += sc.accel_warm_up.integral(end - dt, end) / dt;
  return t;
}

// The bias drift: left to the data (the default), estimated at the default
// strengths times --drift-scale, or off.
enum class Drift { FromData, Estimated, Off };
struct ModelVariant {
  const char* name;
  bool accel_delay;
  Drift bias_drift;
};
constexpr ModelVariant kModelVariants[] = {
    {"defaults", true, Drift::FromData}, {"both", true, Drift::Estimated}, {"off", false, Drift::Off}};

int model_study(int seeds, double rate_hz, const std::string& only, const std::string& only_variant,
                double drift_scale, double meas_v, double meas_p) {
  constexpr int kGroups = 9;
  const AcceptanceLimits limits = default_limits();
  int count[kGroups] = {};
  for (int i = 0; i < kNumCalibParams; ++i) ++count[static_cast<int>(calib_param_units()[i].group)];
  std::printf("model study: default session at %.0f Hz, %d seed(s) per case, default settings\n", rate_hz,
              seeds);
  std::printf("%-15s %-8s", "case", "model");
  for (int g = 0; g < kGroups; ++g) std::printf(" %6.6s", group_name(static_cast<ParamGroup>(g)));
  std::printf(" %7s %7s %8s %9s %8s %9s %9s %7s %8s %7s %7s\n", "overall", "max|z|", "accepted", "acc>3sig",
              "NIS/row", "delay us", "sigma us", "z delay", "check", "rms zd", "rms zb");
  bool found = false;
  for (const ModelCase& c : kModelCases)
    for (const ModelVariant& v : kModelVariants) {
      if ((!only.empty() && only != c.name) || (!only_variant.empty() && only_variant != v.name)) continue;
      found = true;
      double sq[kGroups] = {}, sq_err[kGroups] = {}, sq_all = 0.0, zmax = 0.0, nis = 0.0, delay_sq = 0.0,
             delay_sigma = 0.0, delay_z_sq = 0.0;
      int accepted = 0, contradicted = 0, check_failed = 0;
      double check_delay_sq = 0.0, check_drift_sq = 0.0;
      for (int seed = 0; seed < seeds; ++seed) {
        Scenario sc = seeded(default_scenario(), 300 + seed, rate_hz);
        c.apply(sc);
        const CalibVector truth = end_of_session_truth(sc).to_vector();
        Simulator sim(sc);
        std::vector<ImuSample> samples(sim.sample_count());
        for (auto& smp : samples) sim.next(smp);
        CalibrationSettings cs;
        cs.filter.estimate_accel_delay = v.accel_delay;
        cs.filter.estimate_bias_drift = v.bias_drift != Drift::Off;
        if (v.bias_drift == Drift::Estimated) {
          cs.filter.gyro_bias_drift_rad_s_sqrt_s = drift_scale * default_gyro_bias_drift_rad_s_sqrt_s();
          cs.filter.accel_bias_drift_m_s2_sqrt_s = drift_scale * default_accel_bias_drift_m_s2_sqrt_s();
        }
        if (meas_v > 0.0) cs.filter.meas_velocity_sigma_m_s = meas_v;
        if (meas_p > 0.0) cs.filter.meas_position_sigma_m = meas_p;
        Calibrator cal(sc.site, cs);
        for (const ImuSample& smp : samples) cal.push(smp);
        const CalibrationResult r = cal.run();
        if (!r.ok) {
          std::fprintf(stderr, "%s\n", r.error.c_str());
          return 3;
        }
        const double delay_error = r.estimate.accel_delay_s - sc.timing.accel_delay_s;
        delay_sq += delay_error * delay_error;
        delay_sigma += r.sigma.accel_delay_s;
        if (v.accel_delay) delay_z_sq += std::pow(delay_error / r.sigma.accel_delay_s, 2);
        const CalibVector z = (r.estimate.to_vector() - truth).cwiseQuotient(r.sigma.to_vector());
        const CalibVector e = r.estimate.to_vector() - truth;
        for (int i = 0; i < kNumCalibParams; ++i) {
          const ParamUnit& u = calib_param_units()[i];
          sq[static_cast<int>(u.group)] += z[i] * z[i];
          sq_err[static_cast<int>(u.group)] += std::pow(e[i] / u.si_per_unit, 2);
        }
        sq_all += z.squaredNorm();
        const double zm = z.cwiseAbs().maxCoeff();
        zmax = std::max(zmax, zm);
        const bool ok = judge_calibration(limits, r, std::nullopt).passed;
        accepted += ok;
        check_failed += !r.model_check.passed;
        check_delay_sq += r.model_check.delay_z * r.model_check.delay_z;
        check_drift_sq += r.model_check.drift_chi2 / 6.0;
        if (!r.model_check.passed) std::fprintf(stderr, "  %s\n", r.model_check.reason.c_str());
        std::fprintf(stderr, "  drift z:");
        for (double z : r.model_check.drift_z) std::fprintf(stderr, " %6.2f", z);
        std::fprintf(stderr, "  chi2 %.1f\n", r.model_check.drift_chi2);
        contradicted += ok && zm > 3.0;
        for (const PassSummary& p : r.passes) nis += p.mean_nis / kMeasurementRows / r.passes.size();
        std::fprintf(stderr, "%s seed %d done\n", c.name, seed);
      }
      std::printf("%-15s %-8s", c.name, v.name);
      for (int g = 0; g < kGroups; ++g) std::printf(" %6.2f", std::sqrt(sq[g] / (count[g] * seeds)));
      std::printf(" %7.2f %7.1f %5d/%-2d %9d %8.3f %9.1f %9.1f %7.2f %5d/%-2d %7.2f %7.2f\n",
                  std::sqrt(sq_all / (kNumCalibParams * seeds)), zmax, accepted, seeds, contradicted,
                  nis / seeds, units::to_us(std::sqrt(delay_sq / seeds)), units::to_us(delay_sigma / seeds),
                  std::sqrt(delay_z_sq / seeds), check_failed, seeds, std::sqrt(check_delay_sq / seeds),
                  std::sqrt(check_drift_sq / seeds));
      std::printf("%-24s", "  RMS error");
      for (int g = 0; g < kGroups; ++g) std::printf(" %6.3g", std::sqrt(sq_err[g] / (count[g] * seeds)));
      std::printf("\n");
      std::fflush(stdout);
    }
  return found ? 0 : usage();
}

int design_study(int seeds, double rate_hz, int max_rounds) {
  const Scenario base = default_scenario();
  const AcceptanceLimits limits = default_limits();
  DesignSettings st;
  st.constraints.duration_s.reset();
  const auto t0 = std::chrono::steady_clock::now();
  const PathDesign d = design_path(base.site, st, [](const DesignProgress& p) {
    std::fprintf(stderr, "\rdesign %3.0f %%: %4.0f s, worst sigma/limit %.3f   ", 100 * p.fraction,
                 p.duration_s, p.best_ratio);
  });
  std::fprintf(stderr, "\n");
  if (!d.ok || !d.meets_limits) {
    std::fprintf(stderr, "no design meets the limits: %s (worst ratio %.3f)\n", d.error.c_str(),
                 d.worst_ratio);
    return 1;
  }
  const double design_s = seconds_since(t0);
  const RotationPath t2 = table2_path();
  const CalibVector predicted = d.sigma.to_vector();
  const CalibVector table2 = predict_calibration_sigma(t2, base.site, st.prediction).to_vector();
  std::printf("shortest designed path meeting \"%s\" (1-sigma) at the default noise:\n", limits.name.c_str());
  std::printf(
      "  %.0f s (%.1f min) against Table 2's %.0f s: %.0f s (%.0f %%) saved; %zu rotations at %.0f deg/s\n",
      d.path.end_s, d.path.end_s / 60.0, t2.end_s, t2.end_s - d.path.end_s,
      100.0 * (1.0 - d.path.end_s / t2.end_s), d.path.steps.size(), d.path.steps.front().rate_deg_s);
  std::printf("  worst predicted sigma / limit %.3f (Table 2: %.3f); %ld candidates scored in %.1f s\n",
              d.worst_ratio, worst_sigma_ratio(limits, ImuErrors::from_vector(table2)), d.evaluations,
              design_s);
  std::printf("  path:");
  for (const RotationStep& s : d.path.steps)
    std::printf(" %.1f:%s%+.0f", s.start_s, s.axis == GimbalAxis::Inner ? "I" : "O", s.angle_deg);
  std::printf(" end %.1f\n", d.path.end_s);
  std::fflush(stdout);

  // Monte Carlo of the designed path and of Table 2, the same seeds: one
  // calibration of max_rounds rounds per seed gives the estimate after each
  // round (its forward pass); the default is CalibrationSettings{}.rounds.
  constexpr int kGroups = kNumParamGroups;
  const int default_round = CalibrationSettings{}.rounds;
  int count[kGroups] = {};
  for (int i = 0; i < kNumCalibParams; ++i) ++count[group_of_parameter(i)];
  struct Carlo {
    std::vector<std::array<double, kGroups>> sq_round;  // (error / predicted sigma)^2 per round
    std::array<double, kGroups> sq_rep{}, sq_err{}, rep_over_pred{};
    double calibrate_s = 0.0, identified_arw = 0.0;
    int accepted = 0, noise_identified = 0;
  };
  const CalibVector truth = base.truth.to_vector();
  const auto monte_carlo = [&](const RotationPath& path, const CalibVector& pred, int rounds, Carlo& mc) {
    Scenario sc_path = base;
    sc_path.path = path;
    sc_path.duration_s = path.end_s;
    mc.sq_round.assign(static_cast<std::size_t>(rounds), {});
    for (int seed = 0; seed < seeds; ++seed) {
      const Scenario sc = seeded(sc_path, seed, rate_hz);
      Simulator sim(sc);
      CalibrationSettings cs;
      cs.rounds = rounds;
      Calibrator cal(sc.site, cs);
      ImuSample smp;
      while (sim.next(smp)) cal.push(smp);
      const auto t1 = std::chrono::steady_clock::now();
      const CalibrationResult r = cal.run();
      mc.calibrate_s += seconds_since(t1);
      if (!r.ok) {
        std::fprintf(stderr, "%s\n", r.error.c_str());
        std::exit(3);
      }
      mc.identified_arw += r.noise.gyro_arw_rad_sqrt_s / seeds;
      mc.noise_identified += r.noise.gyro_origin == NoiseOrigin::Identified;
      mc.accepted += judge_calibration(limits, r, std::nullopt).passed;
      const CalibVector sg = r.sigma.to_vector();
      for (int k = 0; k < rounds; ++k) {
        const CalibVector e = r.passes[static_cast<std::size_t>(2 * k + 1)].estimate.to_vector() - truth;
        for (int i = 0; i < kNumCalibParams; ++i) {
          const int g = group_of_parameter(i);
          mc.sq_round[static_cast<std::size_t>(k)][g] += std::pow(e[i] / pred[i], 2);
          if (k + 1 != default_round) continue;
          mc.sq_rep[g] += std::pow(e[i] / sg[i], 2);
          mc.sq_err[g] += std::pow(e[i] / calib_param_units()[i].si_per_unit, 2);
          mc.rep_over_pred[g] += sg[i] / pred[i] / (count[g] * seeds);
        }
      }
      std::fprintf(stderr, "%s seed %d done\n", path.name.c_str(), seed);
    }
  };
  // The design with the previous default's 10-s minimum dwell, where the
  // noise identification takes only the longer dwells.
  DesignSettings previous_st = st;
  previous_st.constraints.min_dwell_s = 10.0;
  const PathDesign previous = design_path(base.site, previous_st);
  if (!previous.ok || !previous.meets_limits) {
    std::fprintf(stderr, "no 10-s-dwell design meets the limits: %s\n", previous.error.c_str());
    return 1;
  }
  std::printf("with the previous 10 s minimum dwell: %.0f s, worst predicted sigma / limit %.3f\n",
              previous.path.end_s, previous.worst_ratio);
  Carlo mc_designed, mc_previous, mc_table2;
  monte_carlo(d.path, predicted, max_rounds, mc_designed);
  monte_carlo(previous.path, previous.sigma.to_vector(), default_round, mc_previous);
  monte_carlo(t2, table2, default_round, mc_table2);
  std::printf(
      "\nper group (user units): largest predicted 1-sigma, designed and Table 2, the limit;\n"
      "Monte Carlo of the designed path, %d seeds at %.0f Hz: after %d rounds (the default) the RMS error,\n"
      "RMS(error / reported sigma) and the reported sigma over the predicted (mean); RMS(error / predicted\n"
      "sigma) after each round; the same seeds after %d rounds: RMS(error / predicted sigma) and rep/pred\n"
      "of the 10-s-dwell design (10s_) and of Table 2 (t2_)\n",
      seeds, rate_hz, default_round, default_round);
  std::printf("%-28s %10s %10s %8s %10s %7s %8s", "group", "designed", "table2", "limit", "rms_err", "z_rep",
              "rep/pred");
  for (int k = 0; k < max_rounds; ++k) std::printf("   z_r%d", k + 1);
  std::printf(" 10s_z_r%d 10s_rep/pred t2_z_r%d t2_rep/pred\n", default_round, default_round);
  for (int g = 0; g < kGroups; ++g) {
    double designed_max = 0.0, table2_max = 0.0, k = 1.0;
    for (int i = 0; i < kNumCalibParams; ++i) {
      if (group_of_parameter(i) != g) continue;
      k = calib_param_units()[i].si_per_unit;
      designed_max = std::max(designed_max, predicted[i] / k);
      table2_max = std::max(table2_max, table2[i] / k);
    }
    const auto limit = limits.groups[g].max_sigma;
    const double n = count[g] * seeds;
    std::printf("%-28s %10.4g %10.4g %8.4g %10.4g %7.2f %8.3f", group_name(static_cast<ParamGroup>(g)),
                designed_max, table2_max, limit ? *limit / k : 0.0, std::sqrt(mc_designed.sq_err[g] / n),
                std::sqrt(mc_designed.sq_rep[g] / n), mc_designed.rep_over_pred[g]);
    for (int r = 0; r < max_rounds; ++r)
      std::printf(" %6.2f", std::sqrt(mc_designed.sq_round[static_cast<std::size_t>(r)][g] / n));
    for (const Carlo* mc : {&mc_previous, &mc_table2})
      std::printf(" %8.2f %11.3f",
                  std::sqrt(mc->sq_round[static_cast<std::size_t>(default_round - 1)][g] / n),
                  mc->rep_over_pred[g]);
    std::printf("\n");
  }
  for (const auto& [name, mc] : {std::pair<const char*, const Carlo&>{"designed", mc_designed},
                                 std::pair<const char*, const Carlo&>{"10-s dwells", mc_previous},
                                 std::pair<const char*, const Carlo&>{"Table 2", mc_table2}})
    std::printf(
        "%-11s: %d of %d seeds accepted by the default limits; the gyro noise identified in %d (mean ARW the "
        "filter used %.5f deg/sqrt(h)); calibration time per seed %.2f s\n",
        name, mc.accepted, seeds, mc.noise_identified, units::to_deg_per_sqrt_h(mc.identified_arw),
        mc.calibrate_s / seeds);
  return 0;
}

void print_verification(const char* what, const VerificationResult& r) {
  if (!r.ok) {
    std::fprintf(stderr, "%s: %s\n", what, r.error.c_str());
    std::exit(3);
  }
  const VerificationSummary& v = r.summary;
  std::printf(
      "  %-14s drift %8.4f nmi/h (noise-limited %.4f), max %8.0f m, final %8.0f m, heading %7.1f arcsec\n",
      what, units::to_nmi_per_h(v.drift_m_s), units::to_nmi_per_h(v.predicted_drift_m_s),
      v.max_position_error_m, v.final_position_error_m, units::to_arcsec(v.final_heading_error_rad));
}

int verify() {
  const CalibrationResult calibration = test::calibrate_default_session_at_200hz();
  if (!calibration.ok) {
    std::fprintf(stderr, "calibration: %s\n", calibration.error.c_str());
    return 3;
  }
  const double rss_after_calibration = peak_rss_mb();

  const Scenario sc = verification_scenario();
  const std::string file = (std::filesystem::temp_directory_path() / "rinscal-bench-verify.rlog").string();
  auto t0 = std::chrono::steady_clock::now();
  {
    NativeLogWriter out(file, simulated_header(sc));
    Simulator sim(sc);
    ImuSample s;
    while (sim.next(s)) out.append(s);
    out.close();
  }
  const double simulate_s = seconds_since(t0);
  // The unit's declared noise, as the batch job takes it from a simulation.
  CalibrationSettings declared;
  match_sensor_noise(declared, sc.sensors);
  VerificationSettings vs;
  vs.filter.gyro_arw_rad_sqrt_s = declared.filter.gyro_arw_rad_sqrt_s;
  vs.filter.accel_vrw_m_s_sqrt_s = declared.filter.accel_vrw_m_s_sqrt_s;
  const auto navigate = [&](std::vector<FreeNavigation*> navigations) {
    LogReader reader(file);
    std::vector<ImuSample> block;
    std::size_t n = 0;
    while (reader.next(block))
      for (const ImuSample& s : block) {
        ++n;
        for (FreeNavigation* f : navigations) f->push(s);
      }
    return n;
  };
  const LogHeader header = simulated_header(sc);
  FreeNavigation calibrated(sc.site, sc.rate_hz, calibration.estimate, vs, declared_base_attitude(header));
  FreeNavigation nominal(sc.site, sc.rate_hz, ImuErrors{}, vs, declared_base_attitude(header));
  t0 = std::chrono::steady_clock::now();
  const std::size_t samples = navigate({&calibrated, &nominal});
  const VerificationResult with = calibrated.finish(), without = nominal.finish();
  const double verify_s = seconds_since(t0);
  FreeNavigation truth(sc.site, sc.rate_hz, sc.truth, vs, declared_base_attitude(header));
  navigate({&truth});
  const double file_mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  std::filesystem::remove(file);
  std::printf(
      "verification of a %.0f h %.0f Hz log (%zu samples, %.0f MB native log, simulated in %.1f s):\n",
      sc.duration_s / units::kHour, sc.rate_hz, samples, file_mb, simulate_s);
  std::printf("  read and navigated twice (with the estimate, uncompensated) in %.2f s: %.2f M samples/s\n",
              verify_s, static_cast<double>(samples) / verify_s / 1e6);
  std::printf(
      "  peak resident memory: %.0f MB (%.0f MB of it the 30-minute calibration's sample store before)\n",
      peak_rss_mb(), rss_after_calibration);
  print_verification("estimate", with);
  print_verification("uncompensated", without);
  print_verification("truth", truth.finish());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string command = argv[1];
  if (command == "perf") return argc == 2 ? perf() : usage();
  if (command == "verify") return argc == 2 ? verify() : usage();
  if (command == "archive") {
    std::vector<int> sizes;
    bool sqlite = true, postgresql = true;
    for (int i = 2; i + 1 < argc; i += 2) {
      if (std::strcmp(argv[i], "--sessions") == 0 && std::atoi(argv[i + 1]) >= 1000)
        sizes.push_back(std::atoi(argv[i + 1]));
      else if (std::strcmp(argv[i], "--backend") == 0) {
        const std::string backend = argv[i + 1];
        sqlite = backend == "sqlite" || backend == "both";
        postgresql = backend == "pg" || backend == "both";
      } else
        return usage();
    }
    if (argc % 2 != 0 || (!sqlite && !postgresql)) return usage();
    if (sizes.empty()) sizes = {10000, 100000};
    return archive_study(sizes, sqlite, postgresql);
  }
  if (command != "accuracy" && command != "traditional-time" && command != "noise" && command != "rounds" &&
      command != "design" && command != "model" && command != "thermal" && command != "repeatability")
    return usage();
  int seeds = command == "design" || command == "model" ? 10
              : command == "thermal"                    ? 4
              : command == "repeatability"              ? 20
                                                        : 1,
      rounds = command == "rounds"   ? 4
               : command == "design" ? 5
                                     : CalibrationSettings{}.rounds;
  double rate = command == "model" || command == "thermal" || command == "repeatability" ? 200.0 : 1000.0,
         meas_v = 0.0, meas_p = 0.0, base_vibration = 0.0;
  std::string only_case, only_variant;
  double drift_scale = 1.0;
  bool with_truth = false;
  for (int i = 2; i < argc; ++i)
    if (std::strcmp(argv[i], "--with-truth") == 0 && command == "noise") {
      with_truth = true;
      for (int k = i; k + 1 < argc; ++k) argv[k] = argv[k + 1];
      --argc;
    }
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--seeds") == 0)
      seeds = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--rate") == 0)
      rate = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--rounds") == 0 &&
             (command == "noise" || command == "rounds" || command == "design"))
      rounds = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--meas-velocity-sigma") == 0 &&
             (command == "noise" || command == "model" || command == "repeatability"))
      meas_v = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--meas-position-sigma") == 0 &&
             (command == "noise" || command == "model" || command == "repeatability"))
      meas_p = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--base-vibration") == 0 && command == "repeatability")
      base_vibration = std::atof(argv[i + 1]);
    else if (std::strcmp(argv[i], "--case") == 0 && command == "model")
      only_case = argv[i + 1];
    else if (std::strcmp(argv[i], "--model") == 0 && command == "model")
      only_variant = argv[i + 1];
    else if (std::strcmp(argv[i], "--drift-scale") == 0 && command == "model")
      drift_scale = std::atof(argv[i + 1]);
    else
      return usage();
  }
  if (seeds < 1 || rate < 50.0 || rounds < 1) return usage();
  if (command == "model")
    return model_study(seeds, rate, only_case, only_variant, drift_scale, meas_v, meas_p);
  if (command == "thermal") return thermal_study(seeds, rate);
  if (command == "repeatability")
    return seeds >= 2 ? repeatability_study(seeds, rate, meas_v, meas_p, base_vibration) : usage();
  if (command == "rounds") return rounds_study(seeds, rate, rounds);
  if (command == "design") return design_study(seeds, rate, std::max(rounds, CalibrationSettings{}.rounds));
  if (command == "noise") return noise_study(seeds, rate, rounds, meas_v, meas_p, with_truth);
  return command == "accuracy" ? accuracy(seeds, rate) : traditional_time(seeds, rate);
}
