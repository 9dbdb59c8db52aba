// Fuzz target: thermal_compensation_from_text, which reads both versions of
// the compensation file (version 1 through compensation_from_text). Every
// input must parse or end in a CompensationError naming the line or key,
// never in a crash, a leak or another exception; a parsed one is applied
// at a few temperatures (its table searched, its matrices inverted).
#include <cstdint>
#include <string>

#include "rinscal/io/document/compensation_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rinscal::ThermalCompensation c = rinscal::thermal_compensation_from_text(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.comp");
    for (const double t : {-40.0, c.reference_c, 85.0}) (void)c.at(t);
  } catch (const rinscal::CompensationError&) {
  }
  return 0;
}
