#pragma once
// rinscal-imu-csv 1 (docs/formats.md): the exchange format for IMU data.

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "rinscal/io/log/imu_log.h"

namespace rinscal {

// The first line of every version; version 1 is "# rinscal-imu-csv 1".
inline constexpr char kImuCsvMagicPrefix[] = "# rinscal-imu-csv ";

// Streams a file row by row through a bounded line buffer (lines up to 1 MiB),
// so only the block being read is in memory. Errors are LogError "FILE:LINE:
// ..." naming the field at fault. With "quantity=rate" the rate columns (rad/s,
// m/s^2) are turned into increments over the nominal interval 1/rate_hz.
class ImuCsvReader {
 public:
  // Opens the file and reads the metadata up to the header row.
  explicit ImuCsvReader(const std::string& filename);
  ~ImuCsvReader();
  ImuCsvReader(const ImuCsvReader&) = delete;
  ImuCsvReader& operator=(const ImuCsvReader&) = delete;

  const LogHeader& header() const;
  // Replaces samples with the next rows (1 to max_samples); false at the end
  // of the file, samples then empty.
  bool next_block(std::vector<ImuSample>& samples, std::size_t max_samples);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads a whole file (through LogReader). Gaps in the sample times are not
// errors: they go to ImuLog::gaps and one line of ImuLog::warnings.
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
  std::string filename_;
  LogHeader header_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

}  // namespace rinscal
