#include "rinscal/scenario.h"

#include "rinscal/units.h"

namespace rinscal {

SensorGrade paper_grade_sensors() {
  SensorGrade g;
  g.gyro_arw_rad_sqrt_s = units::deg_per_sqrt_h(0.0005);
  g.accel_vrw_m_s_sqrt_s = units::ug_per_sqrt_hz(20);
  g.gyro_quantum_rad = units::arcsec(0.2);
  g.accel_quantum_m_s = 1e-5;
  return g;
}

ImuErrors table4_truth() {
  using namespace units;
  ImuErrors e;
  e.gyro_bias = Vec3(deg_per_h(-0.01955), deg_per_h(0.01685), deg_per_h(0.04002));
  e.accel_bias = Vec3(ug(412.75), ug(-813.74), ug(695.12));
  e.gyro_misalignment = Vec3(arcmin(3.368), arcmin(-2.674), arcmin(10.941));  // yx, zx, zy
  e.accel_misalignment << arcmin(9.221), arcmin(7.225), arcmin(1.596), arcmin(-5.625), arcmin(3.171),
      arcmin(6.128);  // xy, xz, yx, yz, zx, zy
  e.accel_quadratic = Vec3(ug_per_g2(-5.551), ug_per_g2(21.993), ug_per_g2(30.453));
  e.gyro_scale = Vec3(ppm(35.0), ppm(-62.0), ppm(88.0));
  e.accel_scale = Vec3(ppm(-45.0), ppm(71.0), ppm(28.0));
  e.inner_lever_arm = Vec3(mm(5.0), mm(-3.0), mm(8.0));
  e.outer_lever_arm = Vec3(mm(32.0), mm(-51.0), mm(75.0));
  return e;
}

Scenario default_scenario() {
  Scenario sc;
  sc.site = {units::deg(39.7), units::deg(116.3), 50.0};
  sc.path = table2_path();
  sc.rate_hz = 1000.0;
  sc.duration_s = 1800.0;
  sc.sensors = paper_grade_sensors();
  sc.truth = table4_truth();
  return sc;
}

}  // namespace rinscal
