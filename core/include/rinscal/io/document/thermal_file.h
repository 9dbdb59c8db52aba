#pragma once
// A unit's thermal fit as JSON "rinscal-thermal/1" (docs/formats.md): the
// model (p(T_ref), c1, c2 and their sigma, each shaped like a
// rinscal-params/1 object; the order and the coefficients' correlations per
// parameter) and how it was fitted (the sessions, their residuals, the
// outliers, the hysteresis).

#include <stdexcept>
#include <string>

#include "rinscal/calibration/thermal_fit.h"

namespace rinscal {

// Errors name the field: "sessions[2].temperature_c: expected a number",
// "per_c.gyro.bias_dph: missing"; load_thermal prefixes the file name.
class ThermalFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Numbers in user units are the shortest decimal that converts back to the
// same SI double (as rinscal-params/1), the others the shortest that reads
// back as the same double: to_json(from_json(text)) gives the numbers of
// text, from_json(to_json(fit)) gives fit (to 1 ulp where no decimal in the
// user unit maps to an SI double). NaN (a parameter not in the model, a
// test not tried) is null.
std::string thermal_to_json(const ThermalFit& fit);
ThermalFit thermal_from_json(const std::string& text);

ThermalFit load_thermal(const std::string& filename);
void save_thermal(const ThermalFit& fit, const std::string& filename);

}  // namespace rinscal
