#pragma once
// A log in a unit's own layout, for the tests that import it (core's
// test_import, the GUI's import dialog): rates in deg/s and g, time in ms,
// permuted and negated axes, ';' between fields, decimal comma, three header
// lines. Its profile:
//   "delimiter": ";", "decimal": ",", "skip_lines": 3, "time": {"column": 1, "unit": "ms"},
//   "gyro":  {"kind": "rate", "unit": "deg/s", "x": "+5", "y": "-4", "z": "+6"},
//   "accel": {"kind": "rate", "unit": "g",     "x": "+8", "y": "-7", "z": "+9"},
//   "gimbal": {"unit": "deg", "outer": "+10", "inner": "+11"}

#include <cstdio>
#include <string>

#include "rinscal/io/log/imu_log.h"
#include "rinscal/math/units.h"

namespace rinscal::test {

inline std::string with_comma(std::string s) {
  for (char& c : s)
    if (c == '.') c = ',';
  return s;
}

inline std::string num(double x, const char* fmt = "%.17g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

// Rates are the increment over the interval since the previous stamp (the
// nominal one for the first), as the reader takes them.
inline std::string rate_layout(const ImuLog& log) {
  std::string out =
      "Unit RINS-0042 export\ntime_ms;n;temp;gyro_b;gyro_a;gyro_c;acc_b;acc_a;acc_c;outer;inner\n---\n";
  double prev = log.samples.front().t_s - 1.0 / log.header.rate_hz;
  for (const ImuSample& s : log.samples) {
    const double dt = s.t_s - prev;
    prev = s.t_s;
    const Vec3 w = s.dtheta_rad / dt / units::kDeg, f = s.dv_m_s / dt / units::kG0;
    out += with_comma(num(s.t_s * 1e3) + ";" + std::to_string(&s - log.samples.data()) + ";21.5;" +
                      num(-w.y()) + ";" + num(w.x()) + ";" + num(w.z()) + ";" + num(-f.y()) + ";" +
                      num(f.x()) + ";" + num(f.z()) + ";" + num(units::to_deg(s.outer_rad)) + ";" +
                      num(units::to_deg(s.inner_rad))) +
           "\n";
    if (&s == &log.samples[log.samples.size() / 2]) out += "# a comment line among the data\n";
  }
  return out;
}

}  // namespace rinscal::test
