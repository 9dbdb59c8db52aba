#pragma once
// A unit's thermal model as fitted over a campaign of calibrations
// (rinscal-thermal/1, docs/filter.md "Thermal model"): each parameter a
// polynomial in (T - T_ref) with the covariance of its coefficients, so that
// the parameters at a temperature come with their sigma there.

#include <Eigen/Core>
#include <array>

#include "rinscal/nav/thermal.h"

namespace rinscal {

// The 30 parameters of the CalibVector (state order) and the accelerometer
// delay, the 31st: what a thermal model fits.
inline constexpr int kNumThermalParams = kNumCalibParams + 1;
inline constexpr int kThermalDelayIndex = kNumCalibParams;
using ThermalVector = Eigen::Matrix<double, kNumThermalParams, 1>;

// calib_param_names() and "timing.accel_delay".
const std::array<const char*, kNumThermalParams>& thermal_param_names();
// The 31, SI, and back.
ThermalVector thermal_vector(const ImuErrors& e);
ImuErrors thermal_errors(const ThermalVector& x);

struct ThermalModel {
  // reference_c, per_c (c1) and per_c2 (c2); the dT/dt term is not fitted
  // (a plateau's session has no rate to see it by) and stays zero.
  ThermalCoefficients coefficients;
  ImuErrors at_reference;  // p(T_ref)
  // 1-sigma of p(T_ref), c1 and c2 (zero where the order leaves a term out).
  ImuErrors sigma_at_reference, sigma_per_c, sigma_per_c2;
  // Per parameter, the correlations of (p_ref, c1), (p_ref, c2), (c1, c2):
  // with the sigmas, the 3x3 covariance of [p_ref, c1, c2].
  std::array<Vec3, kNumThermalParams> correlation{};
  // Per parameter: 1 or 2, or 0 where the sessions did not estimate it
  // (the delay of sessions without state 39): not in the model, all zero.
  std::array<int, kNumThermalParams> order{};
  // The sessions' mean temperatures span this (degC): beyond it the model
  // extrapolates.
  double min_c = 0.0, max_c = 0.0;

  ImuErrors at(double temperature_c) const { return coefficients.at(at_reference, temperature_c); }
  // The 1-sigma of at(T): sqrt(g' C g), g = [1, d, d^2], d = T - T_ref.
  ImuErrors sigma_at(double temperature_c) const;
  // Of [p_ref, c1, c2] of parameter p (0..30).
  Eigen::Matrix3d covariance(int p) const;

  bool operator==(const ThermalModel& o) const;
};

}  // namespace rinscal
