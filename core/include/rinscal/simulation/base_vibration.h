#pragma once
// Translational vibration of the base: the rotation centre, at the site on
// average, moves about it as a real stand does on a floor. The calibration's
// zero-velocity and known-position measurements assume the centre at rest
// with white errors of measurement.velocity_sigma_m_s and position_sigma_m;
// this is what lets a test give the data a base that moves by a known amount.
//
// Each axis of the local level frame is a sum of kBaseVibrationTones
// sinusoids of random phase and of frequencies drawn log-uniform in
// [low_hz, high_hz], of equal velocity amplitude: a stationary, nearly
// Gaussian velocity of 1-sigma velocity_rms_m_s per axis whose samples 0.1 s
// apart are nearly uncorrelated over a band of 1 to 30 Hz (floors and
// isolated stands resonate there). Smooth, so that the simulator's
// quadrature integrates its acceleration like the gimbal's.

#include <cstdint>
#include <vector>

#include "rinscal/math/rotation.h"

namespace rinscal {

inline constexpr int kBaseVibrationTones = 24;

struct BaseVibration {
  double velocity_rms_m_s = 0.0;  // per axis; 0: the base is still
  double low_hz = 1.0, high_hz = 30.0;
};

// The centre's offset from the site, its velocity and acceleration, in the
// local level frame at the site (m, m/s, m/s^2).
struct BaseMotion {
  Vec3 offset = Vec3::Zero(), velocity = Vec3::Zero(), acceleration = Vec3::Zero();
};

class BaseVibrationPath {
 public:
  BaseVibrationPath() = default;
  BaseVibrationPath(const BaseVibration& vibration, std::uint64_t seed);
  bool still() const { return tones_.empty(); }
  BaseMotion at(double t_s) const;

 private:
  struct Tone {
    int axis;
    double omega_rad_s, velocity_amplitude_m_s, phase_rad;
  };
  std::vector<Tone> tones_;
};

}  // namespace rinscal
