#pragma once
// The calibrator issue's absolute-error targets, and the one check every
// end-to-end calibration test applies against the simulated truth (core's
// test_calibrator and the device sessions against rins-emulator).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/nav/imu.h"

namespace rinscal::test {

// Absolute-error targets per group, in user units.
inline const std::map<ParamGroup, double>& targets() {
  static const std::map<ParamGroup, double> t = {
      {ParamGroup::GyroBias, 0.005},     {ParamGroup::GyroScale, 1.0},  {ParamGroup::GyroMisalignment, 5.0},
      {ParamGroup::AccelBias, 3.0},      {ParamGroup::AccelScale, 3.0}, {ParamGroup::AccelMisalignment, 3.0},
      {ParamGroup::AccelQuadratic, 2.0}, {ParamGroup::InnerLever, 2.0}, {ParamGroup::OuterLever, 5.0}};
  return t;
}

struct TargetCheck {
  std::vector<std::string> failures;       // empty: the run passes
  std::vector<std::string> noise_limited;  // beyond the target, within 3 sigma
};

// Every parameter within target_factor x its target, except where the
// filter's own single-pass sigma (set by ARW and VRW over 30 minutes) puts
// the target out of reach: there the bound is 3 sigma, and the parameter is
// listed as noise-limited. Gyro bias (sigma ~0.0035 deg/h), gyro scale
// (~0.8 ppm) and the quadratic terms (~1.2 ug/g^2) are such cases with
// paper-grade noise. And a consistent sigma: no error beyond 4 sigma.
inline TargetCheck check_targets(const CalibrationResult& r, const ImuErrors& truth, double target_factor) {
  TargetCheck c;
  if (!r.ok) {
    c.failures.push_back("not ok: " + r.error);
    return c;
  }
  const CalibVector err = r.estimate.to_vector() - truth.to_vector();
  const CalibVector sig = r.sigma.to_vector();
  char line[200];
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamUnit& u = calib_param_units()[i];
    const double e = err[i] / u.si_per_unit, sg = sig[i] / u.si_per_unit;
    const double target = target_factor * targets().at(u.group);
    const double bound = std::max(target, 3.0 * sg);
    if (std::abs(e) > target && std::abs(e) <= bound) {
      std::snprintf(line, sizeof line,
                    "%-24s error %8.4f %s beyond the target %g, within 3 sigma %.4f: noise-limited",
                    calib_param_names()[i], e, u.unit, target, 3.0 * sg);
      c.noise_limited.push_back(line);
    }
    if (std::abs(e) > bound || std::abs(err[i]) > 4.0 * sig[i]) {
      std::snprintf(line, sizeof line, "%s: error %g %s, bound %g, sigma %g", calib_param_names()[i], e,
                    u.unit, bound, sg);
      c.failures.push_back(line);
    }
  }
  return c;
}

}  // namespace rinscal::test
