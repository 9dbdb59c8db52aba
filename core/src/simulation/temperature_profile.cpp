#include "rinscal/simulation/temperature_profile.h"

#include <cmath>
#include <limits>

namespace rinscal {

TemperatureProfile TemperatureProfile::constant(double c) {
  TemperatureProfile p;
  p.kind = Kind::Constant;
  p.start_c = p.end_c = c;
  return p;
}

TemperatureProfile TemperatureProfile::ramp(double start_c, double end_c, double start_s, double end_s) {
  TemperatureProfile p;
  p.kind = Kind::Ramp;
  p.start_c = start_c;
  p.end_c = end_c;
  p.start_s = start_s;
  p.end_s = end_s;
  return p;
}

TemperatureProfile TemperatureProfile::warm_up(double start_c, double end_c, double tau_s) {
  TemperatureProfile p;
  p.kind = Kind::WarmUp;
  p.start_c = start_c;
  p.end_c = end_c;
  p.tau_s = tau_s;
  return p;
}

double TemperatureProfile::temperature_c(double t_s) const {
  switch (kind) {
    case Kind::None:
      break;
    case Kind::Constant:
      return start_c;
    case Kind::Ramp:
      if (t_s <= start_s) return start_c;
      if (t_s >= end_s) return end_c;
      return start_c + (end_c - start_c) * ((t_s - start_s) / (end_s - start_s));
    case Kind::WarmUp:
      // Before power-on (an early accelerometer's interval) the unit is at start_c.
      return t_s <= 0.0 ? start_c : end_c + (start_c - end_c) * std::exp(-t_s / tau_s);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double TemperatureProfile::rate_c_per_s(double t_s) const {
  switch (kind) {
    case Kind::None:
    case Kind::Constant:
      break;
    case Kind::Ramp:
      return t_s >= start_s && t_s < end_s ? (end_c - start_c) / (end_s - start_s) : 0.0;
    case Kind::WarmUp:
      return t_s < 0.0 ? 0.0 : -(start_c - end_c) / tau_s * std::exp(-t_s / tau_s);
  }
  return 0.0;
}

std::vector<double> TemperatureProfile::corners() const {
  std::vector<double> c;
  if (kind == Kind::Ramp) {
    c = {start_s, end_s};
  } else if (kind == Kind::WarmUp) {
    c.push_back(0.0);  // where the settling starts
  }
  return c;
}

}  // namespace rinscal
