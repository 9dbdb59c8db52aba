#include <gtest/gtest.h>

#include <cmath>

#include "rinscal/simulator.h"
#include "rinscal/units.h"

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

}  // namespace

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
