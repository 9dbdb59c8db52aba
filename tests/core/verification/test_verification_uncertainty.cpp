#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "default_calibration.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/verification/verifier.h"

using namespace rinscal;

// The verification judged against the calibration's own uncertainty
// (parameter_influence.h, consistency.h), on the shipped verification
// scenario: a 16-position rotation modulation the calibration's Table 2
// path knows nothing of, with seeds of its own.

namespace {

Scenario verification_log(double duration_s, double rate_hz) {
  Scenario sc = verification_scenario();
  sc.rate_hz = rate_hz;
  sc.duration_s = duration_s;
  sc.path = truncated(sc.path, sc.duration_s);
  return sc;
}

ImuErrors from_parameter_vector(const ParameterVector& x) {
  ImuErrors e = ImuErrors::from_vector(x.head<kNumCalibParams>());
  e.accel_delay_s = x[kVerifiedParams - 1];
  return e;
}

std::unique_ptr<FreeNavigation> navigation(const Scenario& sc, const ImuErrors& p,
                                           std::optional<ParameterCovariance> covariance) {
  return std::make_unique<FreeNavigation>(sc.site, sc.rate_hz, p, test::declared(sc),
                                          declared_base_attitude(simulated_header(sc)), covariance);
}

// The largest radial error over the noise-and-alignment RMS, over the series.
double largest_noise_ratio(const VerificationResult& r) {
  double worst = 0.0;
  for (const VerificationPoint& p : r.series)
    if (p.predicted_radial_rms_m > 0.0) worst = std::max(worst, p.radial_error_m / p.predicted_radial_rms_m);
  return worst;
}

void print(const char* what, const VerificationResult& r, const ConsistencyVerdict& c) {
  const VerificationSummary& s = r.summary;
  std::printf("%-22s max %6.0f m, final %6.0f m, drift %.4f nmi/h; largest %.2f x the noise RMS; %s%s\n",
              what, s.max_position_error_m, s.final_position_error_m, units::to_nmi_per_h(s.drift_m_s),
              largest_noise_ratio(r), consistency_name(c.state),
              c.state == VerificationConsistency::CannotJudge ? "" : (": " + c.reason).c_str());
}

}  // namespace

// The Done-when of the calibration's uncertainty in the verification, on
// the first two hours of the verification scenario at 200 Hz, with the
// estimate of the default 30-minute session calibrated at 200 Hz:
// (a) that honest estimate (every parameter within 3 sigma of the truth)
//     keeps its radial error within 3 sigma of the prediction with its
//     covariance (the reported sigma, diagonal) at every second: "consistent";
// (b) the truth keeps within 3 sigma of the noise-and-alignment prediction
//     alone, and without a covariance the verdict cannot judge;
// (c) the estimate with its gyro.bias.x, the parameter whose error the
//     modulation passes on most, offset by 10 of its sigma leaves the band:
//     "not consistent".
// 3 sigma of the RMS radial error: a 2-D Gaussian passes it with
// probability 2.7e-3 at most (consistency.h).
TEST(VerificationUncertainty, TwoHourLogJudgedAgainstTheCalibrationsUncertainty) {
  const CalibrationResult calibration = test::calibrate_default_session_at_200hz();
  ASSERT_TRUE(calibration.ok) << calibration.error;
  const Scenario sc = verification_log(7200.0, 200.0);
  const ParameterVector sigma = parameter_vector(calibration.sigma);
  const ParameterVector error = parameter_vector(sc.truth) - parameter_vector(calibration.estimate);
  for (int k = 0; k < kVerifiedParams; ++k)
    if (sigma[k] > 0.0) {
      EXPECT_LE(std::abs(error[k]) / sigma[k], 3.0) << calibration_state_name(idx::CALIB + k);
    }
  const ParameterCovariance C = diagonal_covariance(calibration.sigma);

  Verifier honest(simulated_header(sc), calibration.estimate, test::declared(sc), C);
  const auto truth = navigation(sc, sc.truth, std::nullopt);
  constexpr int kOffset = idx::GYRO_BIAS - idx::CALIB;  // gyro.bias.x
  ParameterVector offset_value = parameter_vector(calibration.estimate);
  offset_value[kOffset] += 10.0 * sigma[kOffset];
  const auto offset = navigation(sc, from_parameter_vector(offset_value), C);
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) {
    honest.push(s);
    truth->push(s);
    offset->push(s);
  }
  const Verification h = honest.finish();
  const VerificationResult t = truth->finish(), o = offset->finish();
  ASSERT_TRUE(h.compensated.ok) << h.compensated.error;
  ASSERT_TRUE(t.ok) << t.error;
  ASSERT_TRUE(o.ok) << o.error;
  const ConsistencyVerdict tc = evaluate_consistency(t), oc = evaluate_consistency(o);
  print("honest calibration", h.compensated, h.consistency);
  print("truth", t, tc);
  print("gyro.bias.x + 10 sigma", o, oc);
  ASSERT_TRUE(h.compensated.summary.with_calibration);
  const RadialPrediction& band = *h.compensated.summary.with_calibration;
  std::printf(
      "predicted with the calibration: RMS %.0f m largest, %.0f m final, drift %.4f nmi/h; noise and "
      "alignment alone: %.0f m final, %.4f nmi/h\n",
      band.max_radial_rms_m, band.final_radial_rms_m, units::to_nmi_per_h(band.drift_m_s),
      h.compensated.summary.predicted_final_radial_rms_m,
      units::to_nmi_per_h(h.compensated.summary.predicted_drift_m_s));

  // (a)
  EXPECT_EQ(h.consistency.state, VerificationConsistency::Consistent) << h.consistency.reason;
  EXPECT_LE(h.consistency.largest_ratio, kConsistencySigma);
  EXPECT_LE(h.compensated.summary.max_position_error_m, kConsistencySigma * band.max_radial_rms_m);
  EXPECT_LE(h.compensated.summary.drift_m_s, kConsistencySigma * band.drift_m_s);
  // The calibration's uncertainty is most of the band: the noise alone is less.
  EXPECT_GT(band.max_radial_rms_m, 1.5 * h.compensated.summary.predicted_final_radial_rms_m);
  // (b)
  EXPECT_LE(largest_noise_ratio(t), kConsistencySigma);
  EXPECT_EQ(tc.state, VerificationConsistency::CannotJudge);
  EXPECT_FALSE(t.summary.with_calibration);
  // (c)
  EXPECT_EQ(oc.state, VerificationConsistency::NotConsistent) << oc.reason;
  EXPECT_GT(oc.largest_ratio, kConsistencySigma);
  EXPECT_GT(o.summary.max_position_error_m, kConsistencySigma * o.summary.with_calibration->max_radial_rms_m);

  // rinscal-verify/1 carries the prediction and the verdict.
  const auto j = nlohmann::json::parse(verification_to_json(h, "honest", {}));
  const auto& p = j.at("compensated").at("predicted_with_calibration");
  EXPECT_DOUBLE_EQ(p.at("max_radial_rms_m").get<double>(), band.max_radial_rms_m);
  EXPECT_DOUBLE_EQ(p.at("final_radial_rms_m").get<double>(), band.final_radial_rms_m);
  EXPECT_DOUBLE_EQ(p.at("drift_nmi_per_h").get<double>(), units::to_nmi_per_h(band.drift_m_s));
  EXPECT_EQ(j.at("consistency").at("verdict"), "consistent");
  EXPECT_EQ(j.at("consistency").at("confidence_sigma"), kConsistencySigma);
  EXPECT_DOUBLE_EQ(j.at("consistency").at("largest_ratio").get<double>(), h.consistency.largest_ratio);
}

// The independent check of the linear propagation: parameter errors drawn
// from a covariance, each navigated on the same samples as the truth, so
// that each navigation's departure from the truth's is what its parameter
// errors did. Their RMS over the draws against the calibration's share of
// the prediction, sqrt(with_calibration^2 - noise^2), every 10 minutes from
// 20 minutes on (before, both are metres). The first hour at 100 Hz keeps
// the test short; the rate changes both sides alike. 16 draws give the RMS
// of a 2-D error to 12.5 % (equal axes) - 18 % (one axis) 1-sigma: the
// bound of 35 % is 2 of those.
TEST(VerificationUncertainty, PredictionMatchesAMonteCarloOfTheParameterErrors) {
  const Scenario sc = verification_log(3600.0, 100.0);
  // About the sigma the default session reports (docs/accuracy.md), the delay's 2 us.
  ImuErrors sigma;
  sigma.gyro_scale.setConstant(units::ppm(0.8));
  sigma.gyro_misalignment.setConstant(units::arcsec(0.5));
  sigma.gyro_bias.setConstant(units::deg_per_h(0.0035));
  sigma.accel_scale.setConstant(units::ppm(0.8));
  sigma.accel_misalignment.setConstant(units::arcsec(0.5));
  sigma.accel_bias.setConstant(units::ug(0.9));
  sigma.accel_quadratic.setConstant(units::ug_per_g2(1.2));
  sigma.inner_lever_arm.setConstant(units::mm(0.3));
  sigma.outer_lever_arm.setConstant(units::mm(0.3));
  sigma.accel_delay_s = 2e-6;
  const ParameterCovariance C = diagonal_covariance(sigma);
  const ParameterVector s = parameter_vector(sigma);

  constexpr int kDraws = 16;
  std::mt19937 rng(33);
  std::normal_distribution<double> unit;
  const auto truth = navigation(sc, sc.truth, C);
  std::vector<std::unique_ptr<FreeNavigation>> draws;
  for (int d = 0; d < kDraws; ++d) {
    ParameterVector dc;  // true minus estimate
    for (int k = 0; k < kVerifiedParams; ++k) dc[k] = s[k] * unit(rng);
    draws.push_back(navigation(sc, from_parameter_vector(parameter_vector(sc.truth) - dc), std::nullopt));
  }
  Simulator sim(sc);
  ImuSample sample;
  while (sim.next(sample)) {
    truth->push(sample);
    for (auto& n : draws) n->push(sample);
  }
  const VerificationResult t = truth->finish();
  ASSERT_TRUE(t.ok) << t.error;
  std::vector<VerificationResult> r;
  for (auto& n : draws) {
    r.push_back(n->finish());
    ASSERT_TRUE(r.back().ok) << r.back().error;
    ASSERT_EQ(r.back().series.size(), t.series.size());
  }
  int checked = 0;
  for (std::size_t i = 0; i < t.series.size(); ++i) {
    const VerificationPoint& p = t.series[i];
    const double since_s = p.t_s - t.series.front().t_s;
    if (since_s < 1200.0 || std::fmod(since_s, 600.0) > 0.5) continue;
    double ms = 0.0;
    for (const VerificationResult& d : r)
      ms += (d.series[i].position_error_m - p.position_error_m).head<2>().squaredNorm() / kDraws;
    const double predicted =
        std::sqrt(p.predicted_radial_rms_with_calibration_m * p.predicted_radial_rms_with_calibration_m -
                  p.predicted_radial_rms_m * p.predicted_radial_rms_m);
    std::printf("%5.0f s after the alignment: Monte Carlo RMS %6.1f m, predicted %6.1f m, ratio %.3f\n",
                since_s, std::sqrt(ms), predicted, std::sqrt(ms) / predicted);
    EXPECT_NEAR(std::sqrt(ms) / predicted, 1.0, 0.35) << "at " << since_s << " s";
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

// Parameters without sigma (a file without one, a simulation's truth):
// nothing to judge against.
TEST(VerificationUncertainty, ParametersWithoutSigmaCannotBeJudged) {
  const Scenario sc = verification_log(1200.0, 100.0);
  Verifier verifier(simulated_header(sc), sc.truth, test::declared(sc));
  Simulator sim(sc);
  ImuSample s;
  while (sim.next(s)) verifier.push(s);
  const Verification v = verifier.finish();
  ASSERT_TRUE(v.compensated.ok) << v.compensated.error;
  EXPECT_EQ(v.consistency.state, VerificationConsistency::CannotJudge);
  EXPECT_FALSE(v.compensated.summary.with_calibration);
  const auto j = nlohmann::json::parse(verification_to_json(v, "truth", {}));
  EXPECT_TRUE(j.at("compensated").at("predicted_with_calibration").is_null());
  EXPECT_EQ(j.at("consistency").at("verdict"), "cannot judge");
  EXPECT_TRUE(j.at("consistency").at("largest_ratio").is_null());
  EXPECT_NE(j.at("consistency").at("reason").get<std::string>().find("no sigma"), std::string::npos);
}
