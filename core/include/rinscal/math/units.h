#pragma once
// Unit helpers: SI inside core, user units at the edges (docs/design.md §3).
// to_si: units::deg_per_h(0.01) is 0.01 deg/h in rad/s.
// from_si: units::to_deg_per_h(w) is w (rad/s) in deg/h.

#include <cmath>

namespace rinscal::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kG0 = 9.80665;  // m/s^2, the "g" of ug and ug/g^2
inline constexpr double kDeg = kPi / 180.0;
inline constexpr double kArcsec = kDeg / 3600.0;
inline constexpr double kHour = 3600.0;

constexpr double deg(double x) { return x * kDeg; }
constexpr double to_deg(double rad) { return rad / kDeg; }
constexpr double arcsec(double x) { return x * kArcsec; }
constexpr double to_arcsec(double rad) { return rad / kArcsec; }
constexpr double arcmin(double x) { return x * kArcsec * 60.0; }
constexpr double deg_per_h(double x) { return x * kDeg / kHour; }
constexpr double to_deg_per_h(double rad_per_s) { return rad_per_s * kHour / kDeg; }
constexpr double deg_per_s(double x) { return x * kDeg; }
constexpr double to_deg_per_s(double rad_per_s) { return rad_per_s / kDeg; }
// Angle random walk: deg/sqrt(h) to rad/sqrt(s).
inline double deg_per_sqrt_h(double x) { return x * kDeg / std::sqrt(kHour); }
inline double to_deg_per_sqrt_h(double rad_per_sqrt_s) { return rad_per_sqrt_s * std::sqrt(kHour) / kDeg; }
constexpr double ug(double x) { return x * 1e-6 * kG0; }
constexpr double to_ug(double m_per_s2) { return m_per_s2 / (1e-6 * kG0); }
// Bias random walks: deg/h and ug per sqrt(h) to rad/s and m/s^2 per sqrt(s),
// sqrt(3600 s) = 60 sqrt(s).
constexpr double deg_per_h_per_sqrt_h(double x) { return deg_per_h(x) / 60.0; }
constexpr double to_deg_per_h_per_sqrt_h(double si) { return to_deg_per_h(si) * 60.0; }
constexpr double ug_per_sqrt_h(double x) { return ug(x) / 60.0; }
constexpr double to_ug_per_sqrt_h(double si) { return to_ug(si) * 60.0; }
// Velocity random walk: ug/sqrt(Hz) to m/s^2/sqrt(Hz) = m/s/sqrt(s).
constexpr double ug_per_sqrt_hz(double x) { return ug(x); }
constexpr double to_ug_per_sqrt_hz(double m_per_s2_per_sqrt_hz) { return to_ug(m_per_s2_per_sqrt_hz); }
constexpr double ppm(double x) { return x * 1e-6; }
constexpr double to_ppm(double ratio) { return ratio * 1e6; }
// Quadratic coefficient: ug/g^2 to 1/(m/s^2), so Ka2 * f^2 is in m/s^2.
constexpr double ug_per_g2(double x) { return x * 1e-6 / kG0; }
constexpr double to_ug_per_g2(double si) { return si * kG0 / 1e-6; }
constexpr double mm(double x) { return x * 1e-3; }
constexpr double to_mm(double m) { return m * 1e3; }
// Times: ms and us to s.
constexpr double ms(double x) { return x * 1e-3; }
constexpr double us(double x) { return x * 1e-6; }
constexpr double to_us(double s) { return s * 1e6; }
// The international nautical mile, and the navigation drift in nmi/h.
inline constexpr double kNauticalMile = 1852.0;  // m
constexpr double to_nmi(double m) { return m / kNauticalMile; }
constexpr double nmi_per_h(double x) { return x * kNauticalMile / kHour; }
constexpr double to_nmi_per_h(double m_per_s) { return m_per_s * kHour / kNauticalMile; }

}  // namespace rinscal::units
