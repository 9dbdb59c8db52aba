#pragma once
// The reader of logs in a unit's own layout (private to core; LogReader is
// its interface): a text log cut into columns by an import profile, or a
// NovAtel IMR file, each turned into IMU samples by the same rules (rates
// into increments over the interval that ends at the stamp, strictly
// increasing time, gimbal angles from the log's columns or from a gimbal log).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "rinscal/io/log/imu_log.h"

namespace rinscal::detail {

class ImportReader {
 public:
  // Opens the log (an IMR file by its magic, else text) and the gimbal log.
  ImportReader(const std::string& filename, const LogImport& import);
  ~ImportReader();
  ImportReader(const ImportReader&) = delete;
  ImportReader& operator=(const ImportReader&) = delete;

  const LogHeader& header() const;
  // Replaces samples with the next 1 to max_samples; false at the end.
  bool next_block(std::vector<ImuSample>& samples, std::size_t max_samples);
  // What was passed over (a torn last IMR record); complete at the end.
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when the file starts with the IMR magic "$IMURAW\0".
bool is_imr_file(const std::string& filename);

}  // namespace rinscal::detail
