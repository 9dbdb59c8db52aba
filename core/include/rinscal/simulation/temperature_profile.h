#pragma once
// The simulated unit's temperature over a session (rinscal-scenario/1
// "temperature", docs/formats.md): what its samples carry, and the T at
// which the scenario's thermal truth evaluates the parameters.

#include <vector>

namespace rinscal {

struct TemperatureProfile {
  enum class Kind {
    None,      // no temperature: the samples carry none (NaN)
    Constant,  // start_c throughout
    // start_c until start_s, linear to end_c at end_s, end_c after it.
    Ramp,
    // end_c + (start_c - end_c) exp(-t / tau_s) from t = 0: a unit settling
    // after power-on or a chamber step.
    WarmUp,
  };
  Kind kind = Kind::None;
  double start_c = 0.0, end_c = 0.0;
  double start_s = 0.0, end_s = 0.0;  // Ramp, start_s < end_s
  double tau_s = 0.0;                 // WarmUp, > 0

  static TemperatureProfile constant(double c);
  static TemperatureProfile ramp(double start_c, double end_c, double start_s, double end_s);
  static TemperatureProfile warm_up(double start_c, double end_c, double tau_s);

  bool known() const { return kind != Kind::None; }
  // degC at t (s); NaN when the profile is None.
  double temperature_c(double t_s) const;
  // dT/dt in degC/s at t (a ramp's at its corners: the one after).
  double rate_c_per_s(double t_s) const;
  // T(t1) - T(t0): the exact integral of dT/dt, which is what the gyro's
  // dT/dt term adds to an angle increment (times its coefficient).
  double change_c(double t0_s, double t1_s) const { return temperature_c(t1_s) - temperature_c(t0_s); }
  // Where T(t) is not smooth (a ramp's corners, a warm-up's start at 0), in
  // order: a quadrature must split there to stay exact.
  std::vector<double> corners() const;
};

}  // namespace rinscal
