#pragma once
// The gimbal log RINScal writes (rinscal --batch --save-gimbal-log): a header
// row "t_s,outer_deg,inner_deg", then a row per sample, the encoder angles on
// the IMU log's clock. Read back with the import profile section
//   "gimbal_log": {"delimiter": ",", "skip_lines": 1, "time": {"column": 1, "unit": "s"},
//                  "outer": "+2", "inner": "+3", "unit": "deg"}
// (docs/formats.md), e.g. beside an IMR log, which has no angles.

#include <cstdio>
#include <string>

#include "rinscal/io/log/imu_log.h"

namespace rinscal {

class GimbalLogWriter {
 public:
  // Creates (truncates) the file and writes the header row.
  explicit GimbalLogWriter(const std::string& filename);
  ~GimbalLogWriter();  // closes; errors are lost, call close() to see them
  GimbalLogWriter(const GimbalLogWriter&) = delete;
  GimbalLogWriter& operator=(const GimbalLogWriter&) = delete;

  // LogError when the sample has no encoder angles.
  void append(const ImuSample& sample);
  void close();  // flushes and closes; throws LogError when the data did not reach the file

 private:
  std::string filename_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

}  // namespace rinscal
