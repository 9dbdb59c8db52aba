// Fuzz target: the native log reader. Every input must end in a LogError
// naming the file (or a log), never in a crash, a leak or another exception.
#include <cstdint>

#include "fuzz_input_file.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/log/native_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = fuzz_input_file(data, size, ".rlog");
  try {
    const rinscal::ImuLog log = rinscal::read_native_log(file);
    (void)log;
  } catch (const rinscal::LogError&) {
  }
  std::remove(file.c_str());
  return 0;
}
