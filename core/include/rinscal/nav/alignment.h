#pragma once
// Analytic coarse alignment on a static dwell (gravity + Earth rate).

#include <vector>

#include "rinscal/nav/imu.h"

namespace rinscal {

struct CoarseAlignment {
  Mat3 C_n_I;
  // Expected 1-sigma errors: level from the accelerometer bias (b/g), heading
  // from the east gyro bias (b / (Omega cos L)), each with the noise of the
  // dwell's mean added in quadrature.
  double level_sigma_rad = 0.0;
  double heading_sigma_rad = 0.0;
};

// TRIAD on the mean specific force (up) and mean angular rate (Earth rate) in I.
Mat3 align_from_means(const Vec3& f_I_mean, const Vec3& w_I_mean, double latitude_rad);

// Aligns on samples [begin, end) of a static dwell. The sigmas use the
// given a-priori bias magnitudes and noise densities.
CoarseAlignment coarse_align(const std::vector<ImuSample>& samples, std::size_t begin, std::size_t end,
                             double latitude_rad, double gyro_bias_sigma_rad_s, double accel_bias_sigma_m_s2,
                             double gyro_arw_rad_sqrt_s, double accel_vrw_m_s_sqrt_s);

}  // namespace rinscal
