#include "rinscal/simulation/warm_up_drift.h"

#include <cmath>

namespace rinscal {

Vec3 WarmUpDrift::integral(double t0, double t1) const {
  const double dt = t1 - t0;
  Vec3 sum = rate_per_s * (0.5 * dt * (t0 + t1));
  if (tau_s > 0.0) {
    // The integral of 1 - exp(-t / tau) is dt + tau (exp(-t1 / tau) - exp(-t0 / tau));
    // expm1 keeps the difference of the two exponentials exact when dt << tau.
    sum += amplitude * (dt + tau_s * std::exp(-t0 / tau_s) * std::expm1(-dt / tau_s));
  }
  return sum;
}

}  // namespace rinscal
