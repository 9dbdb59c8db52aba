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
