#pragma once
// What the calibration's own uncertainty does to a verification's free
// navigation (docs/design.md §5.11): a linear covariance analysis with the
// parameter errors (true minus estimate, filter states 9-39) as random
// constants. Their influence on the navigation errors, the sensitivity
// S = d(navigation error) / d(parameter error), follows the error dynamics
// the navigation's filter uses (the calibration columns of F) and its gains
// (the fine alignment and the held vertical channel absorb part of it), so
// that the navigation error is the filter's own (alignment and white noise,
// of the filter's covariance) plus S dc, independent of each other. With
// the parameters' covariance C the prediction adds S C S^T (Maybeck,
// Stochastic Models, Estimation and Control, Vol. 1, §6.11: sensitivity
// analysis of a filter that leaves states out).

#include <Eigen/Core>

#include "rinscal/calibration/calibration_filter.h"

namespace rinscal {

// The 30 parameters and the accelerometer delay, in filter state order from idx::CALIB.
inline constexpr int kVerifiedParams = idx::ACCEL_DELAY + 1 - idx::CALIB;
using ParameterCovariance = Eigen::Matrix<double, kVerifiedParams, kVerifiedParams>;
using ParameterVector = Eigen::Matrix<double, kVerifiedParams, 1>;
// Horizontal error of the rotation centre, east and north (m), per unit parameter error (SI).
using HorizontalSensitivity = Eigen::Matrix<double, 2, kVerifiedParams>;

ParameterVector parameter_vector(const ImuErrors& p);  // the delay last
// The covariance of parameters known by their 1-sigma alone: diagonal (a
// calibration reports no correlations, rinscal-params/1 holds none).
ParameterCovariance diagonal_covariance(const ImuErrors& sigma);

class ParameterInfluence {
 public:
  // At the start of the fine alignment, after the coarse one on the static
  // dwell at `nav` (at rest at the site): the coarse alignment's errors the
  // parameter errors cause, to first order those of any alignment on a
  // static dwell (the attitude whose computed specific force is vertical
  // and whose computed Earth rate has no east component), and the IMU
  // centre placed on the estimated outer lever arm l_I.
  ParameterInfluence(const NavState& nav, const Vec3& l_I);

  // One compensated sample, as the mechanisation was fed it.
  void add(const Vec3& dtheta_I, const Vec3& dv_I, double dt_s);
  // After the filter's measurement update: the samples added since the
  // last one as one time update (as the filter steps at the verification's
  // rates, covariance and measurement updates both at 10 Hz), then the
  // update with the filter's gain. `horizontal`: the filter still measures
  // the horizontal velocity and position (the fine alignment).
  void update(const CalibrationFilter& filter, const FilterSettings& settings, bool horizontal);
  // The rotation centre's horizontal error per unit parameter error at the
  // filter's navigation, measured through l_I as the verification does
  // (centre_measurement: H's navigation and lever-arm columns).
  HorizontalSensitivity horizontal_centre(const CentreMeasurement& m, const Site& position) const;

 private:
  using Sensitivity = Eigen::Matrix<double, idx::CALIB, kVerifiedParams>;
  Sensitivity S_;
  Vec3 l_I_;
  Vec3 sum_dtheta_ = Vec3::Zero(), sum_dv_ = Vec3::Zero(), sum_w2_dt_ = Vec3::Zero();
  double interval_s_ = 0.0;
  Vec3 last_w_I_ = Vec3::Zero();  // mean rate of the last interval, for H as the filter has it

  void time_update(const NavState& nav);
  Eigen::Matrix<double, 6, kVerifiedParams> measurement_columns(const CentreMeasurement& m) const;
};

}  // namespace rinscal
