#pragma once
// Strapdown mechanisation in ENU from angle and velocity increments, forward
// or reverse in time (DESIGN.md §5; paper Eq. 18-19).

#include "rinscal/math/rotation.h"
#include "rinscal/nav/earth.h"

namespace rinscal {

struct NavState {
  Quat q_n_I = Quat::Identity();  // attitude, I to n
  Vec3 v_n = Vec3::Zero();        // ground velocity, ENU (m/s)
  Site position;
  Mat3 C_n_I() const { return q_n_I.toRotationMatrix(); }
};

enum class TimeDirection { Forward, Reverse };

// One function per equation block, in the order update() calls them:
// velocity (specific force with rotation and sculling terms, Coriolis,
// gravity), position (trapezoidal velocity), attitude (two-sample coning,
// navigation-frame rotation). Titterton & Weston §11.2-11.3 / Savage Vol. 1
// Ch. 7, in a two-sample form.
//
// Reverse time: the caller feeds the samples in reverse order with the gyro
// increments negated; the mechanisation negates the Earth rate itself, and
// set_direction() negates the velocity (paper Eq. 18-19). Accelerometer
// increments keep their sign.
class Strapdown {
 public:
  Strapdown() = default;
  Strapdown(const NavState& initial, TimeDirection direction);

  void update(const Vec3& dtheta_rad, const Vec3& dv_m_s, double dt_s);

  // Switches the time direction: negates v_n and forgets the previous
  // increments (they belong to the other direction).
  void set_direction(TimeDirection d);
  TimeDirection direction() const { return direction_; }
  // Starts the coning/sculling history afresh, e.g. after a gap in the data.
  void restart_history() { has_previous_ = false; }

  const NavState& state() const { return nav_; }
  NavState& state() { return nav_; }
  // Specific force in n over the last update (m/s^2), for the filter.
  const Vec3& specific_force_n() const { return f_n_; }

 private:
  NavState nav_;
  TimeDirection direction_ = TimeDirection::Forward;
  bool has_previous_ = false;
  Vec3 prev_dtheta_ = Vec3::Zero(), prev_dv_ = Vec3::Zero();
  Vec3 f_n_ = Vec3::Zero();

  double earth_rate_sign() const { return direction_ == TimeDirection::Forward ? 1.0 : -1.0; }
  Vec3 velocity_update(const Vec3& dtheta, const Vec3& dv, double dt, const Vec3& w_n_ie,
                       const Vec3& w_n_en) const;
  void position_update(const Vec3& v_old, double dt);
  void attitude_update(const Vec3& dtheta, const Vec3& w_n_in, double dt);
};

}  // namespace rinscal
