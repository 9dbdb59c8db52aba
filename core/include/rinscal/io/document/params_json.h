#pragma once
// Parameter sets in JSON "rinscal-params/1" (docs/formats.md):
// SI in ImuErrors, user units in the file (deg/h, ppm, arcsec, ug, ug/g^2, mm).

#include <optional>
#include <stdexcept>
#include <string>

#include "rinscal/nav/imu.h"

namespace rinscal {

// A calibration result or a truth: the values and, when known, their 1-sigma.
struct ParameterSet {
  ImuErrors value;
  std::optional<ImuErrors> sigma;
  bool operator==(const ParameterSet& o) const { return value == o.value && sigma == o.sigma; }
};

// Errors name the field, e.g. "gyro.bias_dph: expected an array of 3 numbers";
// load_params prefixes the file name.
class ParamsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Each number is written as the shortest decimal in user units that converts
// back to the same SI double, so that to_json(from_json(text)) gives the
// numbers of text and from_json(to_json(p)) gives p (both exact except for
// the rare double no decimal maps to, which comes back 1 ulp off).
std::string params_to_json(const ParameterSet& set);
// "timing" (the accelerometer delay, in the value and in "sigma") is
// optional: absent, the delay is 0 and not estimated. Otherwise
// requires "format": "rinscal-params/1", every field, arrays of 3 numbers,
// non-negative sigmas; numbers that overflow a double (1e999) are invalid JSON. Unknown fields inside "gyro",
// "accel" and "sigma" are refused (a typo would otherwise read as a missing value); unknown top-level fields
// (comments, provenance) are ignored.
ParameterSet params_from_json(const std::string& text);

ParameterSet load_params(const std::string& filename);
void save_params(const ParameterSet& set, const std::string& filename);

}  // namespace rinscal
