#include "rinscal/calibration/model_check.h"

#include <cmath>
#include <cstdio>

#include "rinscal/math/units.h"

namespace rinscal {

FilterSettings extended_model(const FilterSettings& fs) {
  FilterSettings x = fs;
  x.estimate_accel_delay = true;
  x.estimate_bias_drift = true;
  if (!fs.drifts()) {
    x.gyro_bias_drift_rad_s_sqrt_s = kCheckDriftScale * default_gyro_bias_drift_rad_s_sqrt_s();
    x.accel_bias_drift_m_s2_sqrt_s = kCheckDriftScale * default_accel_bias_drift_m_s2_sqrt_s();
  }
  return x;
}

int bias_parameter(int k) { return (k < 3 ? idx::GYRO_BIAS : idx::ACCEL_BIAS - 3) - idx::CALIB + k; }

ModelCheck check_model(const FilterSettings& fs, const ImuErrors& estimate, const ImuErrors& sigma,
                       const ImuErrors& extended_estimate, const ImuErrors& extended_sigma) {
  ModelCheck c;
  c.delay_tested = !fs.estimate_accel_delay && extended_sigma.accel_delay_s > 0.0;
  c.drift_tested = !fs.drifts();
  c.made = c.delay_tested || c.drift_tested;
  if (c.delay_tested) {
    c.delay_s = extended_estimate.accel_delay_s;
    c.delay_z = (c.delay_s - estimate.accel_delay_s) / extended_sigma.accel_delay_s;
  }
  if (c.drift_tested) {
    const CalibVector e = estimate.to_vector(), s = sigma.to_vector(), xe = extended_estimate.to_vector(),
                      xs = extended_sigma.to_vector();
    for (int k = 0; k < 6; ++k) {
      const int i = bias_parameter(k);
      // The difference's variance, floored at a tenth of the extended one:
      // the two sigmas come from different passes (calibrator.h), so their
      // difference can come out near zero where the drift adds little.
      const double var = std::max(xs[i] * xs[i] - s[i] * s[i], 0.1 * xs[i] * xs[i]);
      c.drift_difference[k] = xe[i] - e[i];
      c.drift_z[k] = c.drift_difference[k] / std::sqrt(var);
      c.drift_chi2 += c.drift_z[k] * c.drift_z[k];
      if (c.drift_worst < 0 || std::abs(c.drift_z[k]) > std::abs(c.drift_z[c.drift_worst])) c.drift_worst = k;
    }
  }
  if (c.delay_failed()) {
    c.passed = false;
    char text[200];
    std::snprintf(text, sizeof text,
                  "the data show an accelerometer delay of %.1f us (%.1f sigma, bound %.0f) that the model "
                  "leaves out (model.accel_delay \"off\")",
                  units::to_us(c.delay_s), std::abs(c.delay_z), kMaxDelayZ);
    c.reason = text;
  } else if (c.drift_failed()) {
    const int i = bias_parameter(c.drift_worst);
    const ParamUnit& u = calib_param_units()[i];
    c.passed = false;
    char text[240];
    std::snprintf(
        text, sizeof text,
        "the biases drift during the session: chi2 %.1f over the six biases (bound %.1f); %s at the "
        "end differs from the constant-bias estimate by %.3g %s (%.1f sigma)",
        c.drift_chi2, kMaxDriftChi2, calib_param_names()[i],
        c.drift_difference[c.drift_worst] / u.si_per_unit, u.unit, std::abs(c.drift_z[c.drift_worst]));
    c.reason = text;
  }
  return c;
}

std::string model_check_summary(const ModelCheck& c) {
  if (!c.made) return "not made: the model estimates the accelerometer delay and the bias drift";
  if (!c.passed) return "FAILED: " + c.reason;
  char text[200];
  int n = std::snprintf(text, sizeof text, "passed:");
  if (c.drift_tested)
    n += std::snprintf(text + n, sizeof text - n, " bias drift chi2 %.1f (bound %.1f)%s", c.drift_chi2,
                       kMaxDriftChi2, c.drift_found ? ", found: the biases estimated as random walks" : "");
  if (c.delay_tested)
    std::snprintf(text + n, sizeof text - n, "%s accelerometer delay %.1f us, %.1f sigma (bound %.0f)",
                  c.drift_tested ? ";" : "", units::to_us(c.delay_s), std::abs(c.delay_z), kMaxDelayZ);
  return text;
}

}  // namespace rinscal
