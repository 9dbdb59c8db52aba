// Fuzz target: parse_import_profile. Every input must parse or end in an
// ImportProfileError naming the field, never in a crash, a leak or another exception.
#include <cstdint>
#include <string>

#include "rinscal/io/log/import_profile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rinscal::parse_import_profile(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const rinscal::ImportProfileError&) {
  }
  return 0;
}
