#include "rinscal/simulation/simulator.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "rinscal/math/units.h"

namespace rinscal {

std::vector<GaussMarkovTerm> bias_instability_terms(BiasModel model, double instability, double tau_s) {
  if (model == BiasModel::GaussMarkov) return {{instability, tau_s}};
  // Lorentzians of equal variance s^2, evenly spaced in ln T with ratio r,
  // approximate 1/f between their corners (Keshner, "1/f noise", Proc. IEEE
  // 70(3), 1982): with 1 / ln r of them per unit of ln T, the two-sided PSDs
  // 2 s^2 T / (1 + (2 pi f T)^2) sum to s^2 / (2 f ln r). IEEE Std 952-1997
  // Annex C gives bias instability the rate PSD B^2 / (2 pi f), so
  // s^2 = B^2 ln r / pi. Three processes over a span of 90 keep the Allan
  // deviation within 2 % below 0.664 B at its peak near 0.6 tau_s and within
  // 20 % of it from about tau_s / 30 to 10 tau_s (test_simulator.cpp).
  constexpr double kSpan = 90.0;  // T from tau_s / 30 to 3 tau_s
  const double ratio = std::pow(kSpan, 1.0 / (kFlickerTerms - 1));
  const double sigma = instability * std::sqrt(std::log(ratio) / units::kPi);
  std::vector<GaussMarkovTerm> terms;
  for (int k = 0; k < kFlickerTerms; ++k) terms.push_back({sigma, tau_s / 30.0 * std::pow(ratio, k)});
  return terms;
}

Simulator::Drift::Drift(BiasModel model, double instability, double tau_s, double rrw, double dt,
                        std::uint64_t bias_seed, std::uint64_t rrw_seed)
    : walk_step_(rrw * std::sqrt(dt)), bias_(bias_seed), rrw_(rrw_seed) {
  if (instability <= 0.0) return;
  // The exact discretisation of dx/dt = -x / T + w over dt, which keeps the
  // stationary 1-sigma at every step.
  for (const GaussMarkovTerm& t : bias_instability_terms(model, instability, tau_s)) {
    const double phi = std::exp(-dt / t.tau_s);
    processes_.push_back({phi, t.sigma * std::sqrt(1.0 - phi * phi)});
  }
}

Vec3 Simulator::Drift::next() {
  for (Process& p : processes_) p.x = p.phi * p.x + p.drive * bias_.draw3();
  if (walk_step_ > 0.0) walk_ += walk_step_ * rrw_.draw3();
  Vec3 sum = walk_;
  for (const Process& p : processes_) sum += p.x;
  return sum;
}

Simulator::Simulator(Scenario scenario)
    : sc_(std::move(scenario)),
      gimbal_(sc_.path),
      gyro_white_(sc_.seeds.gyro_white),
      accel_white_(sc_.seeds.accel_white),
      gyro_drift_(sc_.sensors.gyro_bias_model, sc_.sensors.gyro_bias_instability_rad_s,
                  sc_.sensors.gyro_bias_tau_s, sc_.sensors.gyro_rrw_rad_s_sqrt_s, 1.0 / sc_.rate_hz,
                  sc_.seeds.gyro_bias, sc_.seeds.gyro_rrw),
      accel_drift_(sc_.sensors.accel_bias_model, sc_.sensors.accel_bias_instability_m_s2,
                   sc_.sensors.accel_bias_tau_s, sc_.sensors.accel_rrw_m_s2_sqrt_s, 1.0 / sc_.rate_hz,
                   sc_.seeds.accel_bias, sc_.seeds.accel_rrw) {
  const Mat3 C_e_n0 = dcm_e_n(sc_.site.latitude_rad, sc_.site.longitude_rad);
  C_n0_e_ = C_e_n0.transpose();
  base_ = BaseVibrationPath(sc_.base_vibration, sc_.seeds.base_vibration);
  C_e_b_ = C_e_n0 * sc_.C_n_b();
  r_e_centre_ = ecef_from_site(sc_.site);
  count_ = static_cast<std::size_t>(std::llround(sc_.duration_s * sc_.rate_hz));
  thermal_ = !sc_.thermal.is_zero();
  if (thermal_) {
    const ThermalCoefficients& k = sc_.thermal;
    if (!sc_.temperature.known()) throw std::invalid_argument("a thermal truth needs a temperature profile");
    if (!k.per_c.outer_lever_arm.isZero(0.0) || !k.per_c2.outer_lever_arm.isZero(0.0) ||
        k.per_c.accel_delay_s != 0.0 || k.per_c2.accel_delay_s != 0.0)
      throw std::invalid_argument(
          "the thermal truth cannot move the outer lever arm or the accelerometer delay");
  }
  update_breakpoints();
}

void Simulator::update_breakpoints() {
  breakpoints_ = gimbal_.breakpoints();
  if (!thermal_) return;
  const std::vector<double> corners = sc_.temperature.corners();
  std::vector<double> merged;
  std::merge(breakpoints_.begin(), breakpoints_.end(), corners.begin(), corners.end(),
             std::back_inserter(merged));
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  breakpoints_ = std::move(merged);
}

TruthState Simulator::truth_at(double t) const {
  TruthState s;
  s.gimbal = gimbal_motion(gimbal_, sc_.gimbal_errors, t);
  const Vec3& w = s.gimbal.w_I_bI;
  const Vec3& dw = s.gimbal.dw_I_bI;
  const Vec3& l = sc_.truth.outer_lever_arm;
  const Mat3 C_e_I = C_e_b_ * s.gimbal.C_b_I;
  const Vec3 w_e_ie(0.0, 0.0, wgs84::kOmegaIe);
  s.w_I_iI = C_e_I.transpose() * w_e_ie + w;
  // IMU centre r = r_centre + C_e_I l; the base is fixed in e, so
  // dr/dt = C_e_I (w x l), d2r/dt2 = C_e_I (w x (w x l) + dw x l), plus
  // the centre's own vibration about the site.
  Vec3 r_e = r_e_centre_ + C_e_I * l;
  Vec3 v_e = C_e_I * w.cross(l);
  Vec3 a_e = C_e_I * (w.cross(w.cross(l)) + dw.cross(l));
  if (!base_.still()) {
    const BaseMotion m = base_.at(t);
    r_e += C_n0_e_.transpose() * m.offset;
    v_e += C_n0_e_.transpose() * m.velocity;
    a_e += C_n0_e_.transpose() * m.acceleration;
  }
  // The IMU moves by centimetres: its geodetic position to first order in
  // the offset is exact to (0.1 m)^2 / R = 2e-9 m.
  const Vec3 d_n = C_n0_e_ * (r_e - r_e_centre_);
  const double L0 = sc_.site.latitude_rad, h0 = sc_.site.height_m;
  s.position.latitude_rad = L0 + d_n.y() / (meridian_radius(L0) + h0);
  s.position.longitude_rad =
      sc_.site.longitude_rad + d_n.x() / ((prime_vertical_radius(L0) + h0) * std::cos(L0));
  s.position.height_m = h0 + d_n.z();
  const Mat3 C_e_n = dcm_e_n(s.position.latitude_rad, s.position.longitude_rad);
  // f = a_rel + 2 w_ie x v_rel - g, with g (gravitation + centrifugal) normal gravity.
  const Vec3 f_e =
      a_e + 2.0 * w_e_ie.cross(v_e) - C_e_n * gravity_n(s.position.latitude_rad, s.position.height_m);
  s.f_I = C_e_I.transpose() * f_e;
  s.v_n = C_e_n.transpose() * v_e;
  s.C_n_I = C_e_n.transpose() * C_e_I;
  return s;
}

template <typename AtNode>
void Simulator::quadrature(double t0, double t1, AtNode&& at_node) const {
  const auto& bp = breakpoints_;
  auto it = std::upper_bound(bp.begin(), bp.end(), t0);
  double a = t0;
  // Two Gauss-Legendre nodes per smooth piece integrate cubics exactly; over
  // 1 ms at 20 deg/s the remainder is below 1e-17 relative.
  static const double kNode = 0.5 / std::sqrt(3.0);
  while (a < t1) {
    const double b = (it != bp.end() && *it < t1) ? *it++ : t1;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (double x : {mid - 2.0 * kNode * half, mid + 2.0 * kNode * half}) at_node(half, x, truth_at(x));
    a = b;
  }
}

void Simulator::integrate(double t0, double t1, Vec3& dtheta, Vec3& dv) const {
  dtheta.setZero();
  dv.setZero();
  // The parameters at a node: within a sample they vary only through T(t).
  ImuErrors at_temperature;
  const auto errors_at = [&](double t) -> const ImuErrors& {
    if (!thermal_) return sc_.truth;
    at_temperature = sc_.thermal.at(sc_.truth, sc_.temperature.temperature_c(t));
    return at_temperature;
  };
  const auto rate = [&](double weight, const ImuErrors& e, const TruthState& s) {
    dtheta += weight * measured_rate(e, s.w_I_iI);
  };
  const auto force = [&](double weight, const ImuErrors& e, const TruthState& s) {
    dv += weight * measured_force(e, s.f_I, s.w_I_iI);
  };
  const double delay = sc_.timing.accel_delay_s;
  if (delay == 0.0) {  // the accelerometers in step with the gyros: one set of nodes serves both
    quadrature(t0, t1, [&](double weight, double t, const TruthState& s) {
      const ImuErrors& e = errors_at(t);
      rate(weight, e, s);
      force(weight, e, s);
    });
  } else {
    quadrature(t0, t1, [&](double weight, double t, const TruthState& s) { rate(weight, errors_at(t), s); });
    quadrature(t0 - delay, t1 - delay,
               [&](double weight, double t, const TruthState& s) { force(weight, errors_at(t), s); });
  }
  // The dT/dt term integrates exactly: k (T(t1) - T(t0)).
  if (thermal_) dtheta += sc_.thermal.gyro_bias_per_c_per_s * sc_.temperature.change_c(t0, t1);
}

bool Simulator::append_step(const RotationStep& step) {
  if (step.start_s < time_s()) return false;
  if (!sc_.path.steps.empty() && step.start_s < sc_.path.steps.back().start_s) return false;
  sc_.path.steps.push_back(step);
  gimbal_ = GimbalTrajectory(sc_.path);
  update_breakpoints();
  return true;
}

bool Simulator::next(ImuSample& out) {
  if (index_ >= count_) return false;
  const double dt = 1.0 / sc_.rate_hz;
  const double t0 = static_cast<double>(index_) * dt;
  ++index_;
  const double t1 = static_cast<double>(index_) * dt;
  Vec3 dtheta, dv;
  integrate(t0, t1, dtheta, dv);

  const SensorGrade& g = sc_.sensors;
  dtheta += gyro_drift_.next() * dt;
  dv += accel_drift_.next() * dt;
  dtheta += sc_.gyro_warm_up.integral(t0, t1);
  dv += sc_.accel_warm_up.integral(t0, t1);
  if (g.gyro_arw_rad_sqrt_s > 0.0) dtheta += g.gyro_arw_rad_sqrt_s * std::sqrt(dt) * gyro_white_.draw3();
  if (g.accel_vrw_m_s_sqrt_s > 0.0) dv += g.accel_vrw_m_s_sqrt_s * std::sqrt(dt) * accel_white_.draw3();

  // Pulse output: whole quanta leave the sensor, the remainder carries over.
  auto quantise = [](Vec3& x, Vec3& residual, double q) {
    if (q <= 0.0) return;
    const Vec3 total = x + residual;
    x = (total / q).array().floor().matrix() * q;
    residual = total - x;
  };
  quantise(dtheta, gyro_residual_, g.gyro_quantum_rad);
  quantise(dv, accel_residual_, g.accel_quantum_m_s);

  const EncoderAngles logged = encoder_angles(gimbal_, sc_.gimbal_errors, t1);
  out.t_s = t1;
  out.dtheta_rad = dtheta;
  out.dv_m_s = dv;
  out.outer_rad = logged.outer_rad;
  out.inner_rad = logged.inner_rad;
  // The temperature at the sample's time stamp, the end of its interval, as
  // a unit reads its sensor when it latches the increments.
  if (sc_.temperature.known()) out.temperature_c = sc_.temperature.temperature_c(t1);
  return true;
}

}  // namespace rinscal
