#include "rinscal/nav/alignment.h"

#include <cmath>

#include "rinscal/nav/earth.h"

namespace rinscal {

Mat3 align_from_means(const Vec3& f_I, const Vec3& w_I, double L) {
  // Reference vectors in n: specific force at rest (up) and Earth rate.
  const Vec3 f_n(0.0, 0.0, 1.0);
  const Vec3 w_n = earth_rate_n(L);
  auto triad = [](const Vec3& a, const Vec3& b) {
    const Vec3 t1 = a.normalized();
    const Vec3 t2 = a.cross(b).normalized();
    Mat3 m;
    m << t1, t2, t1.cross(t2);
    return m;
  };
  return orthonormalized(triad(f_n, w_n) * triad(f_I, w_I).transpose());
}

CoarseAlignment coarse_align(const std::vector<ImuSample>& samples, std::size_t begin, std::size_t end,
                             double L, double gyro_bias_sigma, double accel_bias_sigma, double gyro_arw,
                             double accel_vrw) {
  Vec3 dtheta = Vec3::Zero(), dv = Vec3::Zero();
  for (std::size_t k = begin; k < end; ++k) {
    dtheta += samples[k].dtheta_rad;
    dv += samples[k].dv_m_s;
  }
  const double t0 = begin == 0 ? samples[begin].t_s - (samples[begin + 1].t_s - samples[begin].t_s)
                               : samples[begin - 1].t_s;
  const double T = samples[end - 1].t_s - t0;
  CoarseAlignment a;
  a.C_n_I = align_from_means(dv / T, dtheta / T, L);
  const double g = normal_gravity(L, 0.0);
  const double omega_h = wgs84::kOmegaIe * std::cos(L);
  // The mean of white noise over T has sigma density / sqrt(T).
  a.level_sigma_rad = std::hypot(accel_bias_sigma, accel_vrw / std::sqrt(T)) / g;
  a.heading_sigma_rad = std::hypot(gyro_bias_sigma, gyro_arw / std::sqrt(T)) / omega_h;
  return a;
}

}  // namespace rinscal
