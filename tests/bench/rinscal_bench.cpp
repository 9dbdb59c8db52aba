// rinscal-bench accuracy [--seeds N] [--rate HZ]: the default 30-minute
// session through the backtracking and the traditional scheme, seed after
// seed, printing a Table 4-shaped table for the first seed and, over all
// seeds, the RMS error and RMS(error/sigma) per parameter for both schemes.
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
  std::fprintf(stderr, "usage: rinscal-bench accuracy [--seeds N] [--rate HZ]\n");
  return 2;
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
    Scenario sc = base;
    sc.rate_hz = rate_hz;
    const auto b = static_cast<std::uint64_t>(seed);
    sc.seeds = {4 * b + 1, 4 * b + 2, 4 * b + 3, 4 * b + 4};
    Simulator sim(sc);
    std::vector<ImuSample> samples(sim.sample_count());
    for (auto& s : samples) sim.next(s);
    CalibrationResult r[2];
    for (int m = 0; m < 2; ++m) {
      CalibrationSettings cs;
      cs.scheme = m == 0 ? Scheme::Backtracking : Scheme::Traditional;
      Calibrator cal(sc.site, cs);
      cal.reserve(samples.size());
      for (const auto& s : samples) cal.push(s);
      const auto t0 = std::chrono::steady_clock::now();
      r[m] = cal.run();
      seconds[m] += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (!r[m].ok) {
        std::fprintf(stderr, "seed %d: %s\n", seed, r[m].error.c_str());
        return 3;
      }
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
  if (argc < 2 || std::strcmp(argv[1], "accuracy") != 0) return usage();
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
  return accuracy(seeds, rate);
}
