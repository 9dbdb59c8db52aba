#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rinscal/calibration/thermal_fit.h"

using namespace rinscal;

namespace {

// A unit whose 31 parameters follow p(T) = ref + c1 d + c2 d^2, d = T - 20,
// calibrated at `temps` with the stated sigma (1 user unit per parameter,
// 1 us for the delay) and Gaussian noise of noise x sigma.
struct Truth {
  ThermalVector ref, c1, c2, sigma;
};

Truth truth(std::mt19937_64& rng, double c2_scale) {
  std::normal_distribution<double> g;
  Truth t;
  for (int p = 0; p < kNumThermalParams; ++p) {
    const double unit = p < kNumCalibParams ? calib_param_units()[p].si_per_unit : 1e-6;
    t.sigma[p] = unit;
    t.ref[p] = 20.0 * g(rng) * unit;
    t.c1[p] = 0.5 * g(rng) * unit;  // per degC: 20 sigma over 40 degC
    t.c2[p] = c2_scale * unit;
  }
  return t;
}

std::vector<ThermalSessionInput> campaign(const Truth& t, const std::vector<double>& temps, double noise,
                                          std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  std::vector<ThermalSessionInput> out;
  for (std::size_t i = 0; i < temps.size(); ++i) {
    ThermalSessionInput s;
    s.id = std::to_string(i + 1);
    s.temperature.samples = 1000;
    s.temperature.mean_c = s.temperature.min_c = s.temperature.max_c = temps[i];
    s.temperature.rate_c_per_h = 0.0;
    const double d = temps[i] - 20.0;
    ThermalVector x;
    for (int p = 0; p < kNumThermalParams; ++p)
      x[p] = t.ref[p] + d * (t.c1[p] + d * t.c2[p]) + noise * t.sigma[p] * g(rng);
    s.estimate = thermal_errors(x);
    s.sigma = thermal_errors(t.sigma);
    out.push_back(s);
  }
  return out;
}

const std::vector<double> kFive = {-20.0, 0.0, 20.0, 40.0, 60.0};

int param(const char* name) {
  for (int i = 0; i < kNumThermalParams; ++i)
    if (std::string(thermal_param_names()[i]) == name) return i;
  ADD_FAILURE() << name;
  return 0;
}

}  // namespace

// Five plateaus, d = -40, -20, 0, 20, 40 about T_ref = 20, equal sigmas: the
// linear fit's sigmas are the closed forms sigma / sqrt(5) and
// sigma / sqrt(sum d^2 = 4000), uncorrelated (the reference is the mean), and
// noise-free data give the truth back.
TEST(ThermalFit, LinearSigmasAreTheClosedForm) {
  std::mt19937_64 rng(1);
  const Truth t = truth(rng, 0.0);
  const ThermalFit fit = fit_thermal(campaign(t, kFive, 0.0, rng), {20.0, ThermalOrder::Linear});
  const ThermalModel& m = fit.model;
  const ThermalVector ref = thermal_vector(m.at_reference), c1 = thermal_vector(m.coefficients.per_c);
  const ThermalVector s_ref = thermal_vector(m.sigma_at_reference), s_c1 = thermal_vector(m.sigma_per_c);
  for (int p = 0; p < kNumThermalParams; ++p) {
    SCOPED_TRACE(thermal_param_names()[p]);
    EXPECT_EQ(m.order[p], 1);
    EXPECT_NEAR(ref[p], t.ref[p], 1e-12 * std::abs(t.ref[p]) + 1e-9 * t.sigma[p]);
    EXPECT_NEAR(c1[p], t.c1[p], 1e-9 * t.sigma[p]);
    EXPECT_NEAR(s_ref[p], t.sigma[p] / std::sqrt(5.0), 1e-12 * t.sigma[p]);
    EXPECT_NEAR(s_c1[p], t.sigma[p] / std::sqrt(4000.0), 1e-12 * t.sigma[p]);
    EXPECT_NEAR(m.correlation[p][0], 0.0, 1e-12);
    EXPECT_NEAR(fit.parameters[p].chi2, 0.0, 1e-12);
    EXPECT_EQ(fit.parameters[p].dof, 3);
    EXPECT_TRUE(std::isnan(fit.parameters[p].quadratic_z));
  }
  // sigma at T: sqrt(sigma_ref^2 + d^2 sigma_c1^2); at T_ref + 60 degC
  // (extrapolated 20 degC past the warmest plateau) 1/5 + 3600/4000 of sigma^2.
  const ThermalVector at80 = thermal_vector(m.sigma_at(80.0));
  const ThermalVector v80 = thermal_vector(m.at(80.0));
  for (int p = 0; p < kNumThermalParams; ++p) {
    EXPECT_NEAR(at80[p], t.sigma[p] * std::sqrt(0.2 + 0.9), 1e-12 * t.sigma[p]);
    EXPECT_NEAR(v80[p], t.ref[p] + 60.0 * t.c1[p], 1e-9 * t.sigma[p] + 1e-12 * std::abs(t.ref[p]));
  }
  EXPECT_EQ(m.min_c, -20.0);
  EXPECT_EQ(m.max_c, 60.0);
}

// The coefficient errors over 200 campaigns of five plateaus with honest
// sigmas. The sigmas are scaled by chi^2 / dof where it exceeds 1 (dof 3),
// so E[(error / sigma)^2] is not 1 but E[min(1, 3 / chi^2_3)] =
// P(chi^2_3 < 3) + 3 P(chi^2_1 > 3) = 0.858 (closed form below), RMS 0.93.
TEST(ThermalFit, CoefficientErrorsMatchTheirSigmaOverManyCampaigns) {
  const double r = std::sqrt(1.5);
  const double expected = std::erf(r) - std::sqrt(6.0 / M_PI) * std::exp(-1.5) + 3.0 * std::erfc(r);
  EXPECT_NEAR(expected, 0.858, 0.001);
  double sum = 0.0;
  int n = 0, beyond3 = 0;
  for (int seed = 0; seed < 200; ++seed) {
    std::mt19937_64 rng(100 + seed);
    const Truth t = truth(rng, 0.0);
    const ThermalFit fit = fit_thermal(campaign(t, kFive, 1.0, rng), {20.0, ThermalOrder::Linear});
    const ThermalVector ref = thermal_vector(fit.model.at_reference);
    const ThermalVector c1 = thermal_vector(fit.model.coefficients.per_c);
    const ThermalVector s_ref = thermal_vector(fit.model.sigma_at_reference);
    const ThermalVector s_c1 = thermal_vector(fit.model.sigma_per_c);
    for (int p = 0; p < kNumThermalParams; ++p) {
      const double z[2] = {(ref[p] - t.ref[p]) / s_ref[p], (c1[p] - t.c1[p]) / s_c1[p]};
      for (double zi : z) {
        sum += zi * zi;
        beyond3 += std::abs(zi) > 3.0;
        ++n;
      }
    }
  }
  // 12400 z^2 of variance ~2: the mean's sd is ~0.013.
  EXPECT_NEAR(sum / n, expected, 0.05);
  EXPECT_LT(beyond3, n / 100);  // a normal's 0.27% (less, scaled)
  std::printf(
      "thermal fit, 5 plateaus, honest sigmas: RMS(error/sigma) %.3f (expected %.3f), |z| > 3: %d of %d\n",
      std::sqrt(sum / n), std::sqrt(expected), beyond3, n);
}

// Sessions scattering 3x more than their sigmas (20 plateaus, dof 18): the
// Birge ratio is ~3, the sigmas are the unscaled ones times it, and the
// scaled sigmas are honest again: RMS(error / sigma) near 1 (1.06, a t).
TEST(ThermalFit, OptimisticSigmasAreScaledByTheBirgeRatio) {
  std::vector<double> temps;
  for (int i = 0; i < 20; ++i) temps.push_back(-30.0 + 5.0 * i);
  double sum = 0.0, birge = 0.0;
  int n = 0;
  for (int seed = 0; seed < 50; ++seed) {
    std::mt19937_64 rng(500 + seed);
    const Truth t = truth(rng, 0.0);
    const std::vector<ThermalSessionInput> sessions = campaign(t, temps, 3.0, rng);
    const ThermalFit fit = fit_thermal(sessions, {20.0, ThermalOrder::Linear});
    const ThermalFit unscaled = fit_thermal(campaign(t, temps, 0.0, rng), {20.0, ThermalOrder::Linear});
    const ThermalVector c1 = thermal_vector(fit.model.coefficients.per_c);
    const ThermalVector s_c1 = thermal_vector(fit.model.sigma_per_c);
    const ThermalVector s_c1_unscaled = thermal_vector(unscaled.model.sigma_per_c);
    for (int p = 0; p < kNumThermalParams; ++p) {
      const ThermalParameterFit& pf = fit.parameters[p];
      EXPECT_EQ(pf.dof, 18);
      EXPECT_NEAR(s_c1[p], s_c1_unscaled[p] * std::max(1.0, pf.birge()), 1e-12 * s_c1[p]);
      sum += std::pow((c1[p] - t.c1[p]) / s_c1[p], 2);
      birge += pf.birge();
      ++n;
    }
  }
  EXPECT_NEAR(birge / n, 3.0, 0.15);  // E[sqrt(chi^2_18 / 18)] x 3 = 2.96
  // error / scaled sigma is Student's t with 18 dof: variance 18 / 16.
  EXPECT_NEAR(std::sqrt(sum / n), std::sqrt(18.0 / 16.0), 0.06);
  std::printf(
      "thermal fit, 20 sessions at 3x their sigma: mean Birge ratio %.3f, RMS(error/sigma) of c1 %.3f\n",
      birge / n, std::sqrt(sum / n));
}

// The order test on data of known order, 5 plateaus. Linear truth: c2 is
// kept where |z| > 3, which the noise alone passes rarely (a normal's 0.27%;
// somewhat more, since z's sigma is scaled with 2 degrees of freedom).
// A strong quadratic (c2 = 10 x its sigma): kept everywhere.
TEST(ThermalFit, AutoOrderPicksOneOnLinearAndTwoOnQuadraticData) {
  // sigma_c2 of the quadratic on the five plateaus: from a noise-free fit.
  std::mt19937_64 rng0(3);
  const Truth t0 = truth(rng0, 0.0);
  const ThermalFit exact = fit_thermal(campaign(t0, kFive, 0.0, rng0), {20.0, ThermalOrder::Quadratic});
  const double sigma_c2 = thermal_vector(exact.model.sigma_per_c2)[0] / t0.sigma[0];  // per user unit
  // Closed form: sigma / |q|, q the part of d^2 orthogonal to 1 and d. With
  // d = -40..40 symmetric, q = d^2 - mean d^2 = 800, -400, -800, -400, 800:
  // |q|^2 = 2.24e6.
  EXPECT_NEAR(sigma_c2, 1.0 / std::sqrt(2.24e6), 1e-12);

  int linear_kept = 0, quadratic_kept = 0, total = 0;
  for (int seed = 0; seed < 100; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    const Truth lin = truth(rng, 0.0);
    const Truth quad = truth(rng, 10.0 * sigma_c2);
    const ThermalFit a = fit_thermal(campaign(lin, kFive, 1.0, rng));
    const ThermalFit b = fit_thermal(campaign(quad, kFive, 1.0, rng));
    for (int p = 0; p < kNumThermalParams; ++p) {
      linear_kept += a.model.order[p] == 2;
      quadratic_kept += b.model.order[p] == 2;
      ++total;
      if (b.model.order[p] == 2) {
        const double c2 = thermal_vector(b.model.coefficients.per_c2)[p];
        const double s2 = thermal_vector(b.model.sigma_per_c2)[p];
        EXPECT_LT(std::abs(c2 - quad.c2[p]), 5.0 * s2);
      }
    }
  }
  EXPECT_LT(linear_kept, total / 50);
  EXPECT_GT(quadratic_kept, total * 99 / 100);
  std::printf("order test, 5 plateaus: order 2 on linear data %d of %d, on c2 = 10 sigma %d of %d\n",
              linear_kept, total, quadratic_kept, total);
}

// Two plateaus: order 1 (auto cannot try 2); order 2 asked is refused.
TEST(ThermalFit, SessionCountsAndTemperaturesDecideWhatCanBeFitted) {
  std::mt19937_64 rng(4);
  const Truth t = truth(rng, 0.0);
  const ThermalFit two = fit_thermal(campaign(t, {0.0, 40.0}, 1.0, rng));
  for (int p = 0; p < kNumThermalParams; ++p) EXPECT_EQ(two.model.order[p], 1);
  EXPECT_EQ(two.parameters[0].dof, 0);
  EXPECT_EQ(two.parameters[0].birge(), 0.0);
  EXPECT_THROW(fit_thermal(campaign(t, {0.0, 40.0}, 1.0, rng), {20.0, ThermalOrder::Quadratic}),
               ThermalFitError);
  // Three sessions on two plateaus (0 and 0.3 degC are one): still order 1 only.
  EXPECT_THROW(fit_thermal(campaign(t, {0.0, 0.3, 40.0}, 1.0, rng), {20.0, ThermalOrder::Quadratic}),
               ThermalFitError);
  const auto message = [&](const std::vector<ThermalSessionInput>& s) {
    try {
      fit_thermal(s);
    } catch (const ThermalFitError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(campaign(t, {20.0}, 1.0, rng)).find("two temperatures"), std::string::npos);
  EXPECT_NE(message(campaign(t, {20.0, 20.2, 19.9}, 1.0, rng)).find("one temperature"), std::string::npos);
  std::vector<ThermalSessionInput> s = campaign(t, kFive, 1.0, rng);
  s[2].temperature = SessionTemperature{};
  EXPECT_EQ(message(s), "session 3: no temperature");
  s = campaign(t, kFive, 1.0, rng);
  s[1].sigma.accel_bias.y() = -1.0;
  EXPECT_EQ(message(s), "session 2: accel.bias.y sigma is negative or not finite");
  s = campaign(t, kFive, 1.0, rng);
  s[4].id = "2";  // the file names sessions by id
  EXPECT_EQ(message(s), "session 2: given twice");
}

// Sessions that did not estimate the delay (sigma 0): it is not in the
// model (order 0, zero), its residuals NaN; the others are fitted.
TEST(ThermalFit, AParameterNoSessionEstimatedIsLeftOut) {
  std::mt19937_64 rng(5);
  const Truth t = truth(rng, 0.0);
  std::vector<ThermalSessionInput> s = campaign(t, kFive, 1.0, rng);
  for (ThermalSessionInput& x : s) x.sigma.accel_delay_s = 0.0;
  const ThermalFit fit = fit_thermal(s);
  EXPECT_EQ(fit.model.order[kThermalDelayIndex], 0);
  EXPECT_EQ(fit.model.at_reference.accel_delay_s, 0.0);
  EXPECT_EQ(fit.model.sigma_per_c.accel_delay_s, 0.0);
  EXPECT_TRUE(std::isnan(fit.sessions[0].residual_z[kThermalDelayIndex]));
  EXPECT_GE(fit.model.order[0], 1);
}

// One session 10 sigma off in one parameter is named; the rest are not.
TEST(ThermalFit, ResidualsAgainstTheSessionsSigmaNameTheOutliers) {
  std::mt19937_64 rng(6);
  const Truth t = truth(rng, 0.0);
  std::vector<double> temps;
  for (int i = 0; i < 12; ++i) temps.push_back(-40.0 + 10.0 * i);
  std::vector<ThermalSessionInput> s = campaign(t, temps, 0.0, rng);
  const int p = param("accel.bias.z");
  s[4].estimate.accel_bias.z() += 10.0 * t.sigma[p];
  const ThermalFit fit = fit_thermal(s, {20.0, ThermalOrder::Linear});
  ASSERT_EQ(fit.outliers.size(), 1u);
  EXPECT_EQ(fit.outliers[0].session, 4);
  EXPECT_EQ(fit.outliers[0].parameter, p);
  EXPECT_GT(fit.outliers[0].z, 8.0);  // 10, less what the line took up
  EXPECT_EQ(fit.sessions[4].residual_z[p], fit.outliers[0].z);
}

// A campaign up from -20 to +60 and back down to 0: the first session has no
// direction, the way up heats, the way down cools (by the order; the rates
// are 0). The cooling sessions' gyro x bias is 5 sigma higher: each pair at
// one temperature shows -5 sigma (heating - cooling), z = -5 / sqrt(2).
// A session's own rate overrides the order.
TEST(ThermalFit, HysteresisComparesHeatingAndCoolingAtOneTemperature) {
  std::mt19937_64 rng(7);
  const Truth t = truth(rng, 0.0);
  std::vector<ThermalSessionInput> s = campaign(t, {-20.0, 0.0, 20.0, 40.0, 60.0, 40.0, 21.5, 0.0}, 0.0, rng);
  const int p = param("gyro.bias.x");
  for (int i = 5; i < 8; ++i) s[i].estimate.gyro_bias.x() += 5.0 * t.sigma[p];
  const ThermalFit fit = fit_thermal(s, {20.0, ThermalOrder::Linear, 2.0});
  const ThermalDirection u = ThermalDirection::Unknown, h = ThermalDirection::Heating,
                         c = ThermalDirection::Cooling;
  const ThermalDirection want[8] = {u, h, h, h, h, c, c, c};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(fit.sessions[i].direction, want[i]) << i;
  ASSERT_EQ(fit.hysteresis.size(), 3u);
  const int pairs[3][2] = {{1, 7}, {2, 6}, {3, 5}};
  for (int k = 0; k < 3; ++k) {
    const ThermalHysteresis& hy = fit.hysteresis[k];
    EXPECT_EQ(hy.heating, pairs[k][0]);
    EXPECT_EQ(hy.cooling, pairs[k][1]);
    // 20 and 21.5 degC: the model's slope over 1.5 degC is taken out, less
    // the slope's error (the offsets tilt the line): 0.0015 sigma here.
    const double tol = k == 1 ? 0.01 : 1e-9;
    EXPECT_NEAR(hy.difference[p], -5.0 * t.sigma[p], tol * t.sigma[p]);
    EXPECT_NEAR(hy.z[p], -5.0 / std::sqrt(2.0), tol);
    EXPECT_NEAR(hy.z[param("accel.bias.x")], 0.0, 1e-9);
  }
  // 2 degC tolerance: 21.5 against 20 pairs, 1 degC does not.
  EXPECT_EQ(fit_thermal(s, {20.0, ThermalOrder::Linear, 1.0}).hysteresis.size(), 2u);
  // The first session heating at 10 degC/h by its own rate.
  s[0].temperature.rate_c_per_h = 10.0;
  s[1].temperature.rate_c_per_h = -3.0;
  const ThermalFit by_rate = fit_thermal(s, {20.0, ThermalOrder::Linear});
  EXPECT_EQ(by_rate.sessions[0].direction, h);
  EXPECT_EQ(by_rate.sessions[1].direction, c);
  EXPECT_EQ(by_rate.sessions[2].direction, h);  // warmer than the previous
  EXPECT_STREQ(thermal_direction_name(c), "cooling");
}

// The sigma at T from the coefficients' covariance, with the reference far
// from the sessions (T_ref 0, plateaus 20..60: p_ref and c1 strongly
// correlated): the closed form of a line, sigma^2 (1/n + (T - mean)^2 / Sxx),
// whatever T_ref; and the scatter of at(T) over 400 campaigns agrees.
TEST(ThermalFit, SigmaAtATemperatureCarriesTheCorrelations) {
  const std::vector<double> temps = {20.0, 30.0, 40.0, 50.0, 60.0};  // mean 40, Sxx 1000
  std::mt19937_64 rng0(8);
  const Truth t = truth(rng0, 0.0);
  const ThermalFit fit = fit_thermal(campaign(t, temps, 0.0, rng0), {0.0, ThermalOrder::Linear});
  EXPECT_LT(fit.model.correlation[0][0], -0.9);  // p(0) and c1 of a line fitted at 20..60 degC
  for (double temp : {-10.0, 0.0, 40.0, 75.0}) {
    const ThermalVector s = thermal_vector(fit.model.sigma_at(temp));
    const double k = std::sqrt(0.2 + (temp - 40.0) * (temp - 40.0) / 1000.0);
    for (int p = 0; p < kNumThermalParams; ++p) EXPECT_NEAR(s[p], t.sigma[p] * k, 1e-9 * t.sigma[p]) << temp;
  }
  // Monte Carlo at -10 degC, outside the range: the scatter against the
  // sigma of the noise-free fit (unscaled: the noisy fits' Birge scaling
  // would make each one's own sigma conservative, as above).
  double sum = 0.0;
  int n = 0;
  const ThermalVector s_at = thermal_vector(fit.model.sigma_at(-10.0));
  for (int seed = 0; seed < 400; ++seed) {
    std::mt19937_64 rng(2000 + seed);
    const ThermalFit f = fit_thermal(campaign(t, temps, 1.0, rng), {0.0, ThermalOrder::Linear});
    const ThermalVector at = thermal_vector(f.model.at(-10.0));
    for (int p = 0; p < kNumThermalParams; ++p) {
      const double truth_at = t.ref[p] - 30.0 * t.c1[p];  // the truth is about 20 degC
      sum += std::pow((at[p] - truth_at) / s_at[p], 2);
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(sum / n), 1.0, 0.03);  // 12400 values, sd of the RMS ~0.006
  std::printf("thermal model at -10 degC (T_ref 0, plateaus 20..60): RMS(error/sigma_at) %.3f over %d\n",
              std::sqrt(sum / n), n);
}
