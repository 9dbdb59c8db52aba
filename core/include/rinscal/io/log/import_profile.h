#pragma once
// Import profiles, "rinscal-import/1" (docs/formats.md): how the log a unit
// writes maps onto IMU samples. A text log's delimiter, decimal mark, time
// column, the signed column and unit of every IMU axis, the gimbal encoder
// columns, the site; the layout of a separate gimbal log. A NovAtel IMR log
// carries its own layout, so its profile gives only the site, the serial and
// the gimbal log. A profile never names a file.

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rinscal/nav/earth.h"

namespace rinscal {

// Errors name the profile and the field:
// "lab.json: gyro.unit: expected rad/s, deg/s or deg/h for kind rate, not \"dps\"".
class ImportProfileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A column of the file (from 1) and the sign it carries: "-4" is column 4 negated.
struct SignedColumn {
  std::size_t column = 0;
  double sign = 1.0;
  std::string field;  // the profile field it came from ("gyro.y"), for messages
};

// How a text file is cut into fields.
struct TextLayout {
  bool whitespace = false;  // fields separated by runs of blanks and tabs
  char delimiter = ',';     // otherwise this character
  char decimal = '.';       // '.' or ','
  std::size_t skip_lines = 0;
};

// Time of a row: the column's value times s_per_unit (1, 1e-3, 1e-6; for a
// sample counter 1 / rate_hz).
struct TimeColumn {
  std::size_t column = 0;
  double s_per_unit = 1.0;
  bool counter = false;
  std::string unit;      // a column's unit as the profile names it: "s", "ms" or "us"
  double rate_hz = 0.0;  // a counter's rate as the profile gives it
  std::string field;     // "time" or "gimbal_log.time"
};

// Three signed columns for x, y, z of I and their unit.
struct TriadColumns {
  bool rate = false;         // kind "rate": the mean over the interval ending at the stamp
  double si_per_unit = 1.0;  // rad or m/s (increment), rad/s or m/s^2 (rate) per unit
  std::string unit;          // as the profile names it: "deg/s", "pulse"...
  double scale = 0.0;        // unit "pulse": arcsec (gyro) or m/s (accel) per pulse, as given
  std::array<SignedColumn, 3> axes;
};

// The two encoder angles.
struct GimbalColumns {
  double rad_per_unit = 1.0;    // deg, rad, or 2 pi / counts_per_rev
  std::string unit;             // as the profile names it: "deg", "rad" or "counts"
  double counts_per_rev = 0.0;  // unit "counts"
  SignedColumn outer, inner;
};

// The IMU temperature column: degC = (value + offset) * c_per_unit.
struct TemperatureColumn {
  std::size_t column = 0;
  std::string unit;     // as the profile names it: "C", "K" or "F"
  double offset = 0.0;  // in the unit: -273.15 K, -32 F
  double c_per_unit = 1.0;
  std::string field = "temperature.column";
};

// A separate gimbal log: its own text layout and clock, which must be the IMU log's.
struct GimbalLogLayout {
  TextLayout text;
  TimeColumn time;
  GimbalColumns angles;
};

struct ImportProfile {
  std::string source;         // the profile's name in messages (its file name)
  std::string name, comment;  // free text, not read by the reader; kept for write_import_profile
  // The text layout (delimiter, time, gyro, accel...); absent in a profile
  // for NovAtel IMR logs, which carry their own.
  bool has_text_layout = false;
  TextLayout text;
  TimeColumn time;
  TriadColumns gyro, accel;
  std::optional<GimbalColumns> gimbal;  // encoder columns in the IMU log
  std::optional<TemperatureColumn> temperature;
  double rate_hz = 0.0;  // nominal output rate; 0 in an IMR profile (the file has it)
  Site site;
  std::string unit_serial;
  std::optional<GimbalLogLayout> gimbal_log;
};

// Parses a profile; errors (ImportProfileError) are "SOURCE: field: why".
// Refused: a format other than "rinscal-import/1", unknown fields, units or
// kinds, a column that is not a signed whole number from 1 ("+5", "-4"), a
// column used twice in one file, a text layout without time, gyro or accel.
ImportProfile parse_import_profile(const std::string& text, const std::string& source_name);
ImportProfile load_import_profile(const std::string& filename);

// The profile as rinscal-import/1 JSON, from its words (unit names, scales,
// signed columns, the counter's rate, the site in degrees), not from the
// factors the parser derives: parse_import_profile(write_import_profile(p))
// is p for a parsed p. A profile filled in word by word (the GUI's import
// form) is checked and completed by parsing what this writes; the writer
// itself checks nothing.
std::string write_import_profile(const ImportProfile& profile);
// Creates (truncates) the file; ImportProfileError "FILE: why" when it cannot be written.
void save_import_profile(const ImportProfile& profile, const std::string& filename);

// The unit names a profile field accepts, in the parser's order (for a
// form's choices): the time column, a gyro or accelerometer of a kind, the
// encoder angles, the temperature.
enum class ImportUnits { Time, GyroRate, GyroIncrement, AccelRate, AccelIncrement, Angle, Temperature };
std::vector<std::string> import_unit_names(ImportUnits which);

}  // namespace rinscal
