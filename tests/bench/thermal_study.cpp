// The thermal campaign on independent data: N campaigns of five plateaus
// (-20, 0, +20, +40, +60 degC), each plateau the default 30-minute Table 2
// session of the thermal example unit (resources/scenarios/thermal-example.json:
// its truth thermal model, linear and quadratic terms) with noise of its own,
// calibrated by the real Calibrator with default settings and fitted by
// fit_thermal (order auto). Reported:
// - per campaign and over all, for the gyro and accel biases and scale
//   factors (12 parameters): the c1 errors in their sigma (the largest, the
//   count beyond 3, the RMS), and the same for p(T_ref);
// - a session at +30 degC, seen by no fit: the model's prediction against
//   its own calibration, z = (model - estimate) / sqrt(sigma_model^2 +
//   sigma_session^2);
// - a 4-hour 200 Hz verification at +30 degC (the shipped verification
//   scenario's path, the same unit) navigated with the model at 30 degC, with
//   the +20 and the +40 plateau's estimate (the nearest two), and with the
//   truth at 30 degC: the drift in nmi/h.

#include "thermal_study.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/calibration/thermal_fit.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/verification/free_navigation.h"

namespace rinscal {
namespace {

constexpr std::array<double, 5> kPlateausC = {-20.0, 0.0, 20.0, 40.0, 60.0};
constexpr double kUnseenC = 30.0;

// The 12 parameters the issue judges: gyro and accel bias and scale factor.
std::vector<int> judged_parameters() {
  std::vector<int> out;
  const auto& units = calib_param_units();
  for (int p = 0; p < kNumCalibParams; ++p) {
    const ParamGroup g = units[p].group;
    if (g == ParamGroup::GyroBias || g == ParamGroup::GyroScale || g == ParamGroup::AccelBias ||
        g == ParamGroup::AccelScale)
      out.push_back(p);
  }
  return out;
}

Scenario plateau_scenario(double temperature_c, std::uint64_t seed, double rate_hz) {
  Scenario sc = thermal_example_scenario();
  sc.rate_hz = rate_hz;
  sc.seeds = seeds_from_base(seed);
  return at_plateau(sc, temperature_c);
}

CalibrationResult calibrate(const Scenario& sc) {
  CalibrationSettings cs;
  match_sensor_noise(cs, sc.sensors);
  Calibrator cal(sc.site, cs);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) cal.push(s);
  cal.finish();
  CalibrationResult r = cal.run();
  if (!r.ok) {
    std::fprintf(stderr, "calibration: %s\n", r.error.c_str());
    std::exit(3);
  }
  return r;
}

double drift_nmi_h(const Scenario& sc, const ImuErrors& parameters) {
  CalibrationSettings declared;
  match_sensor_noise(declared, sc.sensors);
  VerificationSettings vs;
  vs.filter.gyro_arw_rad_sqrt_s = declared.filter.gyro_arw_rad_sqrt_s;
  vs.filter.accel_vrw_m_s_sqrt_s = declared.filter.accel_vrw_m_s_sqrt_s;
  FreeNavigation nav(sc.site, sc.rate_hz, parameters, vs, declared_base_attitude(simulated_header(sc)));
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) nav.push(s);
  const VerificationResult r = nav.finish();
  if (!r.ok) {
    std::fprintf(stderr, "verification: %s\n", r.error.c_str());
    std::exit(3);
  }
  return units::to_nmi_per_h(r.summary.drift_m_s);
}

}  // namespace
}  // namespace rinscal

int thermal_study(int campaigns, double rate_hz) {
  using namespace rinscal;
  const std::vector<int> judged = judged_parameters();
  const Scenario unit = thermal_example_scenario();
  const ThermalVector truth_ref = thermal_vector(unit.truth);
  const ThermalVector truth_c1 = thermal_vector(unit.thermal.per_c);
  std::printf(
      "thermal campaign: %d campaigns of %zu plateaus (-20..+60 degC), Table 2 at %.0f Hz, the thermal "
      "example unit;\nc1 and p(T_ref) of the gyro and accel biases and scale factors (12), errors in "
      "their sigma\n",
      campaigns, kPlateausC.size(), rate_hz);
  std::printf("%8s %8s %8s %8s %8s %8s %8s %10s %10s %10s %10s %10s\n", "campaign", "c1 max", "c1 >3",
              "c1 RMS", "ref max", "ref >3", "ref RMS", "+30 max z", "nav model", "nav +20", "nav +40",
              "nav truth");
  double sum_c1 = 0.0, sum_ref = 0.0;
  int n_c1 = 0, over_c1 = 0, over_ref = 0, over_unseen = 0;
  double worst_unseen = 0.0;
  for (int c = 0; c < campaigns; ++c) {
    const std::uint64_t seed = 700 + 10 * static_cast<std::uint64_t>(c);
    std::vector<ThermalSessionInput> sessions;
    std::vector<CalibrationResult> results;
    for (std::size_t k = 0; k < kPlateausC.size(); ++k) {
      const CalibrationResult r = calibrate(plateau_scenario(kPlateausC[k], seed + k, rate_hz));
      sessions.push_back(
          {"plateau " + std::to_string(static_cast<int>(kPlateausC[k])), r.temperature, r.estimate, r.sigma});
      results.push_back(r);
    }
    const ThermalFit fit = fit_thermal(sessions);
    const ThermalModel& m = fit.model;
    const ThermalVector c1 = thermal_vector(m.coefficients.per_c), c1_sigma = thermal_vector(m.sigma_per_c);
    const ThermalVector ref = thermal_vector(m.at_reference),
                        ref_sigma = thermal_vector(m.sigma_at_reference);
    double max_c1 = 0.0, max_ref = 0.0, camp_c1 = 0.0, camp_ref = 0.0;
    int camp_over_c1 = 0, camp_over_ref = 0;
    for (int p : judged) {
      const double z1 = (c1[p] - truth_c1[p]) / c1_sigma[p];
      const double z0 = (ref[p] - truth_ref[p]) / ref_sigma[p];
      max_c1 = std::max(max_c1, std::abs(z1));
      max_ref = std::max(max_ref, std::abs(z0));
      camp_c1 += z1 * z1;
      camp_ref += z0 * z0;
      camp_over_c1 += std::abs(z1) > 3.0;
      camp_over_ref += std::abs(z0) > 3.0;
    }
    sum_c1 += camp_c1;
    sum_ref += camp_ref;
    n_c1 += static_cast<int>(judged.size());
    over_c1 += camp_over_c1;
    over_ref += camp_over_ref;

    // The unseen temperature.
    const Scenario unseen = plateau_scenario(kUnseenC, seed + 9, rate_hz);
    const CalibrationResult r30 = calibrate(unseen);
    const ThermalVector predicted = thermal_vector(m.at(kUnseenC)),
                        predicted_sigma = thermal_vector(m.sigma_at(kUnseenC));
    const ThermalVector est = thermal_vector(r30.estimate), est_sigma = thermal_vector(r30.sigma);
    double max_unseen = 0.0;
    for (int p : judged) {
      const double z = (predicted[p] - est[p]) / std::hypot(predicted_sigma[p], est_sigma[p]);
      max_unseen = std::max(max_unseen, std::abs(z));
      over_unseen += std::abs(z) > 3.0;
    }
    worst_unseen = std::max(worst_unseen, max_unseen);

    // The verification at the unseen temperature (first campaign only: 4 h of navigation, four times).
    if (c == 0) {
      Scenario v = verification_scenario();
      v.thermal = unit.thermal;
      v.truth = unit.truth;
      v.seeds = seeds_from_base(seed + 8);
      v = at_plateau(v, kUnseenC);
      const double nav_model = drift_nmi_h(v, m.at(kUnseenC));
      const double nav_20 = drift_nmi_h(v, results[2].estimate);
      const double nav_40 = drift_nmi_h(v, results[3].estimate);
      const double nav_truth = drift_nmi_h(v, v.thermal.at(v.truth, kUnseenC));
      std::printf("%8d %8.2f %8d %8.2f %8.2f %8d %8.2f %10.2f %10.4f %10.4f %10.4f %10.4f\n", c, max_c1,
                  camp_over_c1, std::sqrt(camp_c1 / judged.size()), max_ref, camp_over_ref,
                  std::sqrt(camp_ref / judged.size()), max_unseen, nav_model, nav_20, nav_40, nav_truth);
    } else {
      std::printf("%8d %8.2f %8d %8.2f %8.2f %8d %8.2f %10.2f\n", c, max_c1, camp_over_c1,
                  std::sqrt(camp_c1 / judged.size()), max_ref, camp_over_ref,
                  std::sqrt(camp_ref / judged.size()), max_unseen);
    }
    std::fflush(stdout);
  }
  std::printf(
      "over all: c1 RMS(error/sigma) %.2f, %d of %d beyond 3 sigma; p(T_ref) RMS %.2f, %d beyond 3 sigma; "
      "+30 degC prediction: %d of %d beyond 3 sigma, worst %.2f\n",
      std::sqrt(sum_c1 / n_c1), over_c1, n_c1, std::sqrt(sum_ref / n_c1), over_ref, over_unseen, n_c1,
      worst_unseen);
  return 0;
}
