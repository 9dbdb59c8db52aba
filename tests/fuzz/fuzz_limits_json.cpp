// Fuzz target: limits_from_json. Every input must parse or end in a LimitsError naming the
// field, never in a crash, a leak or another exception.
#include <cstdint>
#include <string>

#include "rinscal/calibration/acceptance.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rinscal::limits_from_json(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const rinscal::LimitsError&) {
  }
  return 0;
}
