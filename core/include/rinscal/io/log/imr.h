#pragma once
// NovAtel IMR, the raw IMU file of Inertial Explorer and Waypoint (layout in
// docs/formats.md): a 512-byte header with the rate and the scale factors,
// then 32-byte records of a time tag and six int32 counts. IMR carries no
// gimbal angles and no site: those come from a gimbal log and the import
// profile (LogReader with a LogImport reads IMR).

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "rinscal/io/log/imu_log.h"

namespace rinscal {

inline constexpr char kImrMagic[8] = {'$', 'I', 'M', 'U', 'R', 'A', 'W', '\0'};
inline constexpr std::size_t kImrHeaderBytes = 512;
inline constexpr std::size_t kImrRecordBytes = 32;
// What ImrWriter writes: counts fine enough that the sample is kept to far
// below any sensor's quantum (3.6e-5 arcsec, 1e-8 m/s), coarse enough that an
// int32 holds 21 deg and 21 m/s per sample (a gimbal's 60 deg/s even at 3 Hz).
inline constexpr double kImrWriterGyroScaleDeg = 1e-8;
inline constexpr double kImrWriterAccelScaleMps = 1e-8;

// The header fields RINScal reads or writes (NovAtel's names in the comments).
struct ImrHeader {
  bool big_endian = false;       // bIsIntelOrMotorola: 0 Intel (little-endian), 1 Motorola
  double version = 8.8;          // dVersionNumber, Inertial Explorer's version; not used
  bool delta_theta = true;       // bDeltaTheta: 1 angle increments, 0 angular rates
  bool delta_velocity = true;    // bDeltaVelocity: 1 velocity increments, 0 accelerations
  double rate_hz = 0.0;          // dDataRateHz
  double gyro_scale = 0.0;       // dGyroScaleFactor: deg (increments) or deg/s (rates) per count
  double accel_scale = 0.0;      // dAccelScaleFactor: m/s (increments) or m/s^2 (rates) per count
  std::int32_t utc_or_gps = 0;   // iUtcOrGpsTime: 0 unknown (GPS), 1 UTC, 2 GPS seconds of week
  std::int32_t rcv_or_corr = 0;  // iRcvTimeOrCorrTime; not used
  double time_tag_bias_s = 0.0;  // dTimeTagBias; not applied (docs/formats.md)
  std::string imu_name;          // szImuName, at most 31 characters
  std::string program_name;      // szProgramName, at most 31 characters
};

// One record: time tag (s) and the counts of gyro x, y, z and accel x, y, z in
// the IMU frame (NovAtel's x right, y forward, z up: RINScal's I).
struct ImrRecord {
  double t_s = 0.0;
  std::array<std::int32_t, 3> gyro{};
  std::array<std::int32_t, 3> accel{};
};

// The 512 header bytes; LogError "FILE: byte N: ..." (N the field's offset)
// for a wrong magic, a byte-order or increment flag other than 0 or 1, a rate
// or scale factor that is not a positive finite number.
ImrHeader decode_imr_header(const unsigned char* bytes, const std::string& filename);
void encode_imr_header(const ImrHeader& header, unsigned char* bytes);
ImrRecord decode_imr_record(const unsigned char* bytes, bool big_endian);
void encode_imr_record(const ImrRecord& record, bool big_endian, unsigned char* bytes);

// Writes samples as IMR: little-endian, increments in counts of
// kImrWriterGyroScaleDeg and kImrWriterAccelScaleMps, each sample's rounding
// remainder carried to the next (so the sum over any stretch is kept to half
// a count), the time tag t_s. Gimbal angles are not written.
class ImrWriter {
 public:
  // Creates (truncates) the file and writes the header (the rate, the serial as szImuName).
  ImrWriter(const std::string& filename, const LogHeader& header);
  ~ImrWriter();  // closes; errors are lost, call close() to see them
  ImrWriter(const ImrWriter&) = delete;
  ImrWriter& operator=(const ImrWriter&) = delete;

  // LogError when an increment does not fit an int32 count.
  void append(const ImuSample& sample);
  void close();  // flushes and closes; throws LogError when the data did not reach the file

 private:
  std::string filename_;
  LogHeader header_;
  std::FILE* file_ = nullptr;
  std::array<double, 6> remainder_{};  // counts not yet written, gyro x y z then accel
  std::string buffer_;
};

}  // namespace rinscal
