#include "rinscal/nav/imu.h"

#include "rinscal/math/units.h"

namespace rinscal {

Mat3 ImuErrors::gyro_matrix() const {
  Mat3 m = gyro_scale.asDiagonal();
  m(1, 0) = gyro_misalignment[0];  // mg_yx
  m(2, 0) = gyro_misalignment[1];  // mg_zx
  m(2, 1) = gyro_misalignment[2];  // mg_zy
  return m;
}

Mat3 ImuErrors::accel_matrix() const {
  Mat3 m = accel_scale.asDiagonal();
  m(0, 1) = accel_misalignment[0];  // ma_xy
  m(0, 2) = accel_misalignment[1];  // ma_xz
  m(1, 0) = accel_misalignment[2];  // ma_yx
  m(1, 2) = accel_misalignment[3];  // ma_yz
  m(2, 0) = accel_misalignment[4];  // ma_zx
  m(2, 1) = accel_misalignment[5];  // ma_zy
  return m;
}

CalibVector ImuErrors::to_vector() const {
  CalibVector x;
  const Mat3 g = gyro_matrix();
  x.segment<6>(0) << g(0, 0), g(1, 0), g(2, 0), g(1, 1), g(2, 1), g(2, 2);
  x.segment<3>(6) = gyro_bias;
  const Mat3 a = accel_matrix();
  x.segment<9>(9) = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(a.data());  // column-major
  x.segment<3>(18) = accel_quadratic;
  x.segment<3>(21) = inner_lever_arm;
  x.segment<3>(24) = accel_bias;
  x.segment<3>(27) = outer_lever_arm;
  return x;
}

ImuErrors ImuErrors::from_vector(const CalibVector& x) {
  ImuErrors e;
  e.gyro_scale = Vec3(x[0], x[3], x[5]);
  e.gyro_misalignment = Vec3(x[1], x[2], x[4]);
  e.gyro_bias = x.segment<3>(6);
  // Column-major Sa + Ma: (0,0) (1,0) (2,0) (0,1) (1,1) (2,1) (0,2) (1,2) (2,2).
  e.accel_scale = Vec3(x[9], x[13], x[17]);
  e.accel_misalignment << x[12], x[15], x[10], x[16], x[11], x[14];
  e.accel_quadratic = x.segment<3>(18);
  e.inner_lever_arm = x.segment<3>(21);
  e.accel_bias = x.segment<3>(24);
  e.outer_lever_arm = x.segment<3>(27);
  return e;
}

const std::array<const char*, kNumCalibParams>& calib_param_names() {
  static const std::array<const char*, kNumCalibParams> names = {
      "gyro.scale.x",          "gyro.misalignment.yx", "gyro.misalignment.zx",  "gyro.scale.y",
      "gyro.misalignment.zy",  "gyro.scale.z",         "gyro.bias.x",           "gyro.bias.y",
      "gyro.bias.z",           "accel.scale.x",        "accel.misalignment.yx", "accel.misalignment.zx",
      "accel.misalignment.xy", "accel.scale.y",        "accel.misalignment.zy", "accel.misalignment.xz",
      "accel.misalignment.yz", "accel.scale.z",        "accel.quadratic.x",     "accel.quadratic.y",
      "accel.quadratic.z",     "accel.inner_lever.x",  "accel.inner_lever.y",   "accel.inner_lever.z",
      "accel.bias.x",          "accel.bias.y",         "accel.bias.z",          "outer_lever.x",
      "outer_lever.y",         "outer_lever.z"};
  return names;
}

const std::array<ParamUnit, kNumCalibParams>& calib_param_units() {
  static const std::array<ParamUnit, kNumCalibParams> table = [] {
    using G = ParamGroup;
    const ParamUnit scale_g{G::GyroScale, "ppm", units::ppm(1)},
        mis_g{G::GyroMisalignment, "arcsec", units::arcsec(1)},
        bias_g{G::GyroBias, "deg/h", units::deg_per_h(1)}, scale_a{G::AccelScale, "ppm", units::ppm(1)},
        mis_a{G::AccelMisalignment, "arcsec", units::arcsec(1)},
        quad{G::AccelQuadratic, "ug/g^2", units::ug_per_g2(1)}, inner{G::InnerLever, "mm", units::mm(1)},
        bias_a{G::AccelBias, "ug", units::ug(1)}, outer{G::OuterLever, "mm", units::mm(1)};
    return std::array<ParamUnit, kNumCalibParams>{
        scale_g, mis_g, mis_g, scale_g, mis_g,  scale_g, bias_g, bias_g,  bias_g, scale_a,
        mis_a,   mis_a, mis_a, scale_a, mis_a,  mis_a,   mis_a,  scale_a, quad,   quad,
        quad,    inner, inner, inner,   bias_a, bias_a,  bias_a, outer,   outer,  outer};
  }();
  return table;
}

Vec3 measured_rate(const ImuErrors& e, const Vec3& w) { return w + e.gyro_matrix() * w + e.gyro_bias; }

Vec3 measured_force(const ImuErrors& e, const Vec3& f, const Vec3& w) {
  return f + e.accel_matrix() * f + e.accel_bias + e.accel_quadratic.cwiseProduct(f.cwiseProduct(f)) +
         inner_lever_arm_force(w, e.inner_lever_arm);
}

Compensation::Compensation(const ImuErrors& e)
    : errors(e),
      gyro_inverse((Mat3::Identity() + e.gyro_matrix()).inverse()),
      accel_inverse((Mat3::Identity() + e.accel_matrix()).inverse()) {}

}  // namespace rinscal
