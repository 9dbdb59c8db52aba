#include "rinscal/simulation/base_vibration.h"

#include <cmath>
#include <random>

#include "rinscal/math/units.h"

namespace rinscal {

BaseVibrationPath::BaseVibrationPath(const BaseVibration& v, std::uint64_t seed) {
  if (!(v.velocity_rms_m_s > 0.0)) return;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // A tone A cos(w t + phi) has mean square A^2 / 2: n of them, v_rms^2.
  const double amplitude = v.velocity_rms_m_s * std::sqrt(2.0 / kBaseVibrationTones);
  const double log_low = std::log(v.low_hz), log_span = std::log(v.high_hz) - log_low;
  for (int axis = 0; axis < 3; ++axis)
    for (int k = 0; k < kBaseVibrationTones; ++k) {
      const double hz = std::exp(log_low + log_span * unit(rng));
      tones_.push_back({axis, 2.0 * units::kPi * hz, amplitude, 2.0 * units::kPi * unit(rng)});
    }
}

BaseMotion BaseVibrationPath::at(double t) const {
  BaseMotion m;
  for (const Tone& tone : tones_) {
    const double phase = tone.omega_rad_s * t + tone.phase_rad;
    const double s = std::sin(phase), c = std::cos(phase), a = tone.velocity_amplitude_m_s;
    m.offset[tone.axis] += a / tone.omega_rad_s * s;
    m.velocity[tone.axis] += a * c;
    m.acceleration[tone.axis] -= a * tone.omega_rad_s * s;
  }
  return m;
}

}  // namespace rinscal
