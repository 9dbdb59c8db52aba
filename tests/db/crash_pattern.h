#pragma once
// The samples the crash-safety child writes: sample n is a known function of
// n, so that the test can check every sample that survived, bit for bit.

#include <cstddef>

#include "rinscal/nav/imu.h"

namespace rinscal::test {

inline constexpr std::size_t kCrashBlock = 100;  // samples per block

inline ImuSample crash_sample(std::size_t n) {
  const double x = static_cast<double>(n);
  ImuSample s;
  s.t_s = (x + 1.0) / 1000.0;
  s.dtheta_rad = Vec3(x, -x, 2.0 * x) * 1e-9;
  s.dv_m_s = Vec3(x * 1e-6, 0.0, 9.8e-3);
  return s;
}

}  // namespace rinscal::test
