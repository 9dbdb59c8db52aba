#pragma once
// Strapdown mechanisation in ENU from angle and velocity increments, forward
// or reverse in time (docs/design.md §5.4; paper Eq. 18-19).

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

// A two-speed mechanisation (Savage, Strapdown Analytics, Ch. 7): each
// sample adds its increments to the body-frame rotation vector and specific
// force increment of the update interval, with the coning, sculling and
// rotation terms of consecutive samples; complete_update() then moves the
// navigation by the interval's totals: velocity (with Coriolis and gravity),
// position (trapezoidal velocity), attitude (with the navigation frame's own
// rotation). One sample per interval is the classic two-sample algorithm
// (Titterton & Weston Sections 11.2-11.3); several give the same result up to
// the algorithms' third-order terms at a fraction of the cost, since the
// Earth model and the quaternion update run once per interval.
//
// Reverse time: the caller feeds the samples in reverse order with the gyro
// increments negated; the mechanisation negates the Earth rate itself, and
// set_direction() negates the velocity (paper Eq. 18-19). Accelerometer
// increments keep their sign.
class Strapdown {
 public:
  Strapdown() = default;
  Strapdown(const NavState& initial, TimeDirection direction);

  // One sample as its own update interval.
  void update(const Vec3& dtheta_rad, const Vec3& dv_m_s, double dt_s) {
    add_sample(dtheta_rad, dv_m_s, dt_s);
    complete_update();
  }
  void add_sample(const Vec3& dtheta_rad, const Vec3& dv_m_s, double dt_s);
  // The navigation update over the samples added since the last one (none: nothing).
  void complete_update();

  // Switches the time direction: negates v_n and forgets the previous
  // increments (they belong to the other direction). Call it between updates.
  void set_direction(TimeDirection d);
  TimeDirection direction() const { return direction_; }
  // Starts the coning/sculling history afresh, e.g. after a gap in the data.
  void restart_history() { has_previous_ = false; }

  const NavState& state() const { return nav_; }
  NavState& state() { return nav_; }

 private:
  NavState nav_;
  TimeDirection direction_ = TimeDirection::Forward;
  bool has_previous_ = false;
  Vec3 prev_dtheta_ = Vec3::Zero(), prev_dv_ = Vec3::Zero();
  // The interval so far, in the body frame at its start: summed increments
  // (alpha, nu), coning (beta) and sculling (gamma) terms, and its length.
  Vec3 alpha_ = Vec3::Zero(), beta_ = Vec3::Zero(), nu_ = Vec3::Zero(), gamma_ = Vec3::Zero();
  double interval_s_ = 0.0;
  // The update's latitudes are computed from this one's sine and cosine
  // (Latitude): the position moves millimetres per update.
  Latitude anchor_{0.0};

  double earth_rate_sign() const { return direction_ == TimeDirection::Forward ? 1.0 : -1.0; }
  Vec3 velocity_update(const Vec3& dv_I, double dt, const Vec3& w_n_ie, const Vec3& w_n_en,
                       const Vec3& g_n) const;
  // meridian_radius_m: R_M at the start's latitude, without the height.
  void position_update(const Vec3& v_old, double dt, double meridian_radius_m);
  void attitude_update(const Vec3& phi, const Vec3& w_n_in, double dt);
};

}  // namespace rinscal
