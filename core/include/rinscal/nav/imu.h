#pragma once
// IMU samples and the IMU error model of docs/design.md §4 (truth -> measurement),
// with its inverse, the compensation a navigation computer applies.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

#include "rinscal/math/rotation.h"

namespace rinscal {

// One IMU output sample: increments over the interval that ends at t_s.
struct ImuSample {
  double t_s = 0.0;
  Vec3 dtheta_rad = Vec3::Zero();  // angle increment in I
  Vec3 dv_m_s = Vec3::Zero();      // velocity increment in I
  // Gimbal encoder angles at t_s; NaN when the source has none.
  double outer_rad = std::numeric_limits<double>::quiet_NaN();
  double inner_rad = std::numeric_limits<double>::quiet_NaN();
  bool has_gimbal() const { return !std::isnan(outer_rad) && !std::isnan(inner_rad); }
  // IMU temperature at t_s (degC); NaN when the source has none, so that an
  // absent reading is not taken for 0 degC. The filter does not use it.
  double temperature_c = std::numeric_limits<double>::quiet_NaN();
  bool has_temperature() const { return !std::isnan(temperature_c); }
};

// The temperatures a log may carry (degC): beyond them a reading is a fault,
// not a chamber (military-grade IMUs are specified over -55..+85 degC).
inline constexpr double kMinTemperatureC = -100.0;
inline constexpr double kMaxTemperatureC = 200.0;

// Number of calibration parameters (filter states 9-38, docs/design.md §4).
inline constexpr int kNumCalibParams = 30;
using CalibVector = Eigen::Matrix<double, kNumCalibParams, 1>;

// The calibration parameters, SI. The same type holds 1-sigma uncertainties.
struct ImuErrors {
  Vec3 gyro_scale = Vec3::Zero();         // sgx, sgy, sgz (ratio)
  Vec3 gyro_misalignment = Vec3::Zero();  // mg_yx, mg_zx, mg_zy (rad)
  Vec3 gyro_bias = Vec3::Zero();          // bgx, bgy, bgz (rad/s)
  Vec3 accel_scale = Vec3::Zero();        // sax, say, saz (ratio)
  // ma_xy, ma_xz, ma_yx, ma_yz, ma_zx, ma_zy (rad)
  Eigen::Matrix<double, 6, 1> accel_misalignment = Eigen::Matrix<double, 6, 1>::Zero();
  Vec3 accel_bias = Vec3::Zero();       // bax, bay, baz (m/s^2)
  Vec3 accel_quadratic = Vec3::Zero();  // Ka2 x, y, z (1/(m/s^2): Ka2 f^2 is m/s^2)
  Vec3 inner_lever_arm = Vec3::Zero();  // r x, y, z (m)
  Vec3 outer_lever_arm = Vec3::Zero();  // l x, y, z in I (m)
  // The accelerometers sample this late against the gyros (s; negative:
  // early): filter state 39, after the paper's 39 (docs/filter.md). Not in
  // the CalibVector of the 30 parameters of docs/design.md §4.
  double accel_delay_s = 0.0;

  // Sg + Mg and Sa + Ma (docs/design.md §4), without the identity.
  Mat3 gyro_matrix() const;
  Mat3 accel_matrix() const;

  // In filter state order (states 9-38 of docs/design.md §4).
  CalibVector to_vector() const;
  static ImuErrors from_vector(const CalibVector& x);

  bool operator==(const ImuErrors& o) const {
    return to_vector() == o.to_vector() && accel_delay_s == o.accel_delay_s;
  }
};

// Names of the 30 parameters in state order, e.g. "gyro.scale.x", "accel.misalignment.yz".
const std::array<const char*, kNumCalibParams>& calib_param_names();

// Parameter groups, each shown in one user unit (docs/design.md §3).
enum class ParamGroup {
  GyroScale,
  GyroMisalignment,
  GyroBias,
  AccelScale,
  AccelMisalignment,
  AccelQuadratic,
  InnerLever,
  AccelBias,
  OuterLever
};
struct ParamUnit {
  ParamGroup group;
  const char* unit;    // "deg/h", "ppm", "arcsec", "ug", "ug/g^2", "mm"
  double si_per_unit;  // value_si = value_user * si_per_unit
};
// For each parameter in state order.
const std::array<ParamUnit, kNumCalibParams>& calib_param_units();

// Inner-lever-arm (size effect) specific force, docs/design.md §4:
// f_inner_j = -(|w|^2 - w_j^2) r_j with w = w_I_iI.
inline Vec3 inner_lever_arm_force(const Vec3& w, const Vec3& r) {
  const Vec3 w2 = w.cwiseProduct(w);
  return -(Vec3::Constant(w2.sum()) - w2).cwiseProduct(r);
}

// The error model: true rate and specific force in I to sensor output (noise-free).
Vec3 measured_rate(const ImuErrors& e, const Vec3& w_I_iI);
Vec3 measured_force(const ImuErrors& e, const Vec3& f_I, const Vec3& w_I_iI);

// Inverse of the error model applied to increments over dt_s: what the
// navigation computer does with a parameter set. Exact for the linear terms;
// the quadratic and size-effect terms use the interval means, which is
// within 1e-12 relative at 1000 Hz and 20 deg/s. The accelerometer delay d
// is undone to first order from the sample itself: a specific force fixed
// in n turns in I as df/dt = f x w, so f(t) = f(t - d) + d (f x w), with the
// Earth rate's part of w left in (d |w_ie| g, 0.07 ug at 1 ms).
struct Compensation {
  Compensation() = default;
  explicit Compensation(const ImuErrors& e);
  // Inline: it runs for every sample of every pass, a sixth of a
  // calibration's time, and inlined into the filter's loop it costs less.
  void apply(const Vec3& dtheta_meas, const Vec3& dv_meas, double dt_s, Vec3& dtheta_out,
             Vec3& dv_out) const {
    // In increments rather than rates: the size effect over dt is
    // (|dtheta|^2 - dtheta_j^2) r_j / dt, the quadratic term Ka2 dv^2 / dt.
    // The same terms with fewer operations in the chain each sample waits on.
    const double per_s = 1.0 / dt_s;
    dtheta_out = gyro_inverse * (dtheta_meas - errors.gyro_bias * dt_s);
    const Vec3 a2 = dtheta_out.cwiseProduct(dtheta_out);
    const Vec3 linear = dv_meas - errors.accel_bias * dt_s +
                        (Vec3::Constant(a2.sum()) - a2).cwiseProduct(errors.inner_lever_arm) * per_s;
    // Ka2 f^2 is a few 1e-4 m/s^2 and each fixed-point step shrinks the error
    // by 2 Ka2 |f| (~1e-4): two steps leave < 1e-12 m/s^2 (1e-7 ug).
    const Vec3 dv0 = accel_inverse * linear, quadratic = errors.accel_quadratic * per_s;
    Vec3 dv = dv0;
    for (int i = 0; i < 2; ++i) dv = dv0 - accel_inverse * quadratic.cwiseProduct(dv.cwiseProduct(dv));
    dv_out = dv + errors.accel_delay_s * per_s * dv.cross(dtheta_out);
  }

  ImuErrors errors;
  Mat3 gyro_inverse = Mat3::Identity();   // (I + Sg + Mg)^-1
  Mat3 accel_inverse = Mat3::Identity();  // (I + Sa + Ma)^-1
};

}  // namespace rinscal
