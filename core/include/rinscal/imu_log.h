#pragma once
// The in-memory IMU log that every reader returns and every writer takes
// (formats in docs/formats.md: rinscal-imu-csv 1 and the native .rlog).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rinscal/earth.h"
#include "rinscal/imu.h"

namespace rinscal {

struct LogHeader {
  double rate_hz = 0.0;  // nominal output rate
  Site site;             // where the log was recorded
  std::string unit_serial;
  // "increments": sample values are rad and m/s. "pulses": raw counts; multiply
  // by the nominal scale factors below for rad and m/s (to_increments()).
  std::string raw_units = "increments";
  Vec3 gyro_nominal_scale = Vec3::Ones();   // rad per pulse (1 for increments)
  Vec3 accel_nominal_scale = Vec3::Ones();  // m/s per pulse (1 for increments)
  bool has_gimbal = false;                  // samples carry gimbal encoder angles
  // Free key/value metadata; keys no reader knows are kept, in file order.
  std::vector<std::pair<std::string, std::string>> metadata;
};

// Samples missing between two consecutive samples.
struct LogGap {
  double after_t_s = 0.0;           // time of the sample before the gap
  double length_s = 0.0;            // time step across the gap
  std::size_t missing_samples = 0;  // nominal samples that should have been there
};

struct ImuLog {
  LogHeader header;
  std::vector<ImuSample> samples;
  std::vector<LogGap> gaps;  // where integration has to restart
  std::vector<std::string> warnings;
};

// Every time step longer than 1.5 nominal intervals (1/rate_hz). The tolerance
// absorbs clock jitter yet catches a single dropped sample (2 intervals).
std::vector<LogGap> find_gaps(const std::vector<ImuSample>& samples, double rate_hz);

// One-line summary of gaps for ImuLog::warnings ("3 gaps, 12 samples missing,
// largest 0.005 s after t = 1.234 s"); empty when there are none.
std::string describe_gaps(const std::vector<LogGap>& gaps);

// A sample in rad and m/s: pulses times the nominal scale factors, or the
// sample unchanged when the header says increments.
ImuSample to_increments(const LogHeader& header, const ImuSample& sample);
// The whole log in increments; the header then says so (scales 1).
void convert_to_increments(ImuLog& log);

// Errors of the log readers and writers. The message always starts with
// "FILE:LINE: " (CSV) or "FILE: byte OFFSET: " (native) when a place in the
// file is at fault, and with "FILE: " otherwise (cannot open, cannot write).
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a native .rlog (recovering what it can, read_native_log) or a
// rinscal-imu-csv file, chosen by the first bytes of the file, not its name.
ImuLog read_log(const std::string& filename);

}  // namespace rinscal
