#pragma once
// The thermal fit over a campaign (docs/filter.md "Thermal
// model"): a unit's accepted sessions at several temperatures, each
// parameter fitted as a polynomial in (T - T_ref) by weighted least squares,
// the order chosen per parameter, with each session's residual, the
// outliers and the hysteresis between heating and cooling.

#include <stdexcept>
#include <string>
#include <vector>

#include "rinscal/nav/thermal_model.h"

namespace rinscal {

// One calibration of the campaign: its estimate and 1-sigma, and its
// temperature (the mean is the fit's abscissa; the rate says heating or
// cooling).
struct ThermalSessionInput {
  std::string id;
  SessionTemperature temperature;
  ImuErrors estimate, sigma;
};

enum class ThermalOrder { Auto, Linear, Quadratic };  // --order auto|1|2

struct ThermalFitOptions {
  double reference_c = 20.0;
  ThermalOrder order = ThermalOrder::Auto;
  // A heating and a cooling session this close (degC) compare as the same
  // temperature.
  double hysteresis_tolerance_c = 2.0;
};

// Auto keeps c2 where |c2 / sigma_c2| exceeds this (the chi^2 drop of the
// quadratic term, z^2, above 9).
inline constexpr double kThermalQuadraticZ = 3.0;
// A session's residual beyond this many of its own sigma is an outlier.
inline constexpr double kThermalOutlierZ = 3.0;
// Mean temperatures closer than this (degC) are one plateau: order 1 needs
// two plateaus, order 2 three.
inline constexpr double kThermalPlateauC = 0.5;
// A session whose temperature changes faster than this (degC/h, either
// sign) heats or cools by its own rate; a slower one by its plateau
// against the previous session's.
inline constexpr double kThermalRateCPerH = 1.0;

enum class ThermalDirection { Unknown, Heating, Cooling };
const char* thermal_direction_name(ThermalDirection d);  // "unknown", "heating", "cooling"

struct ThermalFitSession {
  std::string id;
  double temperature_c = 0.0;  // the session's mean
  double rate_c_per_h = 0.0;   // NaN where the session had no rate
  ThermalDirection direction = ThermalDirection::Unknown;
  // (estimate - model at temperature_c) / the session's sigma; NaN where
  // the parameter is not in the model.
  ThermalVector residual_z = ThermalVector::Zero();
};

// How one parameter's fit went, at its chosen order.
struct ThermalParameterFit {
  double chi2 = 0.0;  // sum of (residual / sigma)^2
  int dof = 0;        // sessions - (order + 1)
  // c2 / sigma_c2 of the quadratic fit, the order test; NaN where it was
  // not tried (fewer than three plateaus, or --order 1).
  double quadratic_z = 0.0;
  // sqrt(chi2 / dof): above 1, the coefficient sigmas were scaled by it
  // (the sessions scatter more than their sigmas claim); 0 with dof 0.
  double birge() const;
};

struct ThermalOutlier {
  int session = 0;    // into ThermalFit::sessions
  int parameter = 0;  // 0..30
  double z = 0.0;
};

// A heating and a cooling session within the tolerance: per parameter,
// (heating - cooling) with the model's change between their two
// temperatures taken out, and its z against both sessions' sigmas.
struct ThermalHysteresis {
  int heating = 0, cooling = 0;  // into ThermalFit::sessions
  ThermalVector difference = ThermalVector::Zero();
  ThermalVector z = ThermalVector::Zero();  // NaN where the parameter is not in the model
};

struct ThermalFit {
  ThermalModel model;
  std::vector<ThermalFitSession> sessions;  // in the order given
  std::array<ThermalParameterFit, kNumThermalParams> parameters{};
  std::vector<ThermalOutlier> outliers;  // by session, then parameter
  double hysteresis_tolerance_c = 2.0;
  std::vector<ThermalHysteresis> hysteresis;

  bool operator==(const ThermalFit& o) const;
};

// What the sessions cannot give: one session, one plateau, order 2 asked of
// fewer than three plateaus, a session without a temperature or with a
// negative or non-finite sigma. The message names the session.
class ThermalFitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `sessions` in time order (the order decides heating or cooling where a
// session's own rate does not). A parameter is fitted where every session
// has a sigma > 0 for it; otherwise (the delay of sessions without state
// 39) it is left out of the model, order 0.
ThermalFit fit_thermal(const std::vector<ThermalSessionInput>& sessions,
                       const ThermalFitOptions& options = {});

// The number of plateaus among the sessions' mean temperatures (mean
// temperatures within kThermalPlateauC of the next are one).
int thermal_plateaus(const std::vector<ThermalSessionInput>& sessions);

}  // namespace rinscal
