#include "rinscal/nav/strapdown.h"

#include <cmath>

namespace rinscal {

Strapdown::Strapdown(const NavState& initial, TimeDirection direction)
    : nav_(initial), direction_(direction), anchor_(initial.position.latitude_rad) {}

void Strapdown::set_direction(TimeDirection d) {
  if (d == direction_) return;
  direction_ = d;
  nav_.v_n = -nav_.v_n;
  has_previous_ = false;
}

void Strapdown::add_sample(const Vec3& dtheta, const Vec3& dv, double dt) {
  // Savage's recursions: alpha and nu are the interval's increments so far;
  // the previous sample (also from the last interval) enters with 1/6.
  Vec3 a = alpha_, n = nu_;
  if (has_previous_) {
    a += prev_dtheta_ / 6.0;
    n += prev_dv_ / 6.0;
  }
  beta_ += 0.5 * a.cross(dtheta);
  gamma_ += 0.5 * (a.cross(dv) + n.cross(dtheta));
  alpha_ += dtheta;
  nu_ += dv;
  interval_s_ += dt;
  prev_dtheta_ = dtheta;
  prev_dv_ = dv;
  has_previous_ = true;
}

Vec3 Strapdown::velocity_update(const Vec3& dv_I, double dt, const Vec3& w_n_ie, const Vec3& w_n_en,
                                const Vec3& g_n) const {
  // The n frame turns by zeta = w_n_in dt over the interval: use its midpoint.
  const Vec3 zeta = (w_n_ie + w_n_en) * dt;
  const Vec3 dv_n = nav_.C_n_I() * dv_I - 0.5 * zeta.cross(nav_.C_n_I() * dv_I);
  return nav_.v_n + dv_n + (g_n - (2.0 * w_n_ie + w_n_en).cross(nav_.v_n)) * dt;
}

void Strapdown::position_update(const Vec3& v_old, double dt, double meridian_radius_m) {
  const Vec3 v_mid = 0.5 * (v_old + nav_.v_n);
  Site& p = nav_.position;
  const double h_mid = p.height_m + 0.5 * v_mid.z() * dt;
  const double rm = meridian_radius_m + h_mid;
  const Latitude mid(p.latitude_rad + 0.5 * v_mid.y() / rm * dt, anchor_);
  const double rn = mid.prime_vertical_radius() + h_mid;
  p.latitude_rad += v_mid.y() / rm * dt;
  p.longitude_rad += v_mid.x() / (rn * mid.cos) * dt;
  p.height_m += v_mid.z() * dt;
}

void Strapdown::attitude_update(const Vec3& phi, const Vec3& w_n_in, double dt) {
  nav_.q_n_I = (quat_from_rotvec(-w_n_in * dt) * nav_.q_n_I * quat_from_rotvec(phi)).normalized();
}

void Strapdown::complete_update() {
  const double dt = interval_s_;
  if (dt <= 0.0) return;
  if (!anchor_.near(nav_.position.latitude_rad)) anchor_ = Latitude(nav_.position.latitude_rad);
  const Latitude L(nav_.position.latitude_rad, anchor_);
  const double h = nav_.position.height_m;
  const Vec3 w_n_ie = earth_rate_sign() * L.earth_rate_n();
  const Vec3 w_n_en = L.transport_rate_n(nav_.v_n, h);
  const Vec3 v_old = nav_.v_n;
  // Specific force increment with the sculling and rotation terms, the
  // latter to second order: over a 10 ms update at 20 deg/s (Table 2), dropping the
  // alpha x (alpha x nu) / 6 of Savage's (1 - sin a / a) / a^2 term biases
  // the velocity by w^2 f T^3 / 6 = 2e-7 m/s per update, millimetres per
  // second over a path.
  const Vec3 rotation = 0.5 * alpha_.cross(nu_) + alpha_.cross(alpha_.cross(nu_)) / 6.0;
  nav_.v_n =
      velocity_update(nu_ + rotation + gamma_, dt, w_n_ie, w_n_en, Vec3(0.0, 0.0, -L.normal_gravity(h)));
  position_update(v_old, dt, L.meridian_radius());
  attitude_update(alpha_ + beta_, w_n_ie + w_n_en, dt);
  alpha_.setZero();
  beta_.setZero();
  nu_.setZero();
  gamma_.setZero();
  interval_s_ = 0.0;
}

}  // namespace rinscal
