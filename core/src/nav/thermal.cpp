#include "rinscal/nav/thermal.h"

#include <algorithm>
#include <cmath>

namespace rinscal {

bool ThermalCoefficients::is_zero() const {
  return per_c == ImuErrors{} && per_c2 == ImuErrors{} && gyro_bias_per_c_per_s.isZero(0.0);
}

ImuErrors ThermalCoefficients::at(const ImuErrors& at_reference, double temperature_c) const {
  const double d = temperature_c - reference_c;
  ImuErrors e =
      ImuErrors::from_vector(at_reference.to_vector() + d * per_c.to_vector() + d * d * per_c2.to_vector());
  e.accel_delay_s = at_reference.accel_delay_s + d * per_c.accel_delay_s + d * d * per_c2.accel_delay_s;
  return e;
}

void SessionTemperatureAccumulator::add(double t_s, double temperature_c) {
  if (std::isnan(temperature_c)) return;
  if (n_ == 0) {
    t0_ = t_s;
    temp0_ = temperature_c;
    min_ = max_ = temperature_c;
  }
  const double t = t_s - t0_, y = temperature_c - temp0_;
  ++n_;
  st_ += t;
  sy_ += y;
  stt_ += t * t;
  sty_ += t * y;
  min_ = std::min(min_, temperature_c);
  max_ = std::max(max_, temperature_c);
}

SessionTemperature SessionTemperatureAccumulator::result() const {
  SessionTemperature s;
  s.samples = n_;
  if (n_ == 0) return s;
  const double n = static_cast<double>(n_);
  s.mean_c = temp0_ + sy_ / n;
  s.min_c = min_;
  s.max_c = max_;
  const double var_t = stt_ - st_ * st_ / n;
  s.rate_c_per_h = var_t > 0.0 ? 3600.0 * (sty_ - st_ * sy_ / n) / var_t : 0.0;
  return s;
}

}  // namespace rinscal
