// Fuzz target: station_from_json (rinscal-station/1, --station-file and the
// window's station settings). Every input must parse or end in a
// StationError naming the field, never in a crash, a leak or another
// exception; a record that parses is written back (station_to_json) and reads
// back equal, and its certificate can be judged on any date.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "rinscal/io/document/station_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rinscal::StationRecord s = rinscal::station_from_json(text);
    if (!(rinscal::station_from_json(rinscal::station_to_json(s)) == s)) std::abort();
    (void)rinscal::certificate_state_text(s, s.certificate.due);
  } catch (const rinscal::StationError&) {
  }
  return 0;
}
