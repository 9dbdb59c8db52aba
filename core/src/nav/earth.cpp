#include "rinscal/nav/earth.h"

#include <cmath>

namespace rinscal {

Latitude::Latitude(double latitude_rad)
    : rad(latitude_rad), sin(std::sin(latitude_rad)), cos(std::cos(latitude_rad)) {}

Latitude::Latitude(double latitude_rad, const Latitude& anchor) : rad(latitude_rad) {
  if (!anchor.near(latitude_rad)) {
    sin = std::sin(latitude_rad);
    cos = std::cos(latitude_rad);
    return;
  }
  const double d = latitude_rad - anchor.rad;
  // cos d = 1 - d^2/2 (+ d^4/24 < 4.2e-22), sin d = d (1 - d^2/6) (+ d^5/120 < 1e-27).
  const double d2 = d * d, cd = 1.0 - 0.5 * d2, sd = d * (1.0 - d2 / 6.0);
  sin = anchor.sin * cd + anchor.cos * sd;
  cos = anchor.cos * cd - anchor.sin * sd;
}

double Latitude::meridian_radius() const {
  const double d = 1.0 - wgs84::kE2 * sin * sin;
  return wgs84::kA * (1.0 - wgs84::kE2) / (d * std::sqrt(d));
}

double Latitude::prime_vertical_radius() const { return wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * sin * sin); }

double Latitude::normal_gravity(double h) const {
  using namespace wgs84;
  const double s2 = sin * sin;
  const double g0 = kGammaA * (1.0 + kSomigliana * s2) / std::sqrt(1.0 - kE2 * s2);
  // m = omega^2 a^2 b / GM; free-air series to second order in h/a.
  const double b = kA * (1.0 - kF);
  const double m = kOmegaIe * kOmegaIe * kA * kA * b / kGM;
  return g0 * (1.0 - 2.0 / kA * (1.0 + kF + m - 2.0 * kF * s2) * h + 3.0 / (kA * kA) * h * h);
}

Vec3 Latitude::earth_rate_n() const { return wgs84::kOmegaIe * Vec3(0.0, cos, sin); }

Vec3 Latitude::transport_rate_n(const Vec3& v, double h) const {
  const double rm = meridian_radius() + h, rn = prime_vertical_radius() + h;
  return Vec3(-v.y() / rm, v.x() / rn, v.x() * (sin / cos) / rn);
}

double meridian_radius(double L) { return Latitude(L).meridian_radius(); }

double prime_vertical_radius(double L) { return Latitude(L).prime_vertical_radius(); }

double normal_gravity(double L, double h) { return Latitude(L).normal_gravity(h); }

Vec3 gravity_n(double L, double h) { return Vec3(0.0, 0.0, -normal_gravity(L, h)); }

Vec3 earth_rate_n(double L) { return Latitude(L).earth_rate_n(); }

Vec3 transport_rate_n(const Vec3& v, double L, double h) { return Latitude(L).transport_rate_n(v, h); }

Vec3 ecef_from_site(const Site& s) {
  const double rn = prime_vertical_radius(s.latitude_rad);
  const double cl = std::cos(s.latitude_rad), sl = std::sin(s.latitude_rad);
  return Vec3((rn + s.height_m) * cl * std::cos(s.longitude_rad),
              (rn + s.height_m) * cl * std::sin(s.longitude_rad),
              (rn * (1.0 - wgs84::kE2) + s.height_m) * sl);
}

Site site_from_ecef(const Vec3& r) {
  const double p = std::hypot(r.x(), r.y());
  Site s;
  s.longitude_rad = std::atan2(r.y(), r.x());
  double L = std::atan2(r.z(), p * (1.0 - wgs84::kE2));
  double h = 0.0;
  // Converges to 1e-15 rad in 3-4 steps near the surface; 6 for margin.
  for (int i = 0; i < 6; ++i) {
    const double rn = prime_vertical_radius(L);
    h = p / std::cos(L) - rn;
    L = std::atan2(r.z(), p * (1.0 - wgs84::kE2 * rn / (rn + h)));
  }
  const double rn = prime_vertical_radius(L);
  s.latitude_rad = L;
  s.height_m =
      std::abs(std::cos(L)) > 1e-3 ? p / std::cos(L) - rn : r.z() / std::sin(L) - rn * (1.0 - wgs84::kE2);
  return s;
}

Mat3 dcm_e_n(double L, double lon) {
  const double sl = std::sin(L), cl = std::cos(L), so = std::sin(lon), co = std::cos(lon);
  Mat3 C;
  // Columns: east, north, up in ECEF.
  C << -so, -sl * co, cl * co, co, -sl * so, cl * so, 0.0, cl, sl;
  return C;
}

}  // namespace rinscal
