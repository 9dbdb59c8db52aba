// Fuzz target: the NovAtel IMR reader (through LogReader and an import
// profile, as rinscal reads it). Every input must end in a LogError naming
// the file, never in a crash, a leak or another exception.
#include <cstdint>

#include "fuzz_input_file.h"
#include "rinscal/io/log/imu_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rinscal::LogImport import{
      rinscal::parse_import_profile(
          R"({"format": "rinscal-import/1", "site": {"latitude_deg": 39.7, "longitude_deg": 116.3, "height_m": 50}})",
          "fuzz.json"),
      ""};
  const std::string file = fuzz_input_file(data, size, ".imr");
  try {
    const rinscal::ImuLog log = rinscal::read_log(file, import);
    (void)log;
  } catch (const rinscal::LogError&) {
  } catch (const rinscal::ImportProfileError&) {  // a text log where an IMR log was expected
  }
  std::remove(file.c_str());
  return 0;
}
