// Fuzz target: path_from_json. Every input must parse or end in a PathError naming the
// field, never in a crash, a leak or another exception.
#include <cstdint>
#include <string>

#include "rinscal/gimbal/path.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rinscal::path_from_json(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const rinscal::PathError&) {
  }
  return 0;
}
