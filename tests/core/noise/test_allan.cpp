#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "rinscal/io/store/sample_store.h"
#include "rinscal/math/units.h"
#include "rinscal/noise/allan.h"
#include "rinscal/simulation/simulator.h"

using namespace rinscal;

namespace {

const double kFlat = 2.0 * std::log(2.0) / units::kPi;  // plateau sigma^2 = kFlat B^2 (IEEE 952 Annex C)

// n samples at interval dt_s; draw(a) gives the increment of axis a (0-2
// gyro, rad; 3-5 accel, m/s), axes drawn in order within each sample.
template <class Draw>
std::vector<ImuSample> make_samples(std::size_t n, double dt_s, Draw draw) {
  std::vector<ImuSample> s(n);
  for (std::size_t k = 0; k < n; ++k) {
    s[k].t_s = static_cast<double>(k + 1) * dt_s;
    for (int a = 0; a < kNumNoiseAxes; ++a) (a < 3 ? s[k].dtheta_rad[a] : s[k].dv_m_s[a - 3]) = draw(a);
  }
  return s;
}

// White noise N (rad/sqrt(s) or m/s/sqrt(s)) integrated over dt_s.
double white(std::mt19937_64& rng, double N, double dt_s) {
  return N * std::sqrt(dt_s) * std::normal_distribution<double>()(rng);
}

// Exact Allan variance of a discrete stationary rate y_k at cluster size m,
// (4 V(m) - V(2m)) / (2 m^2) with V(m) the variance of a sum of m samples,
// here for a first-order Gauss-Markov rate of variance s2 and lag-one
// correlation phi.
double gauss_markov_avar(double s2, double phi, double m) {
  auto V = [&](double k) {
    return s2 * (k * (1.0 + phi) / (1.0 - phi) -
                 2.0 * phi * (1.0 - std::pow(phi, k)) / ((1.0 - phi) * (1.0 - phi)));
  };
  return (4.0 * V(m) - V(2.0 * m)) / (2.0 * m * m);
}

// An exact model curve: tau0 = 1/128 s so that m = 128 is tau = 1 s, error
// bars as for 2^24 samples (36 h).
AllanCurve exact_curve(double Q, double N, double B, double K) {
  AllanCurve c;
  c.sample_interval_s = 1.0 / 128.0;
  const double n = std::exp2(24.0);
  for (int m = 1; 2.0 * m <= n; m *= 2) {
    AllanPoint p;
    p.m = m;
    p.tau_s = m * c.sample_interval_s;
    p.independent_clusters = n / m;
    p.relative_error = 1.0 / std::sqrt(2.0 * ((m == 1 ? n / 2 : n / m) - 1.0));
    const double t = p.tau_s;
    p.adev.fill(std::sqrt(3.0 * Q * Q / (t * t) + N * N / t + kFlat * B * B + K * K * t / 3.0));
    c.points.push_back(p);
  }
  return c;
}

}  // namespace

TEST(Allan, WhiteNoiseFollowsInverseSqrtTauAndIsNotBiasInstability) {
  const double dt = 0.01;
  const std::size_t n = 720000;  // 2 h at 100 Hz
  const double N_gyro = units::deg_per_sqrt_h(0.002), N_accel = units::ug_per_sqrt_hz(20);
  std::mt19937_64 rng(11);
  const auto s = make_samples(n, dt, [&](int a) { return white(rng, a < 3 ? N_gyro : N_accel, dt); });
  const AllanCurve c = allan_deviation(s);
  ASSERT_EQ(c.points.size(), 19u);  // m = 1 ... 2^18 <= n / 2
  EXPECT_DOUBLE_EQ(c.sample_interval_s, dt);
  for (const AllanPoint& p : c.points)
    for (int a = 0; a < kNumNoiseAxes; ++a) {
      // Each point within 3 sigma of its own relative error (IEEE 952 Annex C).
      const double truth = (a < 3 ? N_gyro : N_accel) / std::sqrt(p.tau_s);
      EXPECT_LT(std::abs(p.adev[a] / truth - 1.0), 3.0 * p.relative_error)
          << "axis " << a << " tau " << p.tau_s;
    }
  const auto fits = fit_noise_terms(c);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    const NoiseTerms& f = fits[a];
    const double N = a < 3 ? N_gyro : N_accel;
    // N rests on the m = 1 point, n / 2 effective clusters: 1-sigma 1/sqrt(n) = 0.12 %.
    EXPECT_NEAR(f.white.sigma / N, 1.0 / std::sqrt(n), 0.3 / std::sqrt(n)) << a;
    EXPECT_NEAR(f.white.value, N, 3.0 * f.white.sigma) << a;
    EXPECT_TRUE(f.white.significant);
    EXPECT_DOUBLE_EQ(f.first_tau_s, dt);  // no point left out
    EXPECT_LT(f.chi2_per_dof, 2.0) << a;
    EXPECT_FALSE(f.bias_instability.significant) << a;
    EXPECT_EQ(f.bias_instability.value, 0.0);
    EXPECT_FALSE(f.rate_random_walk.significant) << a;
    EXPECT_FALSE(f.quantization.significant) << a;
    // The bias instability the curve could hide: as a plateau, about the
    // deviation of the last point, whose scatter (n / m = 2.7) hides it.
    const double hidden = std::sqrt(kFlat) * f.bias_instability.sigma,
                 last = N / std::sqrt(c.points.back().tau_s);
    EXPECT_GT(hidden, 0.5 * last) << a;
    EXPECT_LT(hidden, 1.5 * last) << a;
    if (a == 0)
      std::printf("white: N = %.7f deg/sqrt(h) +- %.2f %% (truth %.7f), B absent, < %.5f deg/h (1 sigma)\n",
                  units::to_deg_per_sqrt_h(f.white.value), 100.0 * f.white.sigma / f.white.value,
                  units::to_deg_per_sqrt_h(N), units::to_deg_per_h(f.bias_instability.sigma));
  }
}

TEST(Allan, RateRandomWalkRisesWithSqrtTau) {
  const double dt = 0.01;
  const std::size_t n = 720000;
  // White noise crossing the rate random walk at tau = sqrt(3) N / K = 20 s.
  const double N = units::deg_per_sqrt_h(0.002), K = std::sqrt(3.0) * N / 20.0;
  std::mt19937_64 rng(12);
  std::array<double, kNumNoiseAxes> rate{};
  const auto s = make_samples(n, dt, [&](int a) {
    rate[a] += white(rng, K, dt);  // rate steps of K sqrt(dt): sigma^2 = K^2 tau / 3
    return rate[a] * dt + white(rng, N, dt);
  });
  const AllanCurve c = allan_deviation(s);
  const auto fits = fit_noise_terms(c);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    for (const AllanPoint& p : c.points) {
      if (p.tau_s < 200.0) continue;  // the white part is below 10 % there
      const double truth = std::sqrt(N * N / p.tau_s + K * K * p.tau_s / 3.0);
      EXPECT_LT(std::abs(p.adev[a] / truth - 1.0), 3.0 * p.relative_error) << a << " " << p.tau_s;
    }
    const NoiseTerms& f = fits[a];
    EXPECT_TRUE(f.rate_random_walk.significant) << a;
    // K rests on the few clusters of the long taus: its sigma is 15-25 %.
    EXPECT_NEAR(f.rate_random_walk.value, K, 3.0 * f.rate_random_walk.sigma) << a;
    EXPECT_LT(f.rate_random_walk.sigma, 0.3 * K) << a;
    EXPECT_NEAR(f.white.value, N, 3.0 * f.white.sigma) << a;
    EXPECT_FALSE(f.bias_instability.significant) << a;
    std::printf("rate random walk axis %d: K = %.3e +- %.1e rad/s/sqrt(s) (truth %.3e)\n", a,
                f.rate_random_walk.value, f.rate_random_walk.sigma, K);
  }
}

TEST(Allan, QuantizationFallsWithTau) {
  // A rate of 0.37 quanta per sample, quantized on the cumulative angle with
  // subtractive dither of one quantum (as a laser gyro's body dither does):
  // the error is then uniform, white and independent of the angle, the
  // model of IEEE 952 Annex C, so sigma = sqrt(3) Q / tau with Q = q / sqrt(12).
  // (Without dither a slow ramp leaves a sawtooth, not white noise.)
  const double dt = 0.01, q_gyro = units::arcsec(1.0), q_accel = 1e-5;
  const std::size_t n = 720000;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> dither(-0.5, 0.5);
  std::array<double, kNumNoiseAxes> truth{}, last{};
  const auto s = make_samples(n, dt, [&](int a) {
    const double q = a < 3 ? q_gyro : q_accel;
    truth[a] += 0.37 * q;
    const double d = dither(rng) * q;
    const double out = q * std::round((truth[a] + d) / q) - d;
    const double inc = out - last[a];
    last[a] = out;
    return inc;
  });
  const AllanCurve c = allan_deviation(s);
  const auto fits = fit_noise_terms(c);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    const double Q = (a < 3 ? q_gyro : q_accel) / std::sqrt(12.0);
    for (const AllanPoint& p : c.points)
      EXPECT_LT(std::abs(p.adev[a] / (std::sqrt(3.0) * Q / p.tau_s) - 1.0), 3.0 * p.relative_error) << a;
    const NoiseTerms& f = fits[a];
    EXPECT_TRUE(f.quantization.significant);
    EXPECT_NEAR(f.quantization.value, Q, 3.0 * f.quantization.sigma) << a;
    EXPECT_LT(f.quantization.sigma, 0.01 * Q) << a;  // 720 k clusters at m = 1
    EXPECT_FALSE(f.white.significant) << a;
    EXPECT_FALSE(f.bias_instability.significant) << a;
    EXPECT_FALSE(f.rate_random_walk.significant) << a;
    if (a == 0)
      std::printf("quantization: Q = %.5f arcsec +- %.5f (q / sqrt(12) = %.5f)\n",
                  units::to_arcsec(f.quantization.value), units::to_arcsec(f.quantization.sigma),
                  units::to_arcsec(Q));
  }
}

TEST(Allan, PulseOutputAtShortTauIsLeftOutOfTheFit) {
  // Laser-gyro pulses without dither: 0.2-arcsec quanta of the cumulative
  // angle under Earth rate (east, north, up at 39.7 N) and an ARW of
  // 0.0005 deg/sqrt(h) (0.005 quanta per 1-ms sample): the default
  // scenario's gyros. Below about 1 s the quantization error is a slow
  // sawtooth, not white, and the curve follows none of the four shapes; a fit
  // from 1 ms put N 28 times too large at +-8 %.
  const double dt = 1e-3, q = units::arcsec(0.2), N = units::deg_per_sqrt_h(0.0005);
  const std::size_t n = 1800000;
  const Vec3 w(0.0, 5.61e-5, 4.66e-5);
  std::mt19937_64 rng(17);
  std::array<double, 3> theta{}, last{};
  const auto s = make_samples(n, dt, [&](int a) {
    if (a >= 3) return white(rng, units::ug_per_sqrt_hz(20), dt);
    theta[a] += w[a] * dt + white(rng, N, dt);
    const double out = q * std::floor(theta[a] / q);
    const double inc = out - last[a];
    last[a] = out;
    return inc;
  });
  const auto fits = fit_noise_terms(allan_deviation(s));
  for (int a = 0; a < 3; ++a) {
    const NoiseTerms& f = fits[a];
    std::printf(
        "pulse gyro %d: fitted from %.3f s, N = %.6f deg/sqrt(h) +- %.0f %% (truth %.6f), chi2/dof %.1f\n", a,
        f.first_tau_s, units::to_deg_per_sqrt_h(f.white.value), 100.0 * f.white.sigma / f.white.value,
        units::to_deg_per_sqrt_h(N), f.chi2_per_dof);
    EXPECT_GT(f.first_tau_s, 0.1) << a;
    EXPECT_TRUE(f.quantization.significant) << a;
  }
  // North and up: N within its sigma, which is wide, resting on the few
  // clusters past the quantization (the batch mode's 10 % gate refuses it).
  for (int a = 1; a < 3; ++a) {
    EXPECT_NEAR(fits[a].white.value, N, 3.0 * fits[a].white.sigma) << a;
    EXPECT_GT(fits[a].white.sigma, 0.1 * fits[a].white.value) << a;
  }
  // East, at zero rate: the quantization error wanders with the ARW (a
  // quantum in about 45 s) and is white nowhere; the fit puts N 1.7 times
  // too large, and its misfit says so (a white curve stays below 1.5).
  EXPECT_GT(fits[0].chi2_per_dof, 3.0);
  for (int a = 3; a < kNumNoiseAxes; ++a) EXPECT_EQ(fits[a].first_tau_s, dt) << a;  // white: all of it
}

TEST(Allan, BiasInstabilityFromFlickerNoise) {
  // Flicker rate noise, S(f) = B^2 / (2 pi f), approximated over 1 s - 4096 s
  // by Gauss-Markov rates with correlation times a factor 4 apart, each of
  // variance B^2 ln(4) / pi (the sum of their spectra is that 1/f spectrum
  // to within its ripple), plus white noise crossing the plateau near 10 s.
  // Gyro axes only; the accelerometers stay white and must not show it.
  const double dt = 0.01;
  const std::size_t n = 720000;
  const double B = units::deg_per_h(0.003);
  const double N = 2.0 * B;  // rad/sqrt(s): N^2 / tau = 0.44 B^2 at tau = 9 s
  const double s2 = B * B * std::log(4.0) / units::kPi;
  const std::array<double, 7> Tc = {1, 4, 16, 64, 256, 1024, 4096};
  std::mt19937_64 rng(14);
  std::normal_distribution<double> g;
  std::array<std::array<double, 7>, 3> gm{};
  for (auto& axis : gm)
    for (double& x : axis) x = std::sqrt(s2) * g(rng);  // start stationary
  const auto s = make_samples(n, dt, [&](int a) {
    double inc = white(rng, N, dt);
    if (a >= 3) return inc;
    for (std::size_t i = 0; i < Tc.size(); ++i) {
      const double phi = std::exp(-dt / Tc[i]);
      gm[a][i] = phi * gm[a][i] + std::sqrt(s2 * (1.0 - phi * phi)) * g(rng);
      inc += gm[a][i] * dt;
    }
    return inc;
  });
  const AllanCurve c = allan_deviation(s);
  auto flicker_avar = [&](const AllanPoint& p) {
    double avar = 0.0;
    for (const double T : Tc) avar += gauss_markov_avar(s2, std::exp(-dt / T), p.m);
    return avar;
  };
  for (const AllanPoint& p : c.points) {
    // The estimator against the process's exact Allan deviation, gyro x.
    const double exact = std::sqrt(N * N / p.tau_s + flicker_avar(p));
    EXPECT_LT(std::abs(p.adev[0] / exact - 1.0), 3.0 * p.relative_error) << p.tau_s;
    // The design: flat at 0.664 B, within its ripple, from 5 s to 1000 s.
    if (p.tau_s > 5.0 && p.tau_s < 1000.0) {
      EXPECT_NEAR(std::sqrt(flicker_avar(p) / kFlat), B, 0.1 * B) << p.tau_s;
    }
  }
  const auto fits = fit_noise_terms(c);
  for (int a = 0; a < 3; ++a) {
    const NoiseTerms& f = fits[a];
    EXPECT_TRUE(f.bias_instability.significant) << a;
    // The bound (a Gauss-Markov sum is not exactly flicker noise);
    // simulated it lands within 15 %.
    EXPECT_GT(f.bias_instability.value, B / 1.5) << a;
    EXPECT_LT(f.bias_instability.value, B * 1.5) << a;
    EXPECT_NEAR(f.white.value, N, 0.02 * N) << a;
    std::printf("flicker axis %d: B = %.5f deg/h +- %.5f (truth %.5f), N = %.6f deg/sqrt(h) (truth %.6f)\n",
                a, units::to_deg_per_h(f.bias_instability.value),
                units::to_deg_per_h(f.bias_instability.sigma), units::to_deg_per_h(B),
                units::to_deg_per_sqrt_h(f.white.value), units::to_deg_per_sqrt_h(N));
  }
  for (int a = 3; a < kNumNoiseAxes; ++a) EXPECT_FALSE(fits[a].bias_instability.significant) << a;
}

TEST(Allan, FitRecoversExactCurves) {
  // Noise-free curves: every term back to rounding, each dominating a range
  // (Q up to 0.05 s, N to 10 s, B to 100 s, K beyond).
  const double N = 1e-6, Q = N * std::sqrt(0.05 / 3.0), B = N / std::sqrt(10.0 * kFlat),
               K = B * std::sqrt(3.0 * kFlat / 100.0);
  const NoiseTerms f = fit_noise_terms(exact_curve(Q, N, B, K), 0);
  EXPECT_NEAR(f.quantization.value, Q, 1e-6 * Q);
  EXPECT_NEAR(f.white.value, N, 1e-6 * N);
  EXPECT_NEAR(f.bias_instability.value, B, 1e-6 * B);
  EXPECT_NEAR(f.rate_random_walk.value, K, 1e-6 * K);
  EXPECT_TRUE(f.quantization.significant && f.white.significant && f.bias_instability.significant &&
              f.rate_random_walk.significant);
  // At 10 s, N and B give N^2 / 10 each.
  EXPECT_NEAR(model_deviation(f, 10.0),
              std::sqrt(2.0 * N * N / 10.0 + 3 * Q * Q / 100.0 + K * K * 10.0 / 3.0), 1e-6 * N);

  // A pure white curve: N is its deviation at tau = 1 s, and nothing else.
  const AllanCurve w = exact_curve(0.0, N, 0.0, 0.0);
  ASSERT_EQ(w.points[7].tau_s, 1.0);
  const NoiseTerms fw = fit_noise_terms(w, 0);
  EXPECT_NEAR(fw.white.value, w.points[7].adev[0], 1e-9 * N);
  EXPECT_EQ(fw.quantization.value, 0.0);
  EXPECT_EQ(fw.bias_instability.value, 0.0);
  EXPECT_EQ(fw.rate_random_walk.value, 0.0);

  EXPECT_EQ(fit_noise_terms(AllanCurve{}, 0).white.value, 0.0);  // no data: nothing, not NaN
}

TEST(Allan, DwellsCombineWhateverTheirOffsets) {
  // Two 300-s dwells at 1000 Hz in different attitudes (gravity on z, then
  // on y; Earth rate projected differently), a 10-s rotation between, and a
  // quiet accelerometer (1 ug/sqrt(Hz)). Against the same noise without any
  // offset or rotation, the curves agree to 1e-9: a plain double cumulative
  // sum, at 2.9 km/s after 300 s, would be off by about 1e-6 at short tau.
  const double dt = 1e-3;
  const std::size_t dwell = 300000, rotation = 10000, n = 2 * dwell + rotation;
  const double N_gyro = units::deg_per_sqrt_h(0.0005), N_accel = units::ug_per_sqrt_hz(1);
  std::mt19937_64 rng(15);
  std::vector<double> noise(n * kNumNoiseAxes);
  for (std::size_t i = 0; i < noise.size(); ++i) noise[i] = white(rng, i % 6 < 3 ? N_gyro : N_accel, dt);
  const Vec3 w_A(0.0, 5.6e-5, 4.6e-5), f_A(0.0, 0.0, 9.80), w_B(0.0, 4.6e-5, -5.6e-5), f_B(0.0, 9.80, 0.0);
  auto build = [&](bool offsets) {
    std::size_t i = 0;
    return make_samples(n, dt, [&](int a) {
      const std::size_t k = i++ / kNumNoiseAxes;
      const double x = noise[k * kNumNoiseAxes + a];
      const bool in_A = k < dwell, in_rotation = !in_A && k < dwell + rotation;
      if (!offsets) return x;
      if (in_rotation) return a == 0 ? units::deg_per_s(20.0) * dt : x + 9.8 * dt;
      return x + (a < 3 ? (in_A ? w_A : w_B)[a] : (in_A ? f_A : f_B)[a - 3]) * dt;
    });
  };
  const auto with = build(true), without = build(false);
  const double t_A = dwell * dt, t_B0 = (dwell + rotation) * dt, t_B1 = n * dt;
  const std::vector<StaticInterval> dwells = {{0.0, t_A}, {t_B0, t_B1}};
  const AllanCurve cw = allan_deviation(with, dwells), co = allan_deviation(without, dwells);
  ASSERT_EQ(cw.points.size(), co.points.size());
  ASSERT_EQ(cw.points.size(), 18u);  // up to m = 2^17 <= 300000 / 2
  for (std::size_t i = 0; i < cw.points.size(); ++i)
    for (int a = 0; a < kNumNoiseAxes; ++a)
      EXPECT_NEAR(cw.points[i].adev[a], co.points[i].adev[a], 1e-9 * co.points[i].adev[a]) << a;

  // The combination is each dwell's variance weighted by its N - 2m terms.
  const AllanCurve cA = allan_deviation(with, {dwells[0]}), cB = allan_deviation(with, {dwells[1]});
  for (std::size_t i = 0; i < cw.points.size(); ++i) {
    const AllanPoint &p = cw.points[i], &a = cA.points[i], &b = cB.points[i];
    ASSERT_DOUBLE_EQ(a.clusters, dwell - 2.0 * p.m + 1.0);
    EXPECT_DOUBLE_EQ(p.clusters, a.clusters + b.clusters);
    EXPECT_DOUBLE_EQ(p.independent_clusters, 2.0 * dwell / p.m);
    for (int ax = 0; ax < kNumNoiseAxes; ++ax) {
      const double combined =
          (a.clusters * a.adev[ax] * a.adev[ax] + b.clusters * b.adev[ax] * b.adev[ax]) / p.clusters;
      EXPECT_NEAR(p.adev[ax] * p.adev[ax], combined, 1e-12 * combined);
    }
    // And it is the white curve of the noise, as one dwell of it would be.
    EXPECT_LT(std::abs(p.adev[5] / (N_accel / std::sqrt(p.tau_s)) - 1.0), 3.0 * p.relative_error);
  }
  const auto fits = fit_noise_terms(cw);
  EXPECT_NEAR(fits[5].white.value, N_accel, 3.0 * fits[5].white.sigma);
  EXPECT_NEAR(fits[0].white.value, N_gyro, 3.0 * fits[0].white.sigma);

  // A 7.5-s dwell (7500 samples of the rotation's time, still in `without`)
  // adds terms up to m = 2048 and, shorter than 2 tau, nothing from m = 4096 on.
  const AllanCurve c3 = allan_deviation(without, {dwells[0], {t_A + 1.0, t_A + 8.5}, dwells[1]});
  for (std::size_t i = 0; i < co.points.size(); ++i) {
    const AllanPoint &p3 = c3.points[i], &p2 = co.points[i];
    if (2 * p3.m > 7500) {
      EXPECT_EQ(p3.clusters, p2.clusters) << p3.tau_s;
      EXPECT_EQ(p3.adev, p2.adev) << p3.tau_s;
    } else {
      EXPECT_GT(p3.clusters, p2.clusters) << p3.tau_s;
    }
  }
}

TEST(Allan, StaticIntervalsOfARotationPath) {
  const RotationPath path = table2_path();
  const auto d = static_intervals(path, 1800.0, 1.0);
  ASSERT_EQ(d.size(), path.steps.size() + 1);
  // 90 deg at 20 deg/s and 20 deg/s^2: 90/20 + 20/20 = 5.5 s; 180 deg: 10 s.
  EXPECT_DOUBLE_EQ(d[0].t0_s, 0.0);
  EXPECT_DOUBLE_EQ(d[0].t1_s, 179.0);
  EXPECT_DOUBLE_EQ(d[1].t0_s, 186.5);
  EXPECT_DOUBLE_EQ(d[1].t1_s, 269.0);
  EXPECT_DOUBLE_EQ(d[2].t0_s, 281.0);
  EXPECT_DOUBLE_EQ(d.back().t0_s, 1716.5);
  EXPECT_DOUBLE_EQ(d.back().t1_s, 1800.0);
  // A shorter session ends inside a dwell; overlapping rotations leave none.
  EXPECT_EQ(static_intervals(path, 200.0, 1.0).size(), 2u);
  EXPECT_DOUBLE_EQ(static_intervals(path, 200.0, 1.0).back().t1_s, 200.0);
  RotationPath busy;
  busy.steps = {{10.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}, {14.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
  const auto b = static_intervals(busy, 60.0, 0.5);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b[0].t1_s, 9.5);
  EXPECT_DOUBLE_EQ(b[1].t0_s, 20.0);
}

TEST(Allan, SimulatedTable2SessionGivesItsWhiteNoise) {
  // The simulator's Table 2 session at 100 Hz: 19 dwells in as many attitudes,
  // white noise of the scenario's grade, no quantization, constant bias.
  Scenario sc;
  sc.path = table2_path();
  sc.rate_hz = 100.0;
  sc.duration_s = 1800.0;
  sc.sensors.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.0005);
  sc.sensors.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(20);
  sc.truth.gyro_bias = Vec3::Constant(units::deg_per_h(0.03));
  sc.truth.accel_bias = Vec3::Constant(units::ug(500));
  Simulator sim(sc);
  std::vector<ImuSample> s(sim.sample_count());
  for (ImuSample& x : s) sim.next(x);
  const AllanCurve c = allan_deviation(s, static_intervals(sc.path, sc.duration_s));
  ASSERT_FALSE(c.points.empty());
  EXPECT_EQ(c.points.back().m, 8192);  // the longest dwell, 179 s, holds two clusters of 8192 samples
  const auto fits = fit_noise_terms(c);
  for (int a = 0; a < kNumNoiseAxes; ++a) {
    const double N = a < 3 ? sc.sensors.gyro_arw_rad_sqrt_s : sc.sensors.accel_vrw_m_s_sqrt_s;
    EXPECT_NEAR(fits[a].white.value, N, 3.0 * fits[a].white.sigma) << a;
    EXPECT_LT(fits[a].white.sigma, 0.01 * N) << a;
    EXPECT_FALSE(fits[a].bias_instability.significant) << a;
  }
  std::printf("Table 2 dwells: ARW %.6f deg/sqrt(h), VRW %.3f ug/sqrt(Hz)\n",
              units::to_deg_per_sqrt_h(fits[0].white.value), units::to_ug_per_sqrt_hz(fits[3].white.value));
}

TEST(Allan, SampleStoreAndVectorGiveTheSameCurve) {
  const double dt = 1e-3;
  std::mt19937_64 rng(16);
  const auto s = make_samples(100000, dt, [&](int) { return white(rng, 1e-6, dt); });  // two store chunks
  SampleStore store;
  for (const ImuSample& x : s) store.push(x);
  const StaticInterval all = whole_log_interval(store);
  EXPECT_NEAR(all.t0_s, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(all.t1_s, s.back().t_s);
  const AllanCurve a = allan_deviation(store), b = allan_deviation(s);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i].adev, b.points[i].adev);
  // Four points per octave: the octaves are among them, unchanged; repeats
  // of round(2^(j/4)) at small j are dropped; the last is 2^(62/4) <= n / 2.
  const AllanCurve d = allan_deviation(s, AllanOptions{4});
  ASSERT_EQ(d.points.size(), 58u);  // m = 1, 2, 3, 4, 5, 6, 7, 8, 10, ... 46341: 63 values of j, 5 repeats
  EXPECT_EQ(d.points.back().m, 46341);
  std::size_t octave = 0;
  for (const AllanPoint& p : d.points)
    if (octave < b.points.size() && p.m == b.points[octave].m) {
      EXPECT_EQ(p.adev, b.points[octave++].adev);
    }
  EXPECT_EQ(octave, b.points.size());
}
