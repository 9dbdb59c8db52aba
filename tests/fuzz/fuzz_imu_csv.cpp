// Fuzz target: the imu csv reader. Every input must end in a LogError
// naming the file (or a log), never in a crash, a leak or another exception.
#include <cstdint>

#include "fuzz_input_file.h"
#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/imu_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = fuzz_input_file(data, size, ".csv");
  try {
    const rinscal::ImuLog log = rinscal::read_imu_csv(file);
    (void)log;
  } catch (const rinscal::LogError&) {
  }
  std::remove(file.c_str());
  return 0;
}
