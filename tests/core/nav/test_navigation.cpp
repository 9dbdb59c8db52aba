#include <gtest/gtest.h>

#include <cmath>

#include "rinscal/math/units.h"
#include "rinscal/nav/alignment.h"
#include "rinscal/nav/strapdown.h"
#include "rinscal/simulation/simulator.h"

using namespace rinscal;

namespace {

Scenario clean_scenario() {
  Scenario sc;
  sc.site = {units::deg(39.7), units::deg(116.3), 50.0};
  sc.path = table2_path();
  sc.rate_hz = 1000.0;
  sc.duration_s = 1800.0;
  sc.truth.outer_lever_arm = Vec3(0.032, -0.051, 0.075);
  return sc;
}

NavState nav_from_truth(const TruthState& t) {
  NavState n;
  n.q_n_I = Quat(t.C_n_I);
  n.v_n = t.v_n;
  n.position = t.position;
  return n;
}

struct NavErrors {
  double max_v = 0, max_pos = 0, max_att = 0;
};

Vec3 position_error_m(const Site& a, const Site& b) {
  const double rm = meridian_radius(b.latitude_rad) + b.height_m;
  const double rn = prime_vertical_radius(b.latitude_rad) + b.height_m;
  return Vec3((a.longitude_rad - b.longitude_rad) * rn * std::cos(b.latitude_rad),
              (a.latitude_rad - b.latitude_rad) * rm, a.height_m - b.height_m);
}

}  // namespace

// An error-free Table 2 session at 1000 Hz navigated from the truth with
// `per_update` samples per navigation update (1: the classic two-sample
// algorithm; 10: the filter's two-speed use, one update per 10 ms step).
NavErrors navigate_clean_session(int per_update) {
  Simulator sim(clean_scenario());
  Strapdown ins(nav_from_truth(sim.truth_at(0.0)), TimeDirection::Forward);
  ImuSample s;
  NavErrors e;
  double prev_t = 0.0;
  for (long k = 1; sim.next(s); ++k) {
    ins.add_sample(s.dtheta_rad, s.dv_m_s, s.t_s - prev_t);
    prev_t = s.t_s;
    if (k % per_update == 0) ins.complete_update();
    if (k % 1000 == 0) {
      const TruthState t = sim.truth_at(s.t_s);
      e.max_v = std::max(e.max_v, (ins.state().v_n - t.v_n).norm());
      e.max_pos = std::max(e.max_pos, position_error_m(ins.state().position, t.position).norm());
      e.max_att = std::max(e.max_att, rotvec_from_dcm(ins.state().C_n_I() * t.C_n_I.transpose()).norm());
    }
  }
  std::printf("%d sample(s) per update: max velocity error %.3g m/s, position %.3g m, attitude %.3g arcsec\n",
              per_update, e.max_v, e.max_pos, units::to_arcsec(e.max_att));
  return e;
}

TEST(Navigation, ErrorFreeTable2SessionStaysOnTruth) {
  // What is left is the algorithms' truncation (third order in the 10 ms
  // rotation) and the simulator's own: 4e-7 m/s, 1.5e-5 m and 2e-5 arcsec
  // measured at most. Without the second-order rotation term of the velocity
  // update it was 7e-5 m/s per sample and 7e-3 m/s with 10 samples per update,
  // which these bounds catch.
  for (int per_update : {1, 10}) {
    const NavErrors e = navigate_clean_session(per_update);
    EXPECT_LT(e.max_v, 1e-5);
    EXPECT_LT(e.max_pos, 1e-3);
    EXPECT_LT(units::to_arcsec(e.max_att), 1e-3);
  }
}

TEST(Navigation, ReverseFromTheFinalStateRecoversTheStart) {
  Scenario sc = clean_scenario();
  sc.duration_s = 900.0;  // covers outer and inner rotations
  Simulator sim(sc);
  std::vector<ImuSample> samples(sim.sample_count());
  for (auto& s : samples) sim.next(s);
  const TruthState start = sim.truth_at(0.0);
  Strapdown ins(nav_from_truth(start), TimeDirection::Forward);
  double prev_t = 0.0;
  for (const auto& s : samples) {
    ins.update(s.dtheta_rad, s.dv_m_s, s.t_s - prev_t);
    prev_t = s.t_s;
  }
  ins.set_direction(TimeDirection::Reverse);
  for (std::size_t k = samples.size(); k-- > 0;) {
    const double t_prev = k == 0 ? 0.0 : samples[k - 1].t_s;
    ins.update(-samples[k].dtheta_rad, samples[k].dv_m_s, samples[k].t_s - t_prev);
  }
  ins.set_direction(TimeDirection::Forward);
  const double att = rotvec_from_dcm(ins.state().C_n_I() * start.C_n_I.transpose()).norm();
  const double dv = (ins.state().v_n - start.v_n).norm();
  const double dp = position_error_m(ins.state().position, start.position).norm();
  std::printf(
      "after 900 s forward + 900 s reverse: attitude %.3g arcsec, velocity %.3g m/s, position %.3g m\n",
      units::to_arcsec(att), dv, dp);
  // The reverse pass retraces the forward one step by step; what separates
  // them is the O(dt^2) asymmetry of the rates taken at the interval start
  // (reached: a few 1e-6 arcsec, 1e-7 m/s, 1e-6 m).
  EXPECT_LT(units::to_arcsec(att), 1e-4);
  EXPECT_LT(dv, 1e-6);
  EXPECT_LT(dp, 1e-4);
}

TEST(Navigation, EastGyroBiasGivesTheSchulerNorthVelocityError) {
  // Static ENU base, one gyro bias on x (east). Closed form without
  // Earth-rate coupling: dv_N(t) = -R eps (1 - cos(w_s t)), w_s = sqrt(g/R).
  // Neglected Earth-rate (Foucault) terms are of order (Omega t)^2 ~ 2 % at 1800 s;
  // the test allows 5 % of the peak.
  Scenario sc = clean_scenario();
  sc.path.steps.clear();
  sc.rate_hz = 100.0;
  sc.truth.outer_lever_arm.setZero();
  const double eps = units::deg_per_h(0.01);
  sc.truth.gyro_bias = Vec3(eps, 0, 0);
  Simulator sim(sc);
  NavState init = nav_from_truth(sim.truth_at(0.0));
  Strapdown ins(init, TimeDirection::Forward);
  const double L = sc.site.latitude_rad;
  const double R = std::sqrt(meridian_radius(L) * prime_vertical_radius(L)) + sc.site.height_m;
  const double ws = std::sqrt(normal_gravity(L, sc.site.height_m) / R);
  ImuSample s;
  double prev_t = 0.0, worst = 0.0;
  const double peak = 2.0 * R * eps;
  while (sim.next(s)) {
    ins.update(s.dtheta_rad, s.dv_m_s, s.t_s - prev_t);
    prev_t = s.t_s;
    const double expected = -R * eps * (1.0 - std::cos(ws * s.t_s));
    worst = std::max(worst, std::abs(ins.state().v_n.y() - expected));
  }
  std::printf("Schuler: largest deviation from closed form %.3g m/s of peak %.3g m/s (%.2f %%)\n", worst,
              peak, 100.0 * worst / peak);
  EXPECT_LT(worst, 0.05 * peak);
}

TEST(Alignment, HeadingErrorIsTheEastGyroBiasOverTheHorizontalEarthRate) {
  // Paper-grade sensors, gyro biases of Table 4 size, 180 s static dwell.
  Scenario sc = clean_scenario();
  sc.duration_s = 180.0;
  sc.truth.outer_lever_arm.setZero();
  sc.truth.gyro_bias = Vec3(units::deg_per_h(0.04), units::deg_per_h(0.017), units::deg_per_h(0.02));
  sc.sensors.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.0005);
  sc.sensors.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(20);
  Simulator sim(sc);
  std::vector<ImuSample> samples(sim.sample_count());
  for (auto& s : samples) sim.next(s);
  const double L = sc.site.latitude_rad;
  const CoarseAlignment a =
      coarse_align(samples, 0, samples.size(), L, units::deg_per_h(0.04), units::ug(800),
                   sc.sensors.gyro_arw_rad_sqrt_s, sc.sensors.accel_vrw_m_s_sqrt_s);
  const Vec3 hpr_est = hpr_from_dcm_n_b(a.C_n_I);
  double heading_error = hpr_est.x() > units::kPi ? hpr_est.x() - 2 * units::kPi : hpr_est.x();
  // The east gyro bias tilts the sensed Earth rate east by b_E / (Omega cos L):
  // the y axis is taken for north while it points that much west of it.
  const double expected = -sc.truth.gyro_bias.x() / (wgs84::kOmegaIe * std::cos(L));
  // Tolerance: 3 sigma of the ARW's mean over 180 s, converted the same way.
  const double noise =
      3.0 * sc.sensors.gyro_arw_rad_sqrt_s / std::sqrt(180.0) / (wgs84::kOmegaIe * std::cos(L));
  std::printf("heading error %.1f arcsec, expected %.1f +- %.1f arcsec\n", units::to_arcsec(heading_error),
              units::to_arcsec(expected), units::to_arcsec(noise));
  EXPECT_NEAR(heading_error, expected, noise);
  EXPECT_GT(a.heading_sigma_rad, std::abs(expected) * 0.9);
  // Level: no accelerometer error, so only the VRW mean (~1e-6 rad).
  EXPECT_LT(std::abs(hpr_est.y()), 1e-5);
  EXPECT_LT(std::abs(hpr_est.z()), 1e-5);
}
