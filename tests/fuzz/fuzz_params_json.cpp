// Fuzz target: params_from_json. Every input must parse or end in a ParamsError naming the
// field, never in a crash, a leak or another exception.
#include <cstdint>
#include <string>

#include "rinscal/io/document/params_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)rinscal::params_from_json(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const rinscal::ParamsError&) {
  }
  return 0;
}
