#include "rinscal/io/log/imr.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "../decimal.h"
#include "file_output.h"
#include "rinscal/math/units.h"

namespace rinscal {
namespace {

// Header field offsets (the NovAtel struct is packed: no padding).
constexpr std::size_t kOffOrder = 8, kOffVersion = 9, kOffDeltaTheta = 17, kOffDeltaVelocity = 21,
                      kOffRate = 25, kOffGyroScale = 33, kOffAccelScale = 41, kOffUtcOrGps = 49,
                      kOffRcvOrCorr = 53, kOffTimeTagBias = 57, kOffImuName = 65, kOffProgramName = 101;
constexpr std::size_t kNameBytes = 32;

std::uint64_t load(const unsigned char* p, std::size_t n, bool big_endian) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= std::uint64_t{p[big_endian ? n - 1 - i : i]} << (8 * i);
  return v;
}
void store(std::uint64_t v, unsigned char* p, std::size_t n, bool big_endian) {
  for (std::size_t i = 0; i < n; ++i)
    p[big_endian ? n - 1 - i : i] = static_cast<unsigned char>(v >> (8 * i));
}
double load_double(const unsigned char* p, bool big_endian) {
  const std::uint64_t bits = load(p, 8, big_endian);
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}
void store_double(double d, unsigned char* p, bool big_endian) {
  std::uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  store(bits, p, 8, big_endian);
}
std::int32_t load_i32(const unsigned char* p, bool big_endian) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(load(p, 4, big_endian)));
}
void store_i32(std::int32_t v, unsigned char* p, bool big_endian) {
  store(static_cast<std::uint32_t>(v), p, 4, big_endian);
}
std::string load_name(const unsigned char* p) {
  const void* nul = std::memchr(p, 0, kNameBytes);
  const std::size_t n =
      nul ? static_cast<std::size_t>(static_cast<const unsigned char*>(nul) - p) : kNameBytes;
  return std::string(reinterpret_cast<const char*>(p), n);
}
void store_name(const std::string& s, unsigned char* p) {
  std::memcpy(p, s.data(), std::min(s.size(), kNameBytes - 1));  // NUL-terminated: the rest stays 0
}

}  // namespace

ImrHeader decode_imr_header(const unsigned char* b, const std::string& filename) {
  const auto fail = [&](std::size_t offset, const std::string& msg) {
    throw LogError(filename + ": byte " + std::to_string(offset) + ": " + msg);
  };
  if (std::memcmp(b, kImrMagic, sizeof kImrMagic) != 0) fail(0, "not a NovAtel IMR file (no \"$IMURAW\")");
  ImrHeader h;
  if (b[kOffOrder] > 1)
    fail(kOffOrder, "bIsIntelOrMotorola is " + std::to_string(b[kOffOrder]) + ", not 0 or 1");
  h.big_endian = b[kOffOrder] == 1;
  const bool be = h.big_endian;
  h.version = load_double(b + kOffVersion, be);
  const auto flag = [&](std::size_t offset, const char* name) {
    const std::int32_t v = load_i32(b + offset, be);
    if (v != 0 && v != 1) fail(offset, std::string(name) + " is " + std::to_string(v) + ", not 0 or 1");
    return v == 1;
  };
  h.delta_theta = flag(kOffDeltaTheta, "bDeltaTheta");
  h.delta_velocity = flag(kOffDeltaVelocity, "bDeltaVelocity");
  const auto positive = [&](std::size_t offset, const char* name) {
    const double v = load_double(b + offset, be);
    if (!(v > 0.0) || !std::isfinite(v))
      fail(offset, std::string(name) + " is " + detail::shortest(v) + ", not a positive number");
    return v;
  };
  h.rate_hz = positive(kOffRate, "dDataRateHz");
  h.gyro_scale = positive(kOffGyroScale, "dGyroScaleFactor");
  h.accel_scale = positive(kOffAccelScale, "dAccelScaleFactor");
  h.utc_or_gps = load_i32(b + kOffUtcOrGps, be);
  h.rcv_or_corr = load_i32(b + kOffRcvOrCorr, be);
  h.time_tag_bias_s = load_double(b + kOffTimeTagBias, be);
  h.imu_name = load_name(b + kOffImuName);
  h.program_name = load_name(b + kOffProgramName);
  return h;
}

void encode_imr_header(const ImrHeader& h, unsigned char* b) {
  std::memset(b, 0, kImrHeaderBytes);
  std::memcpy(b, kImrMagic, sizeof kImrMagic);
  const bool be = h.big_endian;
  b[kOffOrder] = be ? 1 : 0;
  store_double(h.version, b + kOffVersion, be);
  store_i32(h.delta_theta ? 1 : 0, b + kOffDeltaTheta, be);
  store_i32(h.delta_velocity ? 1 : 0, b + kOffDeltaVelocity, be);
  store_double(h.rate_hz, b + kOffRate, be);
  store_double(h.gyro_scale, b + kOffGyroScale, be);
  store_double(h.accel_scale, b + kOffAccelScale, be);
  store_i32(h.utc_or_gps, b + kOffUtcOrGps, be);
  store_i32(h.rcv_or_corr, b + kOffRcvOrCorr, be);
  store_double(h.time_tag_bias_s, b + kOffTimeTagBias, be);
  store_name(h.imu_name, b + kOffImuName);
  store_name(h.program_name, b + kOffProgramName);
}

ImrRecord decode_imr_record(const unsigned char* b, bool big_endian) {
  ImrRecord r;
  r.t_s = load_double(b, big_endian);
  for (int i = 0; i < 3; ++i) {
    r.gyro[i] = load_i32(b + 8 + 4 * i, big_endian);
    r.accel[i] = load_i32(b + 20 + 4 * i, big_endian);
  }
  return r;
}

void encode_imr_record(const ImrRecord& r, bool big_endian, unsigned char* b) {
  store_double(r.t_s, b, big_endian);
  for (int i = 0; i < 3; ++i) {
    store_i32(r.gyro[i], b + 8 + 4 * i, big_endian);
    store_i32(r.accel[i], b + 20 + 4 * i, big_endian);
  }
}

ImrWriter::ImrWriter(const std::string& filename, const LogHeader& header)
    : filename_(filename), header_(header) {
  if (!(header.rate_hz > 0.0) || !std::isfinite(header.rate_hz))
    throw LogError(filename + ": rate_hz must be positive, not " + detail::shortest(header.rate_hz));
  file_ = detail::create_file(filename);
  ImrHeader h;
  h.rate_hz = header.rate_hz;
  h.gyro_scale = kImrWriterGyroScaleDeg;
  h.accel_scale = kImrWriterAccelScaleMps;
  h.imu_name = header.unit_serial;
  h.program_name = "rinscal";
  unsigned char bytes[kImrHeaderBytes];
  encode_imr_header(h, bytes);
  buffer_.assign(reinterpret_cast<const char*>(bytes), sizeof bytes);
}

ImrWriter::~ImrWriter() { detail::close_file_quietly(file_, buffer_); }

void ImrWriter::append(const ImuSample& sample) {
  if (!file_) throw LogError(filename_ + ": append after close");
  const ImuSample s = to_increments(header_, sample);
  ImrRecord r;
  r.t_s = s.t_s;
  const double per_count[2] = {units::deg(kImrWriterGyroScaleDeg), kImrWriterAccelScaleMps};
  for (int i = 0; i < 6; ++i) {
    const double x = (i < 3 ? s.dtheta_rad[i] : s.dv_m_s[i - 3]) / per_count[i / 3] + remainder_[i];
    const double counts = std::round(x);
    if (!(std::abs(counts) <= 2147483647.0))
      throw LogError(filename_ + ": sample at t = " + detail::shortest(s.t_s) + ": " +
                     (i < 3 ? "gyro" : "accel") + " increment does not fit an IMR count (int32)");
    remainder_[i] = x - counts;
    (i < 3 ? r.gyro[i] : r.accel[i - 3]) = static_cast<std::int32_t>(counts);
  }
  unsigned char bytes[kImrRecordBytes];
  encode_imr_record(r, false, bytes);
  buffer_.append(reinterpret_cast<const char*>(bytes), sizeof bytes);
  detail::write_when_full(file_, buffer_, filename_);
}

void ImrWriter::close() { detail::close_file(file_, buffer_, filename_); }

}  // namespace rinscal
