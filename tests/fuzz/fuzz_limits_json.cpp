// Fuzz target: the acceptance module's readers, limits_from_json and
// acceptance_from_json (a stored rinscal-acceptance/1 with its noise and model
// check, as a reopened session reads it). Every input must parse or end in
// their documented errors (a LimitsError naming the field; std::runtime_error
// for text that is not a JSON object), never in a crash, a leak or another
// exception.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "rinscal/calibration/acceptance.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)rinscal::limits_from_json(text);
  } catch (const rinscal::LimitsError&) {
  }
  try {
    (void)rinscal::acceptance_from_json(text);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
