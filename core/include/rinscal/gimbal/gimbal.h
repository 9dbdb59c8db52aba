#pragma once
// Dual-axis gimbal kinematics along a rotation path (docs/design.md §3):
// trapezoidal (or triangular) rate profiles per axis, C_b_I(t) = Rx(outer) Rz(inner),
// and the rate and angular acceleration of I relative to b, in I, analytically.

#include <vector>

#include "rinscal/gimbal/path.h"

namespace rinscal {

struct AxisMotion {
  double angle_rad = 0.0;
  double rate_rad_s = 0.0;
  double accel_rad_s2 = 0.0;
};

struct GimbalMotion {
  AxisMotion outer, inner;
  Mat3 C_b_I;
  Vec3 w_I_bI;   // angular rate of I relative to b, in I (rad/s)
  Vec3 dw_I_bI;  // its time derivative, in I (rad/s^2)
};

class GimbalTrajectory {
 public:
  GimbalTrajectory() = default;
  // The gimbal stands at (initial_outer_rad, initial_inner_rad) before the
  // first step; sessions start at home (0, 0).
  explicit GimbalTrajectory(const RotationPath& path, double initial_outer_rad = 0.0,
                            double initial_inner_rad = 0.0);

  GimbalMotion at(double t_s) const;
  AxisMotion axis_at(GimbalAxis axis, double t_s) const;
  // Times where an axis's angular acceleration jumps, sorted; quadrature over
  // a sample interval splits there so each piece is smooth.
  const std::vector<double>& breakpoints() const { return breakpoints_; }

 private:
  // Constant angular acceleration from t0: angle0 + rate0 dt + accel dt^2 / 2.
  struct Segment {
    double t0_s, angle0_rad, rate0_rad_s, accel_rad_s2;
  };
  std::vector<Segment> outer_, inner_;
  std::vector<double> breakpoints_;
  static AxisMotion evaluate(const std::vector<Segment>& segs, double t);
};

}  // namespace rinscal
