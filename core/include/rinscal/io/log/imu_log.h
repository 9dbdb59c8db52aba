#pragma once
// The in-memory IMU log that every reader returns and every writer takes
// (formats in docs/formats.md: rinscal-imu-csv 1 and the native .rlog), and
// LogReader, which streams a log for callers that store the samples themselves.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "rinscal/io/log/import_profile.h"
#include "rinscal/nav/earth.h"
#include "rinscal/nav/imu.h"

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
  bool has_temperature = false;             // samples carry the IMU temperature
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

// Every gap (is_gap, nav/sample_gap.h) at the nominal interval 1/rate_hz.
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

struct RecoveryReport;  // native_log.h

enum class LogFormat {
  Detect,  // by the first bytes of the file, not its name: the native magic, else CSV
  Native,  // .rlog (native_log.h)
  ImuCsv,  // rinscal-imu-csv 1 (imu_csv.h)
};

// What a log file is, by its first bytes, not its name: the two formats
// read as they are (LogFormat::Detect), or a log to read through an import
// profile (LogImport below).
enum class LogKind {
  Native,  // the native magic (.rlog)
  ImuCsv,  // first line "# rinscal-imu-csv ..." (any version: the reader names one it does not know)
  Imr,     // NovAtel IMR, "$IMURAW\0" (imr.h)
  Text,    // anything else: a text log in a unit's own layout
};
// LogError "FILE: cannot open" when the file cannot be read.
LogKind detect_log_kind(const std::string& filename);

// A log in a unit's own layout: a text log, or a NovAtel IMR file (imr.h,
// told by its first bytes), read through an import profile; the gimbal
// angles from the log's own columns or from a separate gimbal log on the
// same clock, interpolated to the IMU time stamps.
struct LogImport {
  ImportProfile profile;
  std::string gimbal_log;  // file name; empty: no separate gimbal log
};

// Reads a log block by block, so that a caller can put the samples where it
// wants them (a SampleStore) without holding the file or a second copy of it.
// The whole-file readers (read_log, read_native_log, read_imu_csv) are loops
// over this class, so streaming gives the same samples, gaps and warnings.
class LogReader {
 public:
  static constexpr std::size_t kBlockSamples = 4096;  // the largest block next() returns

  // Opens the file and reads its header; throws LogError (see above).
  explicit LogReader(const std::string& filename, LogFormat format = LogFormat::Detect);
  // A log read through an import profile; also throws ImportProfileError
  // when the profile does not fit the file (a text layout for an IMR log, a
  // gimbal log without its layout).
  LogReader(const std::string& filename, const LogImport& import);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // As recorded: the samples of a "pulses" log are counts (to_increments()).
  const LogHeader& header() const;
  // Replaces block with the next samples (1 to kBlockSamples) in file order;
  // false at the end of the file, block then empty. A CSV row at fault throws
  // LogError "FILE:LINE: ...".
  bool next(std::vector<ImuSample>& block);
  // Gaps in the samples returned so far, also across blocks.
  const std::vector<LogGap>& gaps() const;
  // Complete after next() returned false: the skipped ranges of a native log,
  // then one line for the gaps.
  const std::vector<std::string>& warnings() const;
  std::size_t samples_read() const;
  // The native reader's account of what it skipped; nullptr for CSV.
  const RecoveryReport* recovery() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole log in memory, read through LogReader (a damaged native log
// recovering what it can). *recovery, when given, gets the native reader's
// report (left alone for CSV).
ImuLog read_log(const std::string& filename, LogFormat format = LogFormat::Detect,
                RecoveryReport* recovery = nullptr);
ImuLog read_log(const std::string& filename, const LogImport& import);

}  // namespace rinscal
