// rinscal-bench accuracy [--seeds N] [--rate HZ]: the default 30-minute
// session through the backtracking and the traditional scheme, seed after
// seed, printing a Table 4-shaped table for the first seed and, over all
// seeds, the RMS error and RMS(error/sigma) per parameter for both schemes.
//
// rinscal-bench traditional-time [--seeds N] [--rate HZ]: how long a session
// the traditional scheme needs to reach the accuracy backtracking reaches in
// 30 minutes: Table 2 repeated 1, 2 and 3 times (30, 60, 90 minutes), RMS
// error per parameter group over the seeds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "rinscal/calibrator.h"
#include "rinscal/scenario.h"

using namespace rinscal;

namespace {

int usage() {
  std::fprintf(stderr, "usage: rinscal-bench accuracy|traditional-time [--seeds N] [--rate HZ]\n");
  return 2;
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string command = argv[1];
  if (command != "accuracy" && command != "traditional-time") return usage();
  int seeds = 1;
  double rate = 1000.0;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--seeds") == 0)
      seeds = std::atoi(argv[i + 1]);
    else if (std::strcmp(argv[i], "--rate") == 0)
      rate = std::atof(argv[i + 1]);
    else
      return usage();
  }
  if (seeds < 1 || rate < 50.0) return usage();
  return command == "accuracy" ? accuracy(seeds, rate) : traditional_time(seeds, rate);
}
