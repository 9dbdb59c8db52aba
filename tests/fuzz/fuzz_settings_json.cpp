// Fuzz target: parse_settings. Every input must parse or end in a SettingsError naming the
// field, never in a crash, a leak or another exception.
#include <cstdint>
#include <string>

#include "rinscal/io/document/settings_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rinscal::parse_settings(std::string(reinterpret_cast<const char*>(data), size), "fuzz",
                                  rinscal::CalibrationSettings{});
  } catch (const rinscal::SettingsError&) {
  }
  return 0;
}
