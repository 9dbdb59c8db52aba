#pragma once
// rinscal-imu-csv 1 (DESIGN.md §7, docs/formats.md): the exchange format for IMU data.

#include <cstdio>
#include <string>

#include "rinscal/imu_log.h"

namespace rinscal {

// Reads a whole file. Throws LogError "FILE:LINE: ..." naming the field at
// fault. Gaps in the sample times are not errors: they go to ImuLog::gaps and
// one line of ImuLog::warnings. With "quantity=rate" the rate columns (rad/s,
// m/s^2) are turned into increments over the nominal interval 1/rate_hz.
ImuLog read_imu_csv(const std::string& filename);

// Writes the log in increments (pulses are scaled by the nominal factors), with
// shortest round-trip decimals so that reading it back gives the same doubles.
void write_imu_csv(const ImuLog& log, const std::string& filename);

// Streaming writer: a recorder or the simulator appends samples as they come.
class ImuCsvWriter {
 public:
  // Creates (truncates) the file and writes the metadata and header row.
  ImuCsvWriter(const std::string& filename, const LogHeader& header);
  ~ImuCsvWriter();  // closes; errors are lost, call close() to see them
  ImuCsvWriter(const ImuCsvWriter&) = delete;
  ImuCsvWriter& operator=(const ImuCsvWriter&) = delete;

  void append(const ImuSample& sample);
  void close();  // flushes and closes; throws LogError when the data did not reach the file

 private:
  void flush_buffer();

  std::string filename_;
  LogHeader header_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

}  // namespace rinscal
