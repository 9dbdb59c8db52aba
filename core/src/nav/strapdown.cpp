#include "rinscal/nav/strapdown.h"

#include <cmath>

namespace rinscal {

Strapdown::Strapdown(const NavState& initial, TimeDirection direction)
    : nav_(initial), direction_(direction) {}

void Strapdown::set_direction(TimeDirection d) {
  if (d == direction_) return;
  direction_ = d;
  nav_.v_n = -nav_.v_n;
  has_previous_ = false;
}

Vec3 Strapdown::velocity_update(const Vec3& dtheta, const Vec3& dv, double dt, const Vec3& w_n_ie,
                                const Vec3& w_n_en) const {
  // Rotation (dtheta x dv / 2) and two-sample sculling compensation.
  Vec3 dv_I = dv + 0.5 * dtheta.cross(dv);
  if (has_previous_) dv_I += (prev_dtheta_.cross(dv) + prev_dv_.cross(dtheta)) / 12.0;
  // The n frame turns by zeta = w_n_in dt over the interval: use its midpoint.
  const Vec3 zeta = (w_n_ie + w_n_en) * dt;
  const Vec3 dv_n = nav_.C_n_I() * dv_I - 0.5 * zeta.cross(nav_.C_n_I() * dv_I);
  const Vec3 g_n = gravity_n(nav_.position.latitude_rad, nav_.position.height_m);
  return nav_.v_n + dv_n + (g_n - (2.0 * w_n_ie + w_n_en).cross(nav_.v_n)) * dt;
}

void Strapdown::position_update(const Vec3& v_old, double dt) {
  const Vec3 v_mid = 0.5 * (v_old + nav_.v_n);
  Site& p = nav_.position;
  const double h_mid = p.height_m + 0.5 * v_mid.z() * dt;
  const double rm = meridian_radius(p.latitude_rad) + h_mid;
  const double L_mid = p.latitude_rad + 0.5 * v_mid.y() / rm * dt;
  const double rn = prime_vertical_radius(L_mid) + h_mid;
  p.latitude_rad += v_mid.y() / rm * dt;
  p.longitude_rad += v_mid.x() / (rn * std::cos(L_mid)) * dt;
  p.height_m += v_mid.z() * dt;
}

void Strapdown::attitude_update(const Vec3& dtheta, const Vec3& w_n_in, double dt) {
  Vec3 phi = dtheta;
  if (has_previous_) phi += prev_dtheta_.cross(dtheta) / 12.0;  // two-sample coning
  nav_.q_n_I = (quat_from_rotvec(-w_n_in * dt) * nav_.q_n_I * quat_from_rotvec(phi)).normalized();
}

void Strapdown::update(const Vec3& dtheta, const Vec3& dv, double dt) {
  const double L = nav_.position.latitude_rad, h = nav_.position.height_m;
  const Vec3 w_n_ie = earth_rate_sign() * earth_rate_n(L);
  const Vec3 w_n_en = transport_rate_n(nav_.v_n, L, h);
  const Vec3 v_old = nav_.v_n;
  nav_.v_n = velocity_update(dtheta, dv, dt, w_n_ie, w_n_en);
  f_n_ = (nav_.v_n - v_old) / dt - gravity_n(L, h) + (2.0 * w_n_ie + w_n_en).cross(v_old);
  position_update(v_old, dt);
  attitude_update(dtheta, w_n_ie + w_n_en, dt);
  prev_dtheta_ = dtheta;
  prev_dv_ = dv;
  has_previous_ = true;
}

}  // namespace rinscal
