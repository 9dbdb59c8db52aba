#pragma once
// The station record "rinscal-station/1" (docs/formats.md): the gimbal or
// turntable a station calibrates on, its encoder resolution and its
// calibration certificate. The window's station settings and --station-file
// give it; every session archives it, so that the audit chain names the stand
// behind a result and whether its certificate was valid on the session's date.

#include <stdexcept>
#include <string>

namespace rinscal {

// Errors name the field, as in "certificate.due: not a date (YYYY-MM-DD)";
// load_station prefixes the file name.
class StationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StationRecord {
  struct Stand {
    std::string make, model, serial;
  } gimbal;
  double encoder_resolution_arcsec = 0.0;
  // Dates are "YYYY-MM-DD" (calendar dates, checked), so that they compare as text.
  struct Certificate {
    std::string number, issued, due;
  } certificate;
  bool operator==(const StationRecord& o) const;
};

// Requires "format": "rinscal-station/1" and every field: the gimbal's make,
// model and serial (non-empty), an encoder resolution > 0 and a certificate
// number, issued and due dates with issued <= due. Unknown fields are refused
// ("comment" aside), as in every RINScal document.
StationRecord station_from_json(const std::string& text);
StationRecord load_station(const std::string& filename);
// The record as the format, fields in the documented order; station_from_json
// reads it back equal.
std::string station_to_json(const StationRecord& station);

// Whether text is a calendar date "YYYY-MM-DD" (2026-02-29 is not).
bool is_iso_date(const std::string& text);

// The certificate on a date (YYYY-MM-DD): valid from its issue to its due
// date, both included; overdue after the due date; not yet issued before.
enum class CertificateState { Valid, Overdue, NotYetIssued };
CertificateState certificate_state(const StationRecord& station, const std::string& date);
// "valid on 2026-12-24 (due 2027-06-30)", "overdue on 2026-12-24 (due 2026-06-30)",
// "not yet issued on 2026-12-24 (issued 2027-01-05)".
std::string certificate_state_text(const StationRecord& station, const std::string& date);

}  // namespace rinscal
