#include "rinscal/verification/parameter_influence.h"

#include <Eigen/LU>
#include <cmath>

namespace rinscal {
namespace {

constexpr int kLever = idx::OUTER_LEVER - idx::CALIB, kDelay = idx::ACCEL_DELAY - idx::CALIB;
using ParameterColumns = Eigen::Matrix<double, idx::CALIB, kVerifiedParams>;

// Fnc of docs/filter.md in the parameters' columns: the attitude rows x the
// gyro states, the velocity rows x the accelerometer states and the delay;
// the outer lever arm enters only the measurement.
ParameterColumns parameter_columns(const ErrorDynamics& f) {
  ParameterColumns B = ParameterColumns::Zero();
  B.block<3, kGyroStates>(idx::ATT, 0) = f.gyro;
  B.block<3, kAccelStates>(idx::VEL, kGyroStates) = f.accel;
  B.block<3, 1>(idx::VEL, kDelay) = f.delay;
  return B;
}

LinearisationPoint at_rest(const NavState& nav) {
  const Mat3 C = nav.C_n_I();
  const double L = nav.position.latitude_rad;
  const Vec3 w_I = C.transpose() * earth_rate_n(L);
  return {C,
          Vec3::Zero(),
          nav.position,
          w_I,
          C.transpose() * -gravity_n(L, nav.position.height_m),
          w_I.cwiseAbs2(),
          TimeDirection::Forward};
}

}  // namespace

ParameterVector parameter_vector(const ImuErrors& p) {
  ParameterVector x;
  x << p.to_vector(), p.accel_delay_s;
  return x;
}

ParameterCovariance diagonal_covariance(const ImuErrors& sigma) {
  return parameter_vector(sigma).cwiseAbs2().asDiagonal();
}

ParameterInfluence::ParameterInfluence(const NavState& nav, const Vec3& l_I) : l_I_(l_I) {
  S_.setZero();
  const LinearisationPoint lp = at_rest(nav);
  const ErrorDynamics f = error_dynamics_blocks(lp);
  const ParameterColumns B = parameter_columns(f);
  // At rest the alignment leaves the attitude error at which the east and
  // north velocity errors and the east attitude error stop growing
  // (gyrocompassing): three rows of phi' = Fnn phi + B dc, v and p errors zero.
  Mat3 M;
  Eigen::Matrix<double, 3, kVerifiedParams> b;
  const int rows[3] = {idx::VEL, idx::VEL + 1, idx::ATT};
  for (int i = 0; i < 3; ++i) {
    M.row(i) = f.nav.block<1, 3>(rows[i], idx::ATT);
    b.row(i) = B.row(rows[i]);
  }
  S_.middleRows<3>(idx::ATT) = -M.partialPivLu().solve(b);
  // The IMU centre put at the site plus C l_I (align_on_dwell): off by C dl.
  const double L = nav.position.latitude_rad, h = nav.position.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  Mat3 F32;
  F32 << 0, 1 / rm, 0, 1 / (rn * std::cos(L)), 0, 0, 0, 0, 1;
  S_.block<3, 3>(idx::POS, kLever) = -F32 * lp.C_n_I;
  last_w_I_ = lp.w_I;
}

void ParameterInfluence::add(const Vec3& dtheta, const Vec3& dv, double dt) {
  sum_dtheta_ += dtheta;
  sum_dv_ += dv;
  sum_w2_dt_ += dtheta.cwiseAbs2() / dt;
  interval_s_ += dt;
}

void ParameterInfluence::time_update(const NavState& nav) {
  if (interval_s_ <= 0.0) return;
  // The filter's discretisation (CovarianceInterval): phi = I + A + A^2 / 2
  // on the navigation rows, G B = (I + A / 2) Fnc T on the parameters'.
  const double T = interval_s_;
  const LinearisationPoint lp{nav.C_n_I(), nav.v_n,        nav.position,          sum_dtheta_ / T,
                              sum_dv_ / T, sum_w2_dt_ / T, TimeDirection::Forward};
  const ErrorDynamics f = error_dynamics_blocks(lp);
  const Eigen::Matrix<double, idx::CALIB, idx::CALIB> A = f.nav * T;
  const Eigen::Matrix<double, idx::CALIB, idx::CALIB> I =
      Eigen::Matrix<double, idx::CALIB, idx::CALIB>::Identity();
  S_ = ((I + A + 0.5 * A * A) * S_ + (I + 0.5 * A) * parameter_columns(f) * T).eval();
  last_w_I_ = lp.w_I;
  sum_dtheta_.setZero();
  sum_dv_.setZero();
  sum_w2_dt_.setZero();
  interval_s_ = 0.0;
}

Eigen::Matrix<double, 6, kVerifiedParams> ParameterInfluence::measurement_columns(
    const CentreMeasurement& m) const {
  Eigen::Matrix<double, 6, kVerifiedParams> z = m.H.leftCols<idx::CALIB>() * S_;
  z.middleCols<3>(kLever) += m.H.middleCols<3>(idx::OUTER_LEVER);
  return z;
}

void ParameterInfluence::update(const CalibrationFilter& filter, const FilterSettings& settings,
                                bool horizontal) {
  const NavState& nav = filter.nav();
  time_update(nav);
  const LinearisationPoint lp{nav.C_n_I(),  nav.v_n,      nav.position,          last_w_I_,
                              Vec3::Zero(), Vec3::Zero(), TimeDirection::Forward};
  CentreMeasurement m = centre_measurement(lp, l_I_);
  if (!horizontal)
    for (int row : {0, 1, 3, 4}) m.H.row(row).setZero();
  // The filter's gain from its covariance after the update, K = P+ H^T R^-1
  // (the Kalman gain's identity; the held calibration states have no
  // covariance, so only the navigation block counts). The filter's
  // linearisation point was before its feedback, ours after it: they
  // differ by one update's correction, a second-order effect.
  const Eigen::Matrix<double, 6, 1> r = measurement_noise(settings, nav.position);
  const Eigen::Matrix<double, idx::CALIB, 6> K = filter.covariance().topLeftCorner<idx::CALIB, idx::CALIB>() *
                                                 m.H.leftCols<idx::CALIB>().transpose() *
                                                 r.cwiseInverse().asDiagonal();
  S_ -= K * measurement_columns(m);
}

HorizontalSensitivity ParameterInfluence::horizontal_centre(const CentreMeasurement& m,
                                                            const Site& position) const {
  const Eigen::Matrix<double, 6, kVerifiedParams> z = measurement_columns(m);
  const double L = position.latitude_rad, h = position.height_m;
  const double rm = meridian_radius(L) + h, rn = prime_vertical_radius(L) + h;
  HorizontalSensitivity g;
  g.row(0) = z.row(4) * rn * std::cos(L);  // longitude
  g.row(1) = z.row(3) * rm;                // latitude
  return g;
}

}  // namespace rinscal
