#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>

#include "rinscal/io/document/embedded.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/simulation/simulator.h"

using namespace rinscal;

namespace {

Scenario base_scenario(double duration_s) {
  Scenario sc;
  sc.site = {units::deg(39.7), units::deg(116.3), 50.0};
  sc.path = table2_path();
  sc.rate_hz = 1000.0;
  sc.duration_s = duration_s;
  return sc;
}

Scenario noisy(Scenario sc) {
  sc.sensors.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.0005);
  sc.sensors.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(20);
  sc.sensors.gyro_bias_instability_rad_s = units::deg_per_h(0.001);
  sc.sensors.accel_bias_instability_m_s2 = units::ug(2);
  sc.sensors.gyro_quantum_rad = units::arcsec(0.2);
  sc.sensors.accel_quantum_m_s = 1e-5;
  return sc;
}

std::vector<ImuSample> run(const Scenario& sc) {
  Simulator sim(sc);
  std::vector<ImuSample> out(sim.sample_count());
  for (auto& s : out) EXPECT_TRUE(sim.next(s));
  ImuSample extra;
  EXPECT_FALSE(sim.next(extra));
  return out;
}

bool identical(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].t_s != b[i].t_s || a[i].dtheta_rad != b[i].dtheta_rad || a[i].dv_m_s != b[i].dv_m_s)
      return false;
  return true;
}

// FNV-1a over the bytes of every sample (time, increments, gimbal angles).
std::uint64_t checksum(const Scenario& sc) {
  Simulator sim(sc);
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](double x) {
    unsigned char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  };
  ImuSample s;
  while (sim.next(s)) {
    add(s.t_s);
    for (int i = 0; i < 3; ++i) add(s.dtheta_rad[i]);
    for (int i = 0; i < 3; ++i) add(s.dv_m_s[i]);
    add(s.outer_rad);
    add(s.inner_rad);
  }
  return h;
}

// A base at rest in ENU: the error-free output is the same every sample, so
// what varies is the noise.
Scenario static_scenario(double rate_hz, double duration_s) {
  Scenario sc = base_scenario(duration_s);
  sc.rate_hz = rate_hz;
  sc.path.steps.clear();
  sc.path.end_s = duration_s;
  return sc;
}

// The output as rates (rad/s, m/s^2) per axis: gyro x, y, z, then accelerometer x, y, z.
std::array<std::vector<double>, 6> rates(const Scenario& sc, double skip_s) {
  Simulator sim(sc);
  const double dt = 1.0 / sc.rate_hz;
  std::array<std::vector<double>, 6> y;
  ImuSample s;
  while (sim.next(s)) {
    if (s.t_s <= skip_s) continue;
    for (int i = 0; i < 3; ++i) {
      y[i].push_back(s.dtheta_rad[i] / dt);
      y[3 + i].push_back(s.dv_m_s[i] / dt);
    }
  }
  return y;
}

// Overlapping Allan variance at cluster size m (IEEE Std 952-1997 Annex C):
// the mean over k of (ybar_{k+m} - ybar_k)^2 / 2, ybar_k the mean of y_k .. y_{k+m-1}.
double allan_variance(const std::vector<double>& y, std::size_t m) {
  double mean = 0.0;
  for (double v : y) mean += v / static_cast<double>(y.size());
  std::vector<double> sum(y.size() + 1, 0.0);  // of y - mean: keeps the differences exact
  for (std::size_t i = 0; i < y.size(); ++i) sum[i + 1] = sum[i] + (y[i] - mean);
  double total = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k + 2 * m < sum.size(); ++k, ++count) {
    const double d = (sum[k + 2 * m] - 2.0 * sum[k + m] + sum[k]) / static_cast<double>(m);
    total += d * d;
  }
  return total / (2.0 * static_cast<double>(count));
}

// Allan variance of a stationary first-order Gauss-Markov process, R(t) = s^2 exp(-|t| / T):
//   sigma^2(tau) = Var(ybar) - Cov(ybar_1, ybar_2)
//                = (2 s^2 T / tau) [1 - (T / (2 tau)) (3 - 4 exp(-tau / T) + exp(-2 tau / T))],
// from Var(ybar) = (2 s^2 / tau^2) (tau T - T^2 (1 - e^{-tau/T})) and
// Cov = s^2 T^2 (1 - e^{-tau/T})^2 / tau^2. It is IEEE Std 952-1997 Annex C's
// exponentially correlated noise, (q_c T)^2 / tau [...], with q_c^2 = 2 s^2 / T
// (also El-Sheimy, Hou, Niu, IEEE Trans. Instrum. Meas. 57(1), 2008).
double gauss_markov_avar(const GaussMarkovTerm& g, double tau) {
  const double T = g.tau_s, a = tau / T;
  return 2.0 * g.sigma * g.sigma * T / tau *
         (1.0 - T / (2.0 * tau) * (3.0 - 4.0 * std::exp(-a) + std::exp(-2.0 * a)));
}

double terms_adev(const std::vector<GaussMarkovTerm>& terms, double tau) {
  double avar = 0.0;  // independent processes: the Allan variances add
  for (const GaussMarkovTerm& g : terms) avar += gauss_markov_avar(g, tau);
  return std::sqrt(avar);
}

}  // namespace

TEST(Simulator, ScenariosWithoutTheNewNoiseSimulateAsBefore) {
  // Checksums taken with the simulator before rate random walk and the
  // flicker bias existed (white noise, one Gauss-Markov bias, quantisation):
  // files and code that do not use them must give the same samples bit for
  // bit. The values hold for libstdc++ (std::normal_distribution is
  // implementation-defined) on x86-64.
  Scenario d = default_scenario();
  d.duration_s = 600.0;  // static start and the first ten rotations of Table 2
  EXPECT_EQ(checksum(d), 0xf499c15b4005749dull);
  Scenario gm = noisy(base_scenario(200.0));
  gm.sensors.gyro_bias_tau_s = 100.0;
  gm.sensors.accel_bias_tau_s = 50.0;
  gm.sensors.gyro_bias_instability_rad_s = units::deg_per_h(0.01);
  gm.sensors.accel_bias_instability_m_s2 = units::ug(20);
  EXPECT_EQ(checksum(gm), 0xbb14f93352abb4d8ull);
}

TEST(Simulator, RateRandomWalkVarianceGrowsAsKSquaredT) {
  // Only rate random walk: the bias b(t) starts at 0 and its increments over
  // disjoint windows of length t are independent N(0, K^2 t).
  const double rate = 50.0, length = 4000.0;
  Scenario sc = static_scenario(rate, length);
  const double k_gyro = units::deg_per_h(0.01) / std::sqrt(units::kHour);  // 0.01 deg/h/sqrt(h)
  const double k_accel = units::ug(1.0);                                   // 1 ug/sqrt(s)
  sc.sensors.gyro_rrw_rad_s_sqrt_s = k_gyro;
  sc.sensors.accel_rrw_m_s2_sqrt_s = k_accel;
  const auto y = rates(sc, 0.0);
  for (double window_s : {1.0 / rate, 1.0, 10.0}) {
    const auto lag = static_cast<std::size_t>(std::llround(window_s * rate));
    for (int sensor = 0; sensor < 2; ++sensor) {
      const double k = sensor == 0 ? k_gyro : k_accel;
      double sum2 = 0.0;
      long n = 0;
      for (int axis = 3 * sensor; axis < 3 * sensor + 3; ++axis)
        for (std::size_t i = 0; i + lag < y[axis].size(); i += lag, ++n) {
          const double d = y[axis][i + lag] - y[axis][i];
          sum2 += d * d;
        }
      const double ratio = sum2 / static_cast<double>(n) / (k * k * window_s);
      // n independent squares of N(0, K^2 t): the mean's relative 1-sigma is
      // sqrt(2 / n); 4 sigma.
      const double tol = 4.0 * std::sqrt(2.0 / static_cast<double>(n));
      std::printf("%s rate random walk over %5.2f s: variance / (K^2 t) = %.4f (+- %.4f, n = %ld)\n",
                  sensor == 0 ? "gyro " : "accel", window_s, ratio, tol, n);
      EXPECT_NEAR(ratio, 1.0, tol);
    }
  }
}

TEST(Simulator, BiasInstabilityAllanDeviationMatchesItsClosedForm) {
  // Gyro: the one Gauss-Markov process of old; accelerometer: the flicker sum.
  const double rate = 50.0, skip = 300.0, length = 20000.0;
  Scenario sc = static_scenario(rate, skip + length);
  sc.sensors.gyro_bias_instability_rad_s = units::deg_per_h(0.01);
  sc.sensors.gyro_bias_tau_s = 3.0;
  sc.sensors.accel_bias_model = BiasModel::Flicker;
  sc.sensors.accel_bias_instability_m_s2 = units::ug(10.0);
  sc.sensors.accel_bias_tau_s = 10.0;
  // The processes start at 0; after 10 times the longest correlation time (30 s) they are stationary.
  const auto y = rates(sc, skip);
  const std::vector<GaussMarkovTerm> gyro_terms =
      bias_instability_terms(BiasModel::GaussMarkov, sc.sensors.gyro_bias_instability_rad_s, 3.0);
  const std::vector<GaussMarkovTerm> accel_terms =
      bias_instability_terms(BiasModel::Flicker, sc.sensors.accel_bias_instability_m_s2, 10.0);
  for (double tau : {1.0, 3.0, 10.0, 30.0}) {
    const auto m = static_cast<std::size_t>(std::llround(tau * rate));
    for (int sensor = 0; sensor < 2; ++sensor) {
      double avar = 0.0;
      for (int axis = 3 * sensor; axis < 3 * sensor + 3; ++axis) avar += allan_variance(y[axis], m) / 3.0;
      const double expected = terms_adev(sensor == 0 ? gyro_terms : accel_terms, tau);
      const double ratio = std::sqrt(avar) / expected;
      // The overlapping estimator has at least L / tau degrees of freedom for
      // noise between white and random-walk rate (NIST SP 1065, Table 5), so
      // the Allan deviation of one axis is good to sqrt(tau / (2 L)) (1 sigma)
      // and of the mean of three to sqrt(tau / (6 L)); 4 sigma. Holding the
      // drift over each 20 ms sample changes the closed form by < 0.1 %.
      const double tol = 4.0 * std::sqrt(tau / (6.0 * length));
      std::printf("%s tau %4.0f s: Allan deviation / closed form = %.4f (+- %.4f)\n",
                  sensor == 0 ? "gyro  Gauss-Markov" : "accel flicker     ", tau, ratio, tol);
      EXPECT_NEAR(ratio, 1.0, tol);
    }
  }
}

TEST(Simulator, FlickerBiasHasAnAllanFloorOf0664TimesTheInstability) {
  // IEEE Std 952-1997 Annex C: flicker rate noise of bias instability B has
  // the flat Allan deviation sqrt(2 ln 2 / pi) B = 0.664 B. The sum of
  // Gauss-Markov processes must stay within 20 % of it over two decades
  // around tau_s, and come within 5 % of it at its peak.
  const double B = units::deg_per_h(0.003), tau_c = 100.0;
  const std::vector<GaussMarkovTerm> terms = bias_instability_terms(BiasModel::Flicker, B, tau_c);
  ASSERT_EQ(terms.size(), static_cast<std::size_t>(kFlickerTerms));
  EXPECT_NEAR(terms.front().tau_s, tau_c / 30.0, 1e-12 * tau_c);
  EXPECT_NEAR(terms.back().tau_s, tau_c * 3.0, 1e-12 * tau_c);
  const double floor = std::sqrt(2.0 * std::log(2.0) / units::kPi) * B;
  double lowest = 1e9, highest = 0.0;
  for (int i = 0; i <= 40; ++i) {
    const double tau = tau_c / 20.0 * std::pow(100.0, i / 40.0);  // tau_c / 20 .. 5 tau_c
    const double r = terms_adev(terms, tau) / floor;
    lowest = std::min(lowest, r);
    highest = std::max(highest, r);
  }
  std::printf("flicker Allan deviation / 0.664 B over tau_c/20 .. 5 tau_c: %.3f .. %.3f\n", lowest, highest);
  EXPECT_GT(lowest, 0.8);
  EXPECT_LT(highest, 1.2);
  EXPECT_GT(highest, 0.95);
  // The Gauss-Markov model keeps the old meaning: one process, 1-sigma = instability.
  const std::vector<GaussMarkovTerm> gm = bias_instability_terms(BiasModel::GaussMarkov, B, tau_c);
  ASSERT_EQ(gm.size(), 1u);
  EXPECT_EQ(gm[0].sigma, B);
  EXPECT_EQ(gm[0].tau_s, tau_c);
}

TEST(Simulator, RandomWalkSeedsAreSourcesOfTheirOwn) {
  // Four-seed initialisations (the batch mode's --seed, the emulator, older
  // files) must still give all six sources distinct seeds.
  for (std::uint64_t base = 0; base < 1000; ++base) {
    const NoiseSeeds s = seeds_from_base(base);
    const std::set<std::uint64_t> all{s.gyro_white, s.accel_white, s.gyro_bias,
                                      s.accel_bias, s.gyro_rrw,    s.accel_rrw};
    ASSERT_EQ(all.size(), 6u) << "base " << base;
  }
  Scenario sc = noisy(base_scenario(5.0));
  sc.sensors.gyro_rrw_rad_s_sqrt_s = units::deg_per_h(0.01) / std::sqrt(units::kHour);
  sc.sensors.accel_rrw_m_s2_sqrt_s = units::ug(1.0);
  sc.sensors.gyro_bias_model = BiasModel::Flicker;
  const auto ref = run(sc);
  Scenario other = sc;
  other.seeds.gyro_rrw += 1;
  const auto a = run(other);
  EXPECT_FALSE(identical(ref, a));
  for (std::size_t i = 0; i < ref.size(); ++i) ASSERT_EQ(ref[i].dv_m_s, a[i].dv_m_s);
  other = sc;
  other.seeds.accel_rrw += 1;
  const auto b = run(other);
  EXPECT_FALSE(identical(ref, b));
  for (std::size_t i = 0; i < ref.size(); ++i) ASSERT_EQ(ref[i].dtheta_rad, b[i].dtheta_rad);
}

TEST(Scenario, NewNoiseFieldsAreReadInTheirUnitsAndAbsentMeansOff) {
  nlohmann::json j = nlohmann::json::parse(std::string(embedded_resource("scenarios/default.json")));
  const Scenario old = scenario_from_json(j.dump());
  EXPECT_EQ(old.sensors.gyro_rrw_rad_s_sqrt_s, 0.0);
  EXPECT_EQ(old.sensors.accel_rrw_m_s2_sqrt_s, 0.0);
  EXPECT_EQ(old.sensors.gyro_bias_model, BiasModel::GaussMarkov);
  EXPECT_EQ(old.seeds.gyro_rrw, old.seeds.gyro_white ^ (std::uint64_t{1} << 63));
  j["sensors"]["gyro_rrw_deg_h_sqrt_h"] = 0.002;
  j["sensors"]["accel_rrw_ug_sqrt_s"] = 0.5;
  j["sensors"]["gyro_bias_model"] = "flicker";
  j["sensors"]["accel_bias_model"] = "gauss-markov";
  j["seeds"]["gyro_rrw"] = 11;
  j["seeds"]["accel_rrw"] = 12;
  const Scenario sc = scenario_from_json(j.dump());
  // 0.002 deg/h/sqrt(h) = 0.002 (pi / 180) / 3600 / 60 rad/s/sqrt(s); 0.5 ug/sqrt(s) = 0.5e-6 g0.
  EXPECT_NEAR(sc.sensors.gyro_rrw_rad_s_sqrt_s, 0.002 * units::kPi / 180.0 / 3600.0 / 60.0, 1e-25);
  EXPECT_NEAR(sc.sensors.accel_rrw_m_s2_sqrt_s, 0.5e-6 * 9.80665, 1e-20);
  EXPECT_EQ(sc.sensors.gyro_bias_model, BiasModel::Flicker);
  EXPECT_EQ(sc.sensors.accel_bias_model, BiasModel::GaussMarkov);
  EXPECT_EQ(sc.seeds.gyro_rrw, 11u);
  EXPECT_EQ(sc.seeds.accel_rrw, 12u);
  auto error_of = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json bad = j;
    bad["sensors"][key] = value;
    try {
      scenario_from_json(bad.dump());
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("gyro_bias_model", "pink"),
            "sensors.gyro_bias_model: expected \"gauss-markov\" or \"flicker\"");
  EXPECT_EQ(error_of("accel_rrw_ug_sqrt_s", -1.0), "sensors.accel_rrw_ug_sqrt_s: must not be negative");
  EXPECT_EQ(error_of("gyro_rrw_deg_h_sqrt_h", "x"),
            "sensors.gyro_rrw_deg_h_sqrt_h: expected a finite number");
}

TEST(Simulator, SameSeedsGiveBitIdenticalOutput) {
  const Scenario sc = noisy(base_scenario(200.0));
  EXPECT_TRUE(identical(run(sc), run(sc)));
}

TEST(Simulator, EachSeedChangesOnlyItsOwnSource) {
  const Scenario sc = noisy(base_scenario(5.0));
  const auto ref = run(sc);
  Scenario other = sc;
  other.seeds.gyro_white += 1;
  const auto b = run(other);
  EXPECT_FALSE(identical(ref, b));
  // Accelerometer output untouched by the gyro noise seed.
  for (std::size_t i = 0; i < ref.size(); ++i) ASSERT_EQ(ref[i].dv_m_s, b[i].dv_m_s);
  other = sc;
  other.seeds.accel_bias += 1;
  const auto c = run(other);
  for (std::size_t i = 0; i < ref.size(); ++i) ASSERT_EQ(ref[i].dtheta_rad, c[i].dtheta_rad);
  EXPECT_FALSE(identical(ref, c));
}

TEST(Simulator, StaticEnuBaseSensesEarthRateAndGravity) {
  Scenario sc = base_scenario(1.0);
  sc.path.steps.clear();
  sc.path.end_s = 1.0;
  const double L = sc.site.latitude_rad;
  const Vec3 w = earth_rate_n(L);                               // I = n on a static ENU base
  const Vec3 f(0.0, 0.0, normal_gravity(L, sc.site.height_m));  // specific force: up
  const double dt = 1e-3;
  for (const ImuSample& s : run(sc)) {
    // 1e-12 relative: the quadrature of a constant is exact up to round-off.
    EXPECT_NEAR((s.dtheta_rad / dt - w).norm() / w.norm(), 0.0, 1e-12);
    EXPECT_NEAR((s.dv_m_s / dt - f).norm() / f.norm(), 0.0, 1e-12);
  }
}

TEST(Simulator, InnerRotationIntegratesToTheCommandedAngle) {
  // Step 4 of Table 2 turns the inner axis (IMU z) by +90 deg from 450 s,
  // with IMU z pointing south: the Earth rate adds -Omega cos(L) (t1 - t0) about z.
  Scenario sc = base_scenario(470.0);
  Simulator sim(sc);
  ImuSample s;
  long double sum_z = 0.0;  // long double: the test is about the increments, not summation round-off
  const double t0 = 449.0, t1 = 470.0;
  while (sim.next(s))
    if (s.t_s > t0 + 1e-9) sum_z += s.dtheta_rad.z();
  const double earth = -wgs84::kOmegaIe * std::cos(sc.site.latitude_rad) * (t1 - t0);
  // 1e-12 rad: the increments are exact integrals (Gauss-Legendre split at the
  // profile's corners), so only their own round-off remains.
  EXPECT_NEAR(static_cast<double>(sum_z - earth), units::deg(90.0), 1e-12);
}

TEST(Simulator, EachErrorParameterActsExactlyAsTheModelSays) {
  // Over a window with both axes turning or not, every parameter in turn:
  // output(with one parameter) - output(error-free) must equal the model's
  // difference integrated by an independent 64-point midpoint rule.
  const double t_begin = 455.0;  // mid rotation of step 4 (inner axis cruising)
  const double dt = 1e-3;
  Scenario clean = base_scenario(t_begin + 0.02);
  clean.truth.outer_lever_arm = Vec3(0.03, -0.05, 0.07);  // motion of the IMU centre included
  const ImuErrors zero;
  const CalibVector magnitudes = [] {
    ImuErrors e;
    e.gyro_scale.setConstant(units::ppm(50));
    e.gyro_misalignment.setConstant(units::arcsec(200));
    e.gyro_bias.setConstant(units::deg_per_h(0.03));
    e.accel_scale.setConstant(units::ppm(50));
    e.accel_misalignment.setConstant(units::arcsec(300));
    e.accel_bias.setConstant(units::ug(500));
    e.accel_quadratic.setConstant(units::ug_per_g2(20));
    e.inner_lever_arm.setConstant(units::mm(5));
    e.outer_lever_arm.setConstant(units::mm(50));
    return e.to_vector();
  }();
  Simulator reference(clean);
  for (int p = 0; p < kNumCalibParams; ++p) {
    CalibVector x = clean.truth.to_vector();
    x[p] += magnitudes[p];
    Scenario one = clean;
    one.truth = ImuErrors::from_vector(x);
    Simulator sim(one);
    for (double t0 : {t_begin, t_begin + 0.011}) {
      Vec3 dth_a, dv_a, dth_b, dv_b;
      sim.integrate(t0, t0 + dt, dth_a, dv_a);
      reference.integrate(t0, t0 + dt, dth_b, dv_b);
      Vec3 dth_model = Vec3::Zero(), dv_model = Vec3::Zero();
      const int n = 64;
      for (int i = 0; i < n; ++i) {
        const double t = t0 + (i + 0.5) * dt / n;
        const TruthState ta = sim.truth_at(t), tb = reference.truth_at(t);
        dth_model += (measured_rate(one.truth, ta.w_I_iI) - measured_rate(clean.truth, tb.w_I_iI)) * dt / n;
        dv_model +=
            (measured_force(one.truth, ta.f_I, ta.w_I_iI) - measured_force(clean.truth, tb.f_I, tb.w_I_iI)) *
            dt / n;
      }
      // Midpoint rule over 1/64 ms: relative error ~ (h w)^2 / 24 < 1e-9 of the difference;
      // 1e-6 relative plus 1e-16 absolute (round-off of the subtraction) is the bound.
      EXPECT_NEAR(((dth_a - dth_b) - dth_model).norm(), 0.0, 1e-6 * dth_model.norm() + 1e-16)
          << calib_param_names()[p];
      EXPECT_NEAR(((dv_a - dv_b) - dv_model).norm(), 0.0, 1e-6 * dv_model.norm() + 1e-15)
          << calib_param_names()[p];
      EXPECT_GT((dth_a - dth_b).norm() + (dv_a - dv_b).norm(), 0.0)
          << calib_param_names()[p] << " has no effect";
    }
  }
}

TEST(Simulator, PathGrownLiveEqualsThePathGivenUpFront) {
  // The emulator appends each gimbal command when it arrives; steps appended
  // at their start times give bit for bit the samples of the whole path.
  Scenario full = noisy(base_scenario(560.0));
  full.rate_hz = 200.0;
  full.path.steps.resize(4);
  Scenario live = full;
  live.path.steps.clear();
  Simulator a(full), b(live);
  std::size_t next_step = 0;
  ImuSample sa, sb;
  bool all_equal = true;
  while (a.next(sa)) {
    while (next_step < full.path.steps.size() && full.path.steps[next_step].start_s <= b.time_s())
      ASSERT_TRUE(b.append_step(full.path.steps[next_step++]));
    ASSERT_TRUE(b.next(sb));
    all_equal =
        all_equal && identical({sa}, {sb}) && sa.outer_rad == sb.outer_rad && sa.inner_rad == sb.inner_rad;
  }
  EXPECT_EQ(next_step, 4u);
  EXPECT_TRUE(all_equal);
  // A step in the past is refused.
  RotationStep late = full.path.steps[0];
  late.start_s = 10.0;
  EXPECT_FALSE(b.append_step(late));
}

namespace {

// Error-free and noise-free on a static ENU base at the default site, the
// IMU centre on the rotation centre: the output is the kinematics alone.
Scenario kinematic_scenario(std::vector<RotationStep> steps, double duration_s) {
  Scenario sc = base_scenario(duration_s);
  sc.rate_hz = 200.0;
  sc.path.steps = std::move(steps);
  sc.path.end_s = duration_s;
  return sc;
}

// One outer rotation by 90 deg at 20 deg/s from 1 s: ramps of 1 s, cruise
// from 2 s (at 10 deg) to 5.5 s.
RotationStep outer_90_from_1s() { return {1.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}; }

}  // namespace

TEST(Simulator, AccelerometerDelayShiftsTheVelocityIncrementsByDTimesTheChangeOfSpecificForce) {
  // While the outer axis (east) turns at w, the IMU senses gravity turning:
  // f_I = Rx(-theta) (0, 0, g) = g (0, sin theta, cos theta). Accelerometers d
  // late integrate it over [t0 - d, t1 - d]; against the undelayed increment
  // the difference is exact in closed form, and to first order -d times the
  // rate of change of f over the interval. The gyros are not delayed.
  const Scenario clean = kinematic_scenario({outer_90_from_1s()}, 6.0);
  Scenario late = clean;
  const double d = units::us(500.0);
  late.timing.accel_delay_s = d;
  const std::vector<ImuSample> a = run(clean), b = run(late);
  const double g = normal_gravity(clean.site.latitude_rad, clean.site.height_m);
  const double w = units::deg_per_s(20.0), dt = 1.0 / clean.rate_hz;
  const auto theta = [&](double t) { return units::deg(10.0) + w * (t - 2.0); };
  // The integral of f_I over an interval of length dt centred where the
  // angle is c, (2 g / w) sin(w dt / 2) (0, sin c, cos c): the difference of
  // two, a shift by d, is -(4 g / w) sin(w dt / 2) sin(w d / 2) (0, cos, -sin)
  // of the angle half-way between, written so that nothing cancels.
  const auto shifted_minus_true = [&](double centre_s) {
    const double c = theta(centre_s) - 0.5 * w * d;
    return Vec3(-4.0 * g / w * std::sin(0.5 * w * dt) * std::sin(0.5 * w * d) *
                Vec3(0.0, std::cos(c), -std::sin(c)));
  };
  int checked = 0;
  double worst_exact = 0.0, worst_first_order = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].dtheta_rad, b[k].dtheta_rad) << "t = " << a[k].t_s;
    const double t1 = a[k].t_s, t0 = t1 - dt;
    if (t0 - d < 2.0 || t1 > 5.5) continue;  // cruise only
    const Vec3 diff = b[k].dv_m_s - a[k].dv_m_s;
    const double tm = 0.5 * (t0 + t1);
    const Vec3 exact = shifted_minus_true(tm);
    const Vec3 df_dt = g * w * Vec3(0.0, std::cos(theta(tm)), -std::sin(theta(tm)));
    const Vec3 first_order = -d * df_dt * dt;
    worst_exact = std::max(worst_exact, (diff - exact).norm() / exact.norm());
    worst_first_order = std::max(worst_first_order, (diff - first_order).norm() / first_order.norm());
    ++checked;
  }
  std::printf("accelerometer delay: %d increments, relative to the closed form %.2g, to -d df/dt dt %.2g\n",
              checked, worst_exact, worst_first_order);
  EXPECT_GT(checked, 600);
  // The difference is 8.6e-6 m/s per 5 ms sample; the round-off of the two
  // increments of 0.05 m/s it comes from (1e-17 m/s) is 1e-12 of it. The first-order form leaves d w / 2 =
  // 9e-5 relative (the second-order term) and (w dt)^2 / 24 (the midpoint rate).
  EXPECT_LT(worst_exact, 1e-9);
  EXPECT_LT(worst_first_order, 2e-4);
}

TEST(Simulator, CompensatingTheAccelerometerDelayRestoresTheIncrementsToSecondOrder) {
  // Compensation (nav/imu.h) adds d (dv x dtheta) / dt: the first-order
  // shift of a force fixed in n. On the cruise of the delay test above the
  // delay moves each increment by 8.6e-6 m/s; what the compensation leaves is
  // second order, d w / 2 = 9e-5 of it and the derivative taken d early (the
  // same size), so 5e-4 of the shift bounds it. The gyro increments are left
  // alone; in the dwells the compensation adds d (f x w_ie) dt, the Earth
  // rate's part it keeps (imu.h): at most d g |w_ie| dt = 1.8e-9 m/s.
  const Scenario clean = kinematic_scenario({outer_90_from_1s()}, 6.0);
  Scenario late = clean;
  late.timing.accel_delay_s = units::us(500.0);
  const std::vector<ImuSample> a = run(clean), b = run(late);
  ImuErrors delay;
  delay.accel_delay_s = late.timing.accel_delay_s;
  const Compensation undo(delay), none{ImuErrors{}};
  const double dt = 1.0 / clean.rate_hz;
  double worst_cruise = 0.0, worst_dwell = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    Vec3 th_a, dv_a, th_b, dv_b;
    none.apply(a[k].dtheta_rad, a[k].dv_m_s, dt, th_a, dv_a);
    undo.apply(b[k].dtheta_rad, b[k].dv_m_s, dt, th_b, dv_b);
    ASSERT_EQ(th_a, th_b);
    const double t1 = a[k].t_s, t0 = t1 - dt;
    const double shift = (b[k].dv_m_s - a[k].dv_m_s).norm();
    if (t0 - late.timing.accel_delay_s >= 2.0 && t1 <= 5.5)
      worst_cruise = std::max(worst_cruise, (dv_b - dv_a).norm() / shift);
    else if (t1 < 1.0 - late.timing.accel_delay_s)
      worst_dwell = std::max(worst_dwell, (dv_b - dv_a).norm());
  }
  std::printf("delay compensated: cruise residual %.2g of the shift, dwell residual %.2g m/s\n", worst_cruise,
              worst_dwell);
  EXPECT_LT(worst_cruise, 5e-4);
  const double g = normal_gravity(clean.site.latitude_rad, clean.site.height_m);
  EXPECT_LT(worst_dwell, late.timing.accel_delay_s * g * wgs84::kOmegaIe * dt);
}

TEST(Simulator, WarmUpDriftMeansOverWindowsFollowTheClosedForm) {
  // Static and noise-free: the output less that of the same session without
  // drift is the drift itself, whose mean over [a, b] is
  //   rate (a + b) / 2 + amplitude (1 - tau (exp(-a / tau) - exp(-b / tau)) / (b - a)).
  const Scenario steady = static_scenario(50.0, 3600.0);
  Scenario warming = steady;
  warming.gyro_warm_up.rate_per_s = units::deg_per_h(1.0) / units::kHour * Vec3(0.02, -0.01, 0.03);
  warming.gyro_warm_up.amplitude = units::deg_per_h(1.0) * Vec3(0.01, 0.02, -0.005);
  warming.gyro_warm_up.tau_s = 600.0;
  warming.accel_warm_up.rate_per_s = units::ug(1.0) / units::kHour * Vec3(40.0, -20.0, 10.0);
  warming.accel_warm_up.amplitude = units::ug(1.0) * Vec3(20.0, -10.0, 15.0);
  warming.accel_warm_up.tau_s = 300.0;
  const std::vector<ImuSample> a = run(steady), b = run(warming);
  const auto mean = [](const WarmUpDrift& drift, double lo, double hi) {
    const double tau = drift.tau_s;
    return Vec3(drift.rate_per_s * (0.5 * (lo + hi)) +
                drift.amplitude * (1.0 - tau * (std::exp(-lo / tau) - std::exp(-hi / tau)) / (hi - lo)));
  };
  const double window_s = 60.0;
  const auto per_window = static_cast<std::size_t>(std::llround(window_s * steady.rate_hz));
  double worst = 0.0;
  for (std::size_t start = 0; start < a.size(); start += per_window) {
    long double gyro[3] = {0, 0, 0}, accel[3] = {0, 0, 0};
    for (std::size_t k = start; k < start + per_window; ++k)
      for (int i = 0; i < 3; ++i) {
        gyro[i] += b[k].dtheta_rad[i] - a[k].dtheta_rad[i];
        accel[i] += b[k].dv_m_s[i] - a[k].dv_m_s[i];
      }
    const double lo = static_cast<double>(start) / steady.rate_hz, hi = lo + window_s;
    const Vec3 gyro_expected = mean(warming.gyro_warm_up, lo, hi);
    const Vec3 accel_expected = mean(warming.accel_warm_up, lo, hi);
    for (int i = 0; i < 3; ++i) {
      const double g_err = static_cast<double>(gyro[i]) / window_s - gyro_expected[i];
      const double a_err = static_cast<double>(accel[i]) / window_s - accel_expected[i];
      // Of the drift's own size (0.01 deg/h, 10 ug); the increments carry
      // Earth rate and gravity, 1e3 and 1e5 times larger, so their round-off
      // is what remains: 1e-9 of the drift.
      EXPECT_NEAR(g_err, 0.0, 1e-9 * units::deg_per_h(0.01)) << "gyro " << i << " from " << lo << " s";
      EXPECT_NEAR(a_err, 0.0, 1e-9 * units::ug(10.0)) << "accel " << i << " from " << lo << " s";
      worst = std::max({worst, std::abs(g_err) / units::deg_per_h(0.01), std::abs(a_err) / units::ug(10.0)});
    }
  }
  std::printf("warm-up drift: window means within %.2g of 0.01 deg/h or 10 ug of the closed form\n", worst);
}

TEST(Simulator, NonOrthogonalInnerAxisTurnsTheImuByGammaAboutTheOuterFrameY) {
  // C_b_I = Rx(outer) Ry(gamma) Rz(inner): against the orthogonal gimbal the
  // IMU is turned by gamma about the outer frame's y axis, Rz(-inner) e_y in I.
  // Both axes turning at once (inner from 1 s, outer from 1.5 s), so that the
  // rate's coupling terms are exercised; rate and angular acceleration must
  // be the derivatives of that attitude (central differences).
  const GimbalTrajectory g(RotationPath{
      "both",
      {{1.0, GimbalAxis::Inner, 270.0, 40.0, 30.0}, {1.5, GimbalAxis::Outer, -180.0, 30.0, 25.0}},
      20.0});
  GimbalErrors e;
  e.inner_non_orthogonality_rad = units::arcsec(30.0);
  const double h = 1e-5;
  double worst_attitude = 0.0, worst_rate = 0.0, worst_accel = 0.0;
  for (double t = 0.5; t < 12.0; t += 0.37) {
    const GimbalMotion nominal = g.at(t), real = gimbal_motion(g, e, t);
    EXPECT_EQ(real.inner.angle_rad, nominal.inner.angle_rad);
    EXPECT_EQ(real.outer.angle_rad, nominal.outer.angle_rad);
    const Vec3 expected = e.inner_non_orthogonality_rad * (rot_z(-nominal.inner.angle_rad) * Vec3::UnitY());
    const Vec3 turned = rotvec_from_dcm(nominal.C_b_I.transpose() * real.C_b_I);
    worst_attitude = std::max(worst_attitude, (turned - expected).norm());
    const GimbalMotion before = gimbal_motion(g, e, t - h), after = gimbal_motion(g, e, t + h);
    const Vec3 rate = rotvec_from_dcm(before.C_b_I.transpose() * after.C_b_I) / (2.0 * h);
    const Vec3 accel = (after.w_I_bI - before.w_I_bI) / (2.0 * h);
    worst_rate = std::max(worst_rate, (rate - real.w_I_bI).norm());
    worst_accel = std::max(worst_accel, (accel - real.dw_I_bI).norm());
  }
  std::printf(
      "non-orthogonal gimbal: attitude %.2g rad from the closed form; rate %.2g rad/s, "
      "acceleration %.2g rad/s^2 from the differences\n",
      worst_attitude, worst_rate, worst_accel);
  // Round-off of the rotation vector of a 1.5e-4 rad rotation.
  EXPECT_LT(worst_attitude, 1e-13);
  // The central differences' truncation, h^2 / 6 times the third derivative
  // (below 1 rad/s^3 here), and their round-off, 1e-16 / h; no time sampled
  // is within h of a ramp's start or end (a kink in the rate). Forgetting
  // gamma in the rate or its derivative would leave 1e-5 or more.
  EXPECT_LT(worst_rate, 1e-10);
  EXPECT_LT(worst_accel, 1e-9);
  // Orthogonal: exactly the nominal motion.
  const GimbalMotion nominal = g.at(2.0), same = gimbal_motion(g, GimbalErrors{}, 2.0);
  EXPECT_EQ(same.C_b_I, nominal.C_b_I);
  EXPECT_EQ(same.w_I_bI, nominal.w_I_bI);
  EXPECT_EQ(same.dw_I_bI, nominal.dw_I_bI);
}

TEST(Simulator, NonOrthogonalGimbalMovesTheTrueImuAndNotTheLoggedAngles) {
  // The simulator's truth follows the real gimbal, the log keeps the angles.
  Scenario nominal =
      kinematic_scenario({outer_90_from_1s(), {7.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}}, 14.0);
  Scenario real = nominal;
  real.gimbal_errors.inner_non_orthogonality_rad = units::arcsec(30.0);
  const Simulator a(nominal), b(real);
  for (double t : {0.5, 4.0, 9.0, 13.0}) {
    const TruthState ta = a.truth_at(t), tb = b.truth_at(t);
    const Vec3 expected = units::arcsec(30.0) * (rot_z(-ta.gimbal.inner.angle_rad) * Vec3::UnitY());
    EXPECT_LT((rotvec_from_dcm(ta.C_n_I.transpose() * tb.C_n_I) - expected).norm(), 1e-13) << "t = " << t;
  }
  const std::vector<ImuSample> sa = run(nominal), sb = run(real);
  bool increments_differ = false;
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].outer_rad, sb[k].outer_rad);
    ASSERT_EQ(sa[k].inner_rad, sb[k].inner_rad);
    increments_differ = increments_differ || sa[k].dv_m_s != sb[k].dv_m_s;
  }
  EXPECT_TRUE(increments_differ);
}

TEST(Simulator, EncodersLogScaledAnglesOfTheDelayAgo) {
  // Logged at t: (1 + s) times the angle of t - delay. At a constant rate w
  // that is (1 + s) (theta(t) - w delay); at rest after a step, (1 + s) times
  // the commanded angle. The increments do not change.
  Scenario nominal =
      kinematic_scenario({outer_90_from_1s(), {7.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}}, 15.0);
  Scenario real = nominal;
  GimbalErrors& e = real.gimbal_errors;
  e.outer_encoder_scale = units::ppm(50.0);
  e.inner_encoder_scale = units::ppm(-30.0);
  e.encoder_delay_s = units::ms(2.0);
  const std::vector<ImuSample> sa = run(nominal), sb = run(real);
  const double w = units::deg_per_s(20.0);
  const double so = 1.0 + e.outer_encoder_scale, si = 1.0 + e.inner_encoder_scale;
  int cruising = 0;
  for (std::size_t k = 0; k < sa.size(); ++k) {
    ASSERT_EQ(sa[k].dtheta_rad, sb[k].dtheta_rad);
    ASSERT_EQ(sa[k].dv_m_s, sb[k].dv_m_s);
    const double t = sb[k].t_s;
    // 1e-14 rad: the round-off of angles up to pi / 2.
    if (t > 2.0 + e.encoder_delay_s && t < 5.5) {  // outer cruising, inner at 0
      EXPECT_NEAR(sb[k].outer_rad, so * (units::deg(10.0) + w * (t - 2.0) - w * e.encoder_delay_s), 1e-14);
      EXPECT_EQ(sb[k].inner_rad, 0.0);
      ++cruising;
    }
    if (t > 8.0 + e.encoder_delay_s && t < 11.5) {  // inner cruising, outer at 90 deg
      EXPECT_NEAR(sb[k].outer_rad, so * units::deg(90.0), 1e-14);
      EXPECT_NEAR(sb[k].inner_rad, si * (units::deg(10.0) + w * (t - 8.0) - w * e.encoder_delay_s), 1e-14);
      ++cruising;
    }
  }
  EXPECT_GT(cruising, 1300);
  EXPECT_NEAR(sb.back().outer_rad, so * units::deg(90.0), 1e-14);
  EXPECT_NEAR(sb.back().inner_rad, si * units::deg(90.0), 1e-14);
}

TEST(Scenario, UnitEffectSectionsAreReadInTheirUnitsAndRefuseBadFields) {
  nlohmann::json j = nlohmann::json::parse(std::string(embedded_resource("scenarios/default.json")));
  const nlohmann::json plain = j;
  j["timing"] = {{"accel_delay_us", -250.0}};
  j["warm_up"] = {{"gyro", {{"rate_dph_per_h", {0.02, -0.01, 0.03}}}},
                  {"accel", {{"amplitude_ug", {20.0, -10.0, 15.0}}, {"tau_s", 600.0}}}};
  j["gimbal"] = {{"inner_non_orthogonality_arcsec", 30.0},
                 {"encoder_scale_ppm", {{"outer", 50.0}, {"inner", -30.0}}},
                 {"encoder_delay_ms", 2.0}};
  const Scenario sc = scenario_from_json(j.dump());
  EXPECT_DOUBLE_EQ(sc.timing.accel_delay_s, -250e-6);
  // 0.02 deg/h per hour = 0.02 (pi / 180) / 3600^2 rad/s^2; 20 ug = 20e-6 g0.
  // The conversions round in another order than these products: within 4 ulp.
  EXPECT_DOUBLE_EQ(sc.gyro_warm_up.rate_per_s.x(), 0.02 * units::kPi / 180.0 / 3600.0 / 3600.0);
  EXPECT_DOUBLE_EQ(sc.gyro_warm_up.rate_per_s.y(), -0.01 * units::kPi / 180.0 / 3600.0 / 3600.0);
  EXPECT_EQ(sc.gyro_warm_up.amplitude, Vec3::Zero());
  EXPECT_EQ(sc.gyro_warm_up.tau_s, 0.0);
  EXPECT_EQ(sc.accel_warm_up.rate_per_s, Vec3::Zero());
  EXPECT_DOUBLE_EQ(sc.accel_warm_up.amplitude.z(), 15e-6 * 9.80665);
  EXPECT_EQ(sc.accel_warm_up.tau_s, 600.0);
  EXPECT_DOUBLE_EQ(sc.gimbal_errors.inner_non_orthogonality_rad, 30.0 / 3600.0 * units::kPi / 180.0);
  EXPECT_DOUBLE_EQ(sc.gimbal_errors.outer_encoder_scale, 50e-6);
  EXPECT_DOUBLE_EQ(sc.gimbal_errors.inner_encoder_scale, -30e-6);
  EXPECT_DOUBLE_EQ(sc.gimbal_errors.encoder_delay_s, 2e-3);

  // Absent is off; every field at 0 simulates bit for bit as absent.
  const Scenario off = scenario_from_json(plain.dump());
  EXPECT_EQ(off.timing.accel_delay_s, 0.0);
  EXPECT_EQ(off.gimbal_errors.inner_non_orthogonality_rad, 0.0);
  EXPECT_EQ(off.accel_warm_up.tau_s, 0.0);
  nlohmann::json zero = plain;
  zero["timing"] = {{"accel_delay_us", 0}};
  zero["warm_up"] = {{"gyro", {{"rate_dph_per_h", {0, 0, 0}}, {"amplitude_dph", {0, 0, 0}}, {"tau_s", 100}}},
                     {"accel", {{"rate_ug_per_h", {0, 0, 0}}}}};
  zero["gimbal"] = {{"inner_non_orthogonality_arcsec", 0},
                    {"encoder_scale_ppm", {{"outer", 0}, {"inner", 0}}},
                    {"encoder_delay_ms", 0}};
  Scenario a = off, b = scenario_from_json(zero.dump());
  for (Scenario* s : {&a, &b}) {
    s->rate_hz = 200.0;
    s->duration_s = 400.0;  // static start, the first two rotations of Table 2
  }
  EXPECT_EQ(checksum(a), checksum(b));

  auto error_of = [&](const char* section, const nlohmann::json& value) {
    nlohmann::json bad = plain;
    bad[section] = value;
    try {
      scenario_from_json(bad.dump());
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("timing", 5), "scenario.timing: expected an object");
  EXPECT_EQ(error_of("timing", {{"accel_delay_us", "500"}}),
            "timing.accel_delay_us: expected a finite number");
  EXPECT_EQ(error_of("timing", {{"accel_delay_us", 2e6}}), "timing.accel_delay_us: must lie within +-1 s");
  EXPECT_EQ(error_of("timing", {{"accel_delay_ms", 0.5}}),
            "timing.accel_delay_ms: unknown field (expected accel_delay_us)");
  EXPECT_EQ(error_of("warm_up", {{"gyros", nlohmann::json::object()}}),
            "warm_up.gyros: unknown field (expected gyro, accel)");
  EXPECT_EQ(error_of("warm_up", {{"gyro", {{"rate_dph_per_h", {0.02, 0.01}}}}}),
            "warm_up.gyro.rate_dph_per_h: expected an array of 3 finite numbers (x, y, z)");
  EXPECT_EQ(error_of("warm_up", {{"accel", {{"amplitude_ug", {1, 2, "3"}}}}}),
            "warm_up.accel.amplitude_ug: expected an array of 3 finite numbers (x, y, z)");
  EXPECT_EQ(error_of("warm_up", {{"accel", {{"amplitude_ug", {1, 2, 3}}}}}),
            "warm_up.accel: missing field \"tau_s\" (the time constant of amplitude_ug)");
  EXPECT_EQ(error_of("warm_up", {{"gyro", {{"tau_s", -5}}}}), "warm_up.gyro.tau_s: must be positive");
  EXPECT_EQ(error_of("warm_up", {{"accel", {{"rate_dph_per_h", {1, 2, 3}}}}}),
            "warm_up.accel.rate_dph_per_h: unknown field (expected rate_ug_per_h, amplitude_ug, tau_s)");
  EXPECT_EQ(error_of("gimbal", {{"inner_non_orthogonality_arcsec", 324000}}),
            "gimbal.inner_non_orthogonality_arcsec: must be less than 90 deg (324000 arcsec) in size");
  EXPECT_EQ(error_of("gimbal", {{"encoder_scale_ppm", {{"outer", -1e6}}}}),
            "gimbal.encoder_scale_ppm.outer: must be above -1000000 (an encoder turns with its axis)");
  EXPECT_EQ(error_of("gimbal", {{"encoder_scale_ppm", {{"azimuth", 5}}}}),
            "gimbal.encoder_scale_ppm.azimuth: unknown field (expected outer, inner)");
  EXPECT_EQ(error_of("gimbal", {{"encoder_scale_ppm", {50, 50}}}),
            "gimbal.encoder_scale_ppm: expected an object");
  EXPECT_EQ(error_of("gimbal", {{"encoder_delay_ms", -1500}}),
            "gimbal.encoder_delay_ms: must lie within +-1 s");
  nlohmann::json delayed_truth = plain;
  delayed_truth["truth"]["timing"] = {{"accel_delay_us", 500}};
  try {
    scenario_from_json(delayed_truth.dump());
    ADD_FAILURE() << "a delay in the truth was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              "truth.timing: give the accelerometer delay as the scenario's timing.accel_delay_us");
  }
}

// The base vibration's velocity, offset and acceleration are one motion: the
// accelerometers on a still gimbal feel its acceleration, so the velocity
// increments of a vibrating base less those of a still one sum to the
// change of its velocity (to the Coriolis term 2 w_ie x v, below 1e-4 of
// it), and its samples have the 1-sigma asked.
TEST(Simulator, BaseVibrationIsFeltAsTheAccelerationOfItsVelocity) {
  Scenario still = base_scenario(20.0);
  still.path.steps.clear();
  still.path.end_s = 20.0;
  Scenario shaking = still;
  shaking.base_vibration.velocity_rms_m_s = 1e-4;
  const std::vector<ImuSample> a = run(still), b = run(shaking);
  const BaseVibrationPath base(shaking.base_vibration, shaking.seeds.base_vibration);
  Vec3 felt = Vec3::Zero();
  double sum_square = 0.0;
  int points = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    felt += b[i].dv_m_s - a[i].dv_m_s;  // I = n on the static ENU base
    if ((i + 1) % 50 != 0) continue;
    const Vec3 expected = base.at(b[i].t_s).velocity - base.at(0.0).velocity;
    EXPECT_NEAR((felt - expected).norm(), 0.0, 1e-4 * 1e-4 + 1e-12) << "at t = " << b[i].t_s;
    sum_square += base.at(b[i].t_s).velocity.squaredNorm();
    ++points;
  }
  // 1200 samples of three axes, 20 s over tones of 1 Hz and up: the
  // mean square is within 25 % of 3 sigma^2 (the tones' few cycles at the
  // low end are what spread it).
  EXPECT_NEAR(std::sqrt(sum_square / points / 3.0) / 1e-4, 1.0, 0.25);
  // The offset's and the velocity's central differences over 2 us (their
  // error h^2 w^2 / 6 relative, 1e-9 at 30 Hz).
  const BaseMotion m = base.at(1.0), before = base.at(1.0 - 1e-6), after = base.at(1.0 + 1e-6);
  EXPECT_NEAR(((after.offset - before.offset) / 2e-6 - m.velocity).norm(), 0.0, 1e-12);
  EXPECT_NEAR(((after.velocity - before.velocity) / 2e-6 - m.acceleration).norm(), 0.0, 1e-10);
}

TEST(Scenario, BaseVibrationIsReadInMmPerSecondAndRefusesBadFields) {
  nlohmann::json j = nlohmann::json::parse(std::string(embedded_resource("scenarios/default.json")));
  j["base_vibration"] = {{"velocity_rms_mm_s", 0.05}, {"band_hz", {2.0, 40.0}}};
  j["seeds"]["base_vibration"] = 77u;
  const Scenario sc = scenario_from_json(j.dump());
  EXPECT_DOUBLE_EQ(sc.base_vibration.velocity_rms_m_s, 5e-5);
  EXPECT_EQ(sc.base_vibration.low_hz, 2.0);
  EXPECT_EQ(sc.base_vibration.high_hz, 40.0);
  EXPECT_EQ(sc.seeds.base_vibration, 77u);
  auto error_of = [&](const nlohmann::json& value) {
    nlohmann::json bad = j;
    bad["base_vibration"] = value;
    try {
      scenario_from_json(bad.dump());
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of({{"velocity_rms_mm_s", -1}}), "base_vibration.velocity_rms_mm_s: must not be negative");
  EXPECT_EQ(error_of({{"band_hz", {30, 1}}}),
            "base_vibration.band_hz: expected [low, high] with 0 < low <= high");
  EXPECT_EQ(error_of({{"velocity_rms_m_s", 1e-4}}),
            "base_vibration.velocity_rms_m_s: unknown field (expected velocity_rms_mm_s, band_hz)");
}
