#pragma once
// WGS-84 Earth model in the ENU navigation frame n (docs/design.md §3, §5).

#include <cmath>

#include "rinscal/math/rotation.h"

namespace rinscal {

namespace wgs84 {
inline constexpr double kA = 6378137.0;                  // semi-major axis (m)
inline constexpr double kF = 1.0 / 298.257223563;        // flattening
inline constexpr double kE2 = kF * (2.0 - kF);           // first eccentricity squared
inline constexpr double kOmegaIe = 7.2921151467e-5;      // Earth rate (rad/s)
inline constexpr double kGammaA = 9.7803253359;          // normal gravity at the equator (m/s^2)
inline constexpr double kSomigliana = 0.00193185265241;  // k in Somigliana's formula
inline constexpr double kGM = 3.986004418e14;            // m^3/s^2
}  // namespace wgs84

// A place on the ellipsoid: geodetic latitude, longitude (rad), height (m).
struct Site {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
  double height_m = 0.0;
};

// A latitude with its sine and cosine, and the terms of the ellipsoid that
// follow from them. The navigation update and the filter's F need several of
// these 100 times a second at one latitude: computed from one sine and
// cosine, they cost a fifth of the trigonometry that each term alone did.
struct Latitude {
  explicit Latitude(double latitude_rad);
  // A latitude within kNearRad of `anchor`, from the anchor's sine and cosine
  // by the sum formulas with the difference's series: sin and cos to
  // rounding (the first terms left out are below 5e-22) at a fraction of
  // their cost. Farther, as above.
  Latitude(double latitude_rad, const Latitude& anchor);
  static constexpr double kNearRad = 1e-5;  // 64 m
  // Within kNearRad of this latitude: the one computed from it by the series.
  bool near(double latitude_rad) const { return std::abs(latitude_rad - rad) <= kNearRad; }
  double rad, sin, cos;
  double meridian_radius() const;        // R_M (m)
  double prime_vertical_radius() const;  // R_N (m)
  double normal_gravity(double height_m) const;
  Vec3 earth_rate_n() const;
  Vec3 transport_rate_n(const Vec3& v_n, double height_m) const;
};

// Meridian (R_M) and prime-vertical (R_N) radii of curvature at latitude L (m).
double meridian_radius(double latitude_rad);
double prime_vertical_radius(double latitude_rad);

// Normal gravity magnitude at latitude and height: Somigliana's closed formula
// with the second-order free-air correction (Titterton & Weston Eq. 3.89, the
// WGS-84 height series of NIMA TR8350.2 Eq. 4-3).
double normal_gravity(double latitude_rad, double height_m);
// Gravity vector in n (ENU): (0, 0, -g).
Vec3 gravity_n(double latitude_rad, double height_m);

// Earth rate in n: w_n_ie = Omega (0, cos L, sin L).
Vec3 earth_rate_n(double latitude_rad);
// Transport rate w_n_en for ground velocity v_n (ENU) at latitude and height.
Vec3 transport_rate_n(const Vec3& v_n, double latitude_rad, double height_m);

// Earth-centred Earth-fixed position of a site, and its inverse (Bowring's
// iteration to full precision).
Vec3 ecef_from_site(const Site& s);
Site site_from_ecef(const Vec3& r_e);
// C_e_n: ENU axes at (lat, lon) expressed in ECEF.
Mat3 dcm_e_n(double latitude_rad, double longitude_rad);

}  // namespace rinscal
