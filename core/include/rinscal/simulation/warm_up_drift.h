#pragma once
// Warm-up bias drift of one sensor triad: from power-on at t = 0 the bias
// leaves the truth's value b0 by a linear trend and a first-order settling,
//   b(t) = b0 + rate t + amplitude (1 - exp(-t / tau)),
// per axis (rad/s for the gyros, m/s^2 for the accelerometers). The
// calibration filter holds each bias constant over a session; a unit that is
// still warming up breaks that, and this is how the simulator makes one.

#include "rinscal/math/rotation.h"

namespace rinscal {

struct WarmUpDrift {
  Vec3 rate_per_s = Vec3::Zero();  // the trend: rad/s per s, m/s^2 per s
  Vec3 amplitude = Vec3::Zero();   // where the settling ends: rad/s, m/s^2
  double tau_s = 0.0;              // the settling's time constant; > 0 when amplitude is not zero

  // b(t) - b0 integrated over [t0_s, t1_s], 0 <= t0_s <= t1_s: what it adds
  // to an increment (rad, m/s). Exact; zero when the drift is off.
  Vec3 integral(double t0_s, double t1_s) const;
};

}  // namespace rinscal
