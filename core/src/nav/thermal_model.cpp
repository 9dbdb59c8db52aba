#include "rinscal/nav/thermal_model.h"

#include <algorithm>
#include <cmath>

namespace rinscal {

const std::array<const char*, kNumThermalParams>& thermal_param_names() {
  static const std::array<const char*, kNumThermalParams> names = [] {
    std::array<const char*, kNumThermalParams> n{};
    for (int i = 0; i < kNumCalibParams; ++i) n[i] = calib_param_names()[i];
    n[kThermalDelayIndex] = "timing.accel_delay";
    return n;
  }();
  return names;
}

ThermalVector thermal_vector(const ImuErrors& e) {
  ThermalVector x;
  x << e.to_vector(), e.accel_delay_s;
  return x;
}

ImuErrors thermal_errors(const ThermalVector& x) {
  ImuErrors e = ImuErrors::from_vector(x.head<kNumCalibParams>());
  e.accel_delay_s = x[kThermalDelayIndex];
  return e;
}

Eigen::Matrix3d ThermalModel::covariance(int p) const {
  const Eigen::Vector3d s(thermal_vector(sigma_at_reference)[p], thermal_vector(sigma_per_c)[p],
                          thermal_vector(sigma_per_c2)[p]);
  const Vec3& r = correlation[p];
  Eigen::Matrix3d corr;
  corr << 1.0, r[0], r[1], r[0], 1.0, r[2], r[1], r[2], 1.0;
  return s.asDiagonal() * corr * s.asDiagonal();
}

ImuErrors ThermalModel::sigma_at(double temperature_c) const {
  const double d = temperature_c - coefficients.reference_c;
  const Eigen::Vector3d g(1.0, d, d * d);
  ThermalVector s;
  for (int p = 0; p < kNumThermalParams; ++p)
    s[p] = std::sqrt(std::max(0.0, g.dot(covariance(p) * g)));  // >= 0 up to rounding
  return thermal_errors(s);
}

bool ThermalModel::operator==(const ThermalModel& o) const {
  return coefficients.reference_c == o.coefficients.reference_c &&
         coefficients.per_c == o.coefficients.per_c && coefficients.per_c2 == o.coefficients.per_c2 &&
         coefficients.gyro_bias_per_c_per_s == o.coefficients.gyro_bias_per_c_per_s &&
         at_reference == o.at_reference && sigma_at_reference == o.sigma_at_reference &&
         sigma_per_c == o.sigma_per_c && sigma_per_c2 == o.sigma_per_c2 && correlation == o.correlation &&
         order == o.order && min_c == o.min_c && max_c == o.max_c;
}

}  // namespace rinscal
