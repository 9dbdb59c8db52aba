// Fuzz target: thermal_from_json. Every input must parse or end in a ThermalFileError naming the
// field, never in a crash, a leak or another exception.
#include <cstdint>
#include <string>

#include "rinscal/io/document/thermal_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rinscal::thermal_from_json(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const rinscal::ThermalFileError&) {
  }
  return 0;
}
