// Repeatability of one unit: N sessions of the default 30-minute Table 2
// session (one truth, the default scenario's), each with noise seeds of its
// own (seeds_from_base(1..N), the batch's --seed), calibrated by the real
// Calibrator with default settings and the unit's declared noise (as
// `rinscal --batch` calibrates a simulated log). Reported per parameter:
// - the sd of the estimate over the sessions against the mean reported
//   1-sigma (the ratio should be about 1: the sigma is what a second session
//   of the same unit would see);
// - the mean's error against the truth in its own standard error,
//   sigma / sqrt(N) (a bias the sd cannot show);
// and per group the RMS of the ratio. The band printed with each ratio is
// where 95 % of the ratios fall when the sigma is right: the sd of N normal
// draws has (N - 1) sd^2 / sigma^2 ~ chi^2(N - 1); a group's RMS pools its
// m parameters, m (N - 1) degrees of freedom if they were independent.

#include "repeatability_study.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"

namespace rinscal {
namespace {

// The ratio sd / sigma below which (p = 0.025) and above which (p = 0.975) a
// right sigma gives it, for `dof` degrees of freedom: the chi^2 quantile by
// Wilson and Hilferty (within 0.1 % of the table from 10 degrees of freedom).
double ratio_quantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return std::sqrt(std::pow(1.0 - a + z * std::sqrt(a), 3.0));
}

CalibrationResult calibrate(const Scenario& sc, double meas_v, double meas_p) {
  CalibrationSettings cs;
  match_sensor_noise(cs, sc.sensors);
  if (meas_v > 0.0) cs.filter.meas_velocity_sigma_m_s = meas_v;
  if (meas_p > 0.0) cs.filter.meas_position_sigma_m = meas_p;
  Calibrator cal(sc.site, cs);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  CalibrationResult r = cal.run();
  if (!r.ok) {
    std::fprintf(stderr, "calibration: %s\n", r.error.c_str());
    std::exit(3);
  }
  return r;
}

}  // namespace
}  // namespace rinscal

int repeatability_study(int sessions, double rate_hz, double meas_velocity_sigma_m_s,
                        double meas_position_sigma_m, double base_vibration_m_s) {
  using namespace rinscal;
  constexpr double kZ95 = 1.959964;
  Scenario unit = default_scenario();
  unit.rate_hz = rate_hz;
  unit.base_vibration.velocity_rms_m_s = base_vibration_m_s;
  const CalibVector truth = unit.truth.to_vector();
  std::printf(
      "repeatability: %d sessions of one unit (the default scenario's truth), Table 2, 30 min, %.0f Hz\n",
      sessions, rate_hz);
  const FilterSettings defaults;
  std::printf("measurement noise: velocity %g m/s, position %g m%s\n",
              meas_velocity_sigma_m_s > 0.0 ? meas_velocity_sigma_m_s : defaults.meas_velocity_sigma_m_s,
              meas_position_sigma_m > 0.0 ? meas_position_sigma_m : defaults.meas_position_sigma_m,
              meas_velocity_sigma_m_s > 0.0 || meas_position_sigma_m > 0.0 ? "" : " (the defaults)");
  std::printf("base vibration: %g m/s per axis%s\n", base_vibration_m_s,
              base_vibration_m_s > 0.0 ? "" : " (still)");
  CalibVector sum = CalibVector::Zero(), sum_sq = CalibVector::Zero(), sum_sigma = CalibVector::Zero();
  std::vector<CalibVector> estimates;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < sessions; ++k) {
    Scenario sc = unit;
    sc.seeds = seeds_from_base(static_cast<std::uint64_t>(k + 1));
    const CalibrationResult r = calibrate(sc, meas_velocity_sigma_m_s, meas_position_sigma_m);
    const CalibVector e = r.estimate.to_vector();
    estimates.push_back(e);
    sum += e;
    sum_sigma += r.sigma.to_vector();
    std::fprintf(stderr, "session %d of %d done (%.0f s)\n", k + 1, sessions,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double n = sessions;
  const CalibVector mean = sum / n, mean_sigma = sum_sigma / n;
  for (const CalibVector& e : estimates) sum_sq += (e - mean).cwiseAbs2();
  const CalibVector sd = (sum_sq / (n - 1.0)).cwiseSqrt();
  std::printf("one parameter: 95 %% of sd/sigma within %.2f..%.2f when the sigma is right\n\n",
              ratio_quantile(n - 1.0, -kZ95), ratio_quantile(n - 1.0, kZ95));
  std::printf("%-26s %-7s %12s %12s %12s %8s %12s\n", "parameter", "unit", "truth", "sd", "mean sigma",
              "sd/sig", "mean err/se");
  double group_sq[kNumParamGroups] = {};
  int group_n[kNumParamGroups] = {};
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamUnit& u = calib_param_units()[i];
    const double ratio = sd[i] / mean_sigma[i];
    group_sq[group_of_parameter(i)] += ratio * ratio;
    ++group_n[group_of_parameter(i)];
    std::printf("%-26s %-7s %12.5f %12.5f %12.5f %8.2f %12.2f\n", calib_param_names()[i], u.unit,
                truth[i] / u.si_per_unit, sd[i] / u.si_per_unit, mean_sigma[i] / u.si_per_unit, ratio,
                (mean[i] - truth[i]) / (mean_sigma[i] / std::sqrt(n)));
  }
  std::printf("\n%-30s %8s %14s  %s\n", "group", "RMS", "95 % band", "verdict (0.7..1.3)");
  int outside = 0;
  for (int g = 0; g < kNumParamGroups; ++g) {
    const double rms = std::sqrt(group_sq[g] / group_n[g]);
    const double dof = group_n[g] * (n - 1.0);
    const bool ok = rms >= 0.7 && rms <= 1.3;
    outside += !ok;
    std::printf("%-30s %8.2f %6.2f..%-6.2f  %s\n", param_group_title(static_cast<ParamGroup>(g)), rms,
                ratio_quantile(dof, -kZ95), ratio_quantile(dof, kZ95), ok ? "ok" : "OUTSIDE");
  }
  std::printf("%d of %d groups outside 0.7..1.3\n", outside, kNumParamGroups);
  return 0;
}
