#pragma once
// The IMU's temperature and how the calibration parameters follow it
// (docs/filter.md, "Temperature").

#include <cstddef>
#include <limits>

#include "rinscal/nav/imu.h"

namespace rinscal {

// How the parameters follow the temperature T (degC) about a reference T_ref:
//   p(T) = p(T_ref) + c1 (T - T_ref) + c2 (T - T_ref)^2
// per parameter (SI per degC and per degC^2), and a gyro bias that also
// follows the rate of change, b_g += k dT/dt (rad/s per degC/s: the Shupe
// effect of a fibre coil with a temperature gradient). The same coefficients
// are a simulated unit's truth (rinscal-scenario/1) and a fitted thermal
// model's (rinscal-thermal/1).
struct ThermalCoefficients {
  double reference_c = 20.0;
  ImuErrors per_c, per_c2;
  Vec3 gyro_bias_per_c_per_s = Vec3::Zero();

  bool is_zero() const;
  // The parameters at T, with p(T_ref) = at_reference; the dT/dt term is not
  // in it (it needs the rate: gyro_bias_per_c_per_s * dT/dt).
  ImuErrors at(const ImuErrors& at_reference, double temperature_c) const;
};

// A session's temperature, from the samples that carry one.
struct SessionTemperature {
  std::size_t samples = 0;  // samples with a reading; 0: the log has no temperature
  double mean_c = std::numeric_limits<double>::quiet_NaN();
  double min_c = std::numeric_limits<double>::quiet_NaN();
  double max_c = std::numeric_limits<double>::quiet_NaN();
  // The least-squares slope of temperature against time (degC/h): positive
  // while the unit heats.
  double rate_c_per_h = std::numeric_limits<double>::quiet_NaN();

  bool known() const { return samples > 0; }
  double span_c() const { return max_c - min_c; }
};

// Builds a SessionTemperature sample by sample (a calibration reads its data
// once, as a stream). Samples without a reading (NaN) are skipped.
class SessionTemperatureAccumulator {
 public:
  void add(double t_s, double temperature_c);
  SessionTemperature result() const;

 private:
  std::size_t n_ = 0;
  // Sums about the first sample's time and temperature, so that the slope's
  // sums do not cancel over a long session.
  double t0_ = 0.0, temp0_ = 0.0;
  double st_ = 0.0, sy_ = 0.0, stt_ = 0.0, sty_ = 0.0;
  double min_ = 0.0, max_ = 0.0;
};

}  // namespace rinscal
