#include "rinscal/simulator.h"

#include <algorithm>
#include <cmath>

namespace rinscal {

Simulator::Simulator(Scenario scenario)
    : sc_(std::move(scenario)),
      gimbal_(sc_.path),
      gyro_white_(sc_.seeds.gyro_white),
      accel_white_(sc_.seeds.accel_white),
      gyro_bias_(sc_.seeds.gyro_bias),
      accel_bias_(sc_.seeds.accel_bias) {
  const Mat3 C_e_n0 = dcm_e_n(sc_.site.latitude_rad, sc_.site.longitude_rad);
  C_n0_e_ = C_e_n0.transpose();
  C_e_b_ = C_e_n0 * sc_.C_n_b();
  r_e_centre_ = ecef_from_site(sc_.site);
  count_ = static_cast<std::size_t>(std::llround(sc_.duration_s * sc_.rate_hz));
}

TruthState Simulator::truth_at(double t) const {
  TruthState s;
  s.gimbal = gimbal_.at(t);
  const Vec3& w = s.gimbal.w_I_bI;
  const Vec3& dw = s.gimbal.dw_I_bI;
  const Vec3& l = sc_.truth.outer_lever_arm;
  const Mat3 C_e_I = C_e_b_ * s.gimbal.C_b_I;
  const Vec3 w_e_ie(0.0, 0.0, wgs84::kOmegaIe);
  s.w_I_iI = C_e_I.transpose() * w_e_ie + w;
  // IMU centre r = r_centre + C_e_I l; the base is fixed in e, so
  // dr/dt = C_e_I (w x l), d2r/dt2 = C_e_I (w x (w x l) + dw x l).
  const Vec3 r_e = r_e_centre_ + C_e_I * l;
  const Vec3 v_e = C_e_I * w.cross(l);
  const Vec3 a_e = C_e_I * (w.cross(w.cross(l)) + dw.cross(l));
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

void Simulator::integrate(double t0, double t1, Vec3& dtheta, Vec3& dv) const {
  dtheta.setZero();
  dv.setZero();
  const auto& bp = gimbal_.breakpoints();
  auto it = std::upper_bound(bp.begin(), bp.end(), t0);
  double a = t0;
  // Two Gauss-Legendre nodes per smooth piece integrate cubics exactly; over
  // 1 ms at 20 deg/s the remainder is below 1e-17 relative.
  static const double kNode = 0.5 / std::sqrt(3.0);
  while (a < t1) {
    const double b = (it != bp.end() && *it < t1) ? *it++ : t1;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    for (double x : {mid - 2.0 * kNode * half, mid + 2.0 * kNode * half}) {
      const TruthState s = truth_at(x);
      dtheta += half * measured_rate(sc_.truth, s.w_I_iI);
      dv += half * measured_force(sc_.truth, s.f_I, s.w_I_iI);
    }
    a = b;
  }
}

bool Simulator::append_step(const RotationStep& step) {
  if (step.start_s < time_s()) return false;
  if (!sc_.path.steps.empty() && step.start_s < sc_.path.steps.back().start_s) return false;
  sc_.path.steps.push_back(step);
  gimbal_ = GimbalTrajectory(sc_.path);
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
  if (g.gyro_bias_instability_rad_s > 0.0) {
    const double phi = std::exp(-dt / g.gyro_bias_tau_s);
    gyro_drift_ =
        phi * gyro_drift_ + g.gyro_bias_instability_rad_s * std::sqrt(1.0 - phi * phi) * gyro_bias_.draw3();
  }
  if (g.accel_bias_instability_m_s2 > 0.0) {
    const double phi = std::exp(-dt / g.accel_bias_tau_s);
    accel_drift_ =
        phi * accel_drift_ + g.accel_bias_instability_m_s2 * std::sqrt(1.0 - phi * phi) * accel_bias_.draw3();
  }
  dtheta += gyro_drift_ * dt;
  dv += accel_drift_ * dt;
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

  const GimbalMotion m = gimbal_.at(t1);
  out.t_s = t1;
  out.dtheta_rad = dtheta;
  out.dv_m_s = dv;
  out.outer_rad = m.outer.angle_rad;
  out.inner_rad = m.inner.angle_rad;
  return true;
}

}  // namespace rinscal
