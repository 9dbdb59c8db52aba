#pragma once
// The calibration settings file "rinscal-settings/1" (docs/formats.md): what
// the calibration panel edits (sensor noise, a-priori sigmas, measurement
// noise and rate, covariance rate, scheme), in user units. Every section and
// field is optional: a file is read over a base and changes what it names.

#include <stdexcept>
#include <string>

#include "rinscal/calibration/calibrator.h"

namespace rinscal {

// Errors name the source and the field, as in
// "cal.json: noise.gyro_arw_deg_sqrt_h: expected a number >= 0 (deg/sqrt(h))".
class SettingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadedSettings {
  CalibrationSettings settings;
  // The noise fields the file gave, so that the caller can rank them:
  // explicit settings > the unit's declaration > identified from the data > defaults.
  bool sets_gyro_arw = false;
  bool sets_accel_vrw = false;
  bool sets_gyro_quantum = false;
  bool sets_accel_quantum = false;
};

// `text` read over `base`; errors are prefixed with `source_name` (a file
// name, or what the text is). Refused: a format other than
// "rinscal-settings/1", unknown fields at any level, negative noise or prior
// sigmas, rates and measurement sigmas that are not positive, rounds < 1.
LoadedSettings parse_settings(const std::string& text, const std::string& source_name,
                              CalibrationSettings base);
LoadedSettings load_settings(const std::string& filename, CalibrationSettings base);

// Every field of the format, each number the shortest decimal in user units
// that reads back as the same SI double (as in rinscal-params/1), so that
// parse_settings(settings_file_json(s), ..., s) gives s back.
std::string settings_file_json(const CalibrationSettings& settings);

}  // namespace rinscal
