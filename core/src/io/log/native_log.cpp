#include "rinscal/io/log/native_log.h"

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "rinscal/math/units.h"

namespace rinscal {
namespace {

using nlohmann::json;

constexpr char kBlockMagic[4] = {'R', 'B', 'L', 'K'};
constexpr std::size_t kFixedHeaderBytes = 14;  // magic, version, header length
constexpr std::size_t kBlockOverhead = 12;     // magic, count, CRC

// The sample layout of the header's "columns": the base, the gimbal angles,
// the temperature last (version 2 on).
std::vector<std::string> columns(bool has_gimbal, bool has_temperature) {
  std::vector<std::string> c = {"t_s", "dtheta_x", "dtheta_y", "dtheta_z", "dv_x", "dv_y", "dv_z"};
  if (has_gimbal) c.insert(c.end(), {"outer_rad", "inner_rad"});
  if (has_temperature) c.push_back("temperature_c");
  return c;
}

std::uint32_t crc32_of(const unsigned char* data, std::size_t size) {
  return static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), data, static_cast<uInt>(size)));
}

// Little-endian regardless of the host.
void put_u16(std::vector<unsigned char>& out, std::uint16_t v) {
  out.push_back(static_cast<unsigned char>(v));
  out.push_back(static_cast<unsigned char>(v >> 8));
}
void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void put_f64(std::vector<unsigned char>& out, double x) {
  std::uint64_t v;
  std::memcpy(&v, &x, sizeof v);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
std::uint16_t get_u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t get_u32(const unsigned char* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
         (std::uint32_t{p[3]} << 24);
}
double get_f64(const unsigned char* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  double x;
  std::memcpy(&x, &v, sizeof x);
  return x;
}

json vec_json(const Vec3& v) { return json::array({v[0], v[1], v[2]}); }

std::vector<unsigned char> encode_header(const LogHeader& h, std::size_t block_samples) {
  json md = json::array();
  for (const auto& [k, v] : h.metadata) md.push_back(json::array({k, v}));
  const json j = {{"rate_hz", h.rate_hz},
                  {"latitude_rad", h.site.latitude_rad},
                  {"longitude_rad", h.site.longitude_rad},
                  {"height_m", h.site.height_m},
                  {"unit_serial", h.unit_serial},
                  {"raw_units", h.raw_units},
                  {"gyro_nominal_scale", vec_json(h.gyro_nominal_scale)},
                  {"accel_nominal_scale", vec_json(h.accel_nominal_scale)},
                  {"columns", columns(h.has_gimbal, h.has_temperature)},
                  {"max_block_samples", block_samples},
                  {"metadata", md}};
  const std::string text = j.dump();
  std::vector<unsigned char> out(kNativeLogMagic, kNativeLogMagic + sizeof kNativeLogMagic);
  put_u16(out, kNativeLogVersion);
  put_u32(out, static_cast<std::uint32_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
  put_u32(out, crc32_of(out.data(), out.size()));
  return out;
}

// What is wrong with a header, naming the field; the reader adds file and offset.
struct HeaderProblem {
  std::string message;
};
[[noreturn]] void bad(const std::string& message) { throw HeaderProblem{message}; }

// Decodes the header JSON (json::parse without exceptions: syntax errors and
// overflowing numbers give a discarded value, reported as "not a JSON object").
LogHeader decode_header(const std::string& text, std::uint16_t version, std::uint32_t& max_block_samples) {
  const json j = json::parse(text, nullptr, false);
  if (!j.is_object()) bad(std::string("header is not a JSON object"));
  auto field = [&](const char* key) -> const json& {
    const auto it = j.find(key);
    if (it == j.end()) bad(std::string("header: missing field ") + key);
    return *it;
  };
  auto number = [&](const char* key) {
    const json& v = field(key);
    if (!v.is_number()) bad(std::string("header: ") + key + " must be a number");
    return v.get<double>();
  };
  auto string = [&](const char* key) {
    const json& v = field(key);
    if (!v.is_string()) bad(std::string("header: ") + key + " must be a string");
    return v.get<std::string>();
  };
  auto vec = [&](const char* key) {
    const json& v = field(key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      bad(std::string("header: ") + key + " must be an array of 3 numbers");
    return Vec3(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  };
  LogHeader h;
  h.rate_hz = number("rate_hz");
  if (!(h.rate_hz > 0.0)) bad(std::string("header: rate_hz must be positive"));
  h.site = {number("latitude_rad"), number("longitude_rad"), number("height_m")};
  h.unit_serial = string("unit_serial");
  h.raw_units = string("raw_units");
  if (h.raw_units != "increments" && h.raw_units != "pulses")
    bad(std::string("header: raw_units must be \"increments\" or \"pulses\""));
  h.gyro_nominal_scale = vec("gyro_nominal_scale");
  h.accel_nominal_scale = vec("accel_nominal_scale");
  const json& cols = field("columns");
  bool known = false;
  for (const bool gimbal : {false, true})
    for (const bool temperature : {false, true})
      if (cols == json(columns(gimbal, temperature)) && (version >= 2 || !temperature)) {
        h.has_gimbal = gimbal;
        h.has_temperature = temperature;
        known = true;
      }
  if (!known) bad("header: unknown column set " + cols.dump() + " for version " + std::to_string(version));
  const double max_block = number("max_block_samples");
  if (!(max_block >= 1.0 && max_block <= kMaxBlockSamples) || max_block != std::floor(max_block))
    bad("header: max_block_samples " + field("max_block_samples").dump() + " is absurd (at most " +
        std::to_string(kMaxBlockSamples) + ")");
  max_block_samples = static_cast<std::uint32_t>(max_block);
  const json& md = field("metadata");
  if (!md.is_array()) bad(std::string("header: metadata must be an array of [key, value] pairs"));
  for (const json& kv : md) {
    if (!kv.is_array() || kv.size() != 2 || !kv[0].is_string() || !kv[1].is_string())
      bad(std::string("header: metadata must be an array of [key, value] pairs"));
    h.metadata.emplace_back(kv[0].get<std::string>(), kv[1].get<std::string>());
  }
  return h;
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

// ---- reader -----------------------------------------------------------------

NativeLogReader::NativeLogReader(const std::string& filename)
    : filename_(filename), file_(std::fopen(filename.c_str(), "rb")) {
  if (!file_) throw LogError(filename + ": cannot open: " + errno_text());
  try {
    read_header();
  } catch (const LogError&) {
    std::fclose(file_);  // no destructor runs for a constructor that throws
    throw;
  }
}

void NativeLogReader::read_header() {
  if (std::fseek(file_, 0, SEEK_END) != 0) fail(0, "cannot seek: " + errno_text());
  report_.file_size = static_cast<std::uint64_t>(std::ftell(file_));

  unsigned char fixed[kFixedHeaderBytes];
  if (!read_at(0, fixed, sizeof fixed)) fail(report_.file_size, "file ends inside the header");
  if (std::memcmp(fixed, kNativeLogMagic, sizeof kNativeLogMagic) != 0)
    fail(0, "not a native RINScal log (no \"RINSLOG\" magic)");
  const std::uint16_t version = get_u16(fixed + 8);
  if (version < 1 || version > kNativeLogVersion)
    fail(8, "unsupported format version " + std::to_string(version) + " (this program reads versions 1 to " +
                std::to_string(kNativeLogVersion) + ")");
  const std::uint32_t length = get_u32(fixed + 10);
  if (length > kMaxHeaderBytes)
    fail(10, "header length " + std::to_string(length) + " bytes is absurd (at most " +
                 std::to_string(kMaxHeaderBytes) + ")");
  buffer_.assign(fixed, fixed + sizeof fixed);
  buffer_.resize(kFixedHeaderBytes + length + 4);
  if (!read_at(0, buffer_.data(), buffer_.size())) fail(report_.file_size, "file ends inside the header");
  if (get_u32(buffer_.data() + kFixedHeaderBytes + length) !=
      crc32_of(buffer_.data(), kFixedHeaderBytes + length))
    fail(kFixedHeaderBytes + length, "header checksum mismatch");
  try {
    header_ =
        decode_header(std::string(reinterpret_cast<const char*>(buffer_.data()) + kFixedHeaderBytes, length),
                      version, max_block_samples_);
  } catch (const HeaderProblem& p) {
    fail(kFixedHeaderBytes, p.message);
  }
  doubles_per_sample_ = columns(header_.has_gimbal, header_.has_temperature).size();
  pos_ = report_.valid_end = kFixedHeaderBytes + length + 4;
}

NativeLogReader::~NativeLogReader() {
  if (file_) std::fclose(file_);
}

void NativeLogReader::fail(std::uint64_t offset, const std::string& msg) const {
  throw LogError(filename_ + ": byte " + std::to_string(offset) + ": " + msg);
}

bool NativeLogReader::read_at(std::uint64_t offset, void* data, std::size_t size) {
  if (offset + size > report_.file_size) return false;
  if (fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0) fail(offset, "cannot seek: " + errno_text());
  if (std::fread(data, 1, size, file_) != size) fail(offset, "read error: " + errno_text());
  return true;
}

NativeLogReader::BlockStatus NativeLogReader::try_block(std::uint64_t offset, std::vector<ImuSample>& samples,
                                                        std::uint32_t& count, std::string& reason) {
  count = 0;
  unsigned char head[8];
  if (!read_at(offset, head, sizeof head)) {
    reason = "file ends inside a block header";
    return BlockStatus::Bad;
  }
  if (std::memcmp(head, kBlockMagic, sizeof kBlockMagic) != 0) {
    reason = "no block magic";
    return BlockStatus::Bad;
  }
  const std::uint32_t n = get_u32(head + 4);
  if (n == 0 || n > max_block_samples_) {
    reason = "block declares " + std::to_string(n) + " samples (at most " +
             std::to_string(max_block_samples_) + ")";
    return BlockStatus::Bad;
  }
  count = n;
  const std::size_t payload = std::size_t{n} * doubles_per_sample_ * 8;
  buffer_.resize(8 + payload + 4);
  std::memcpy(buffer_.data(), head, sizeof head);
  if (!read_at(offset + 8, buffer_.data() + 8, payload + 4)) {
    reason = "file ends inside a block (torn write)";
    return BlockStatus::Bad;
  }
  if (get_u32(buffer_.data() + 8 + payload) != crc32_of(buffer_.data(), 8 + payload)) {
    reason = "checksum mismatch";
    return BlockStatus::Bad;
  }
  samples.resize(n);
  const unsigned char* p = buffer_.data() + 8;
  for (ImuSample& s : samples) {
    s.t_s = get_f64(p);
    for (int i = 0; i < 3; ++i) s.dtheta_rad[i] = get_f64(p + 8 * (1 + i));
    for (int i = 0; i < 3; ++i) s.dv_m_s[i] = get_f64(p + 8 * (4 + i));
    if (header_.has_gimbal) {
      s.outer_rad = get_f64(p + 56);
      s.inner_rad = get_f64(p + 64);
    } else {
      s.outer_rad = s.inner_rad = std::numeric_limits<double>::quiet_NaN();
    }
    s.temperature_c = header_.has_temperature ? get_f64(p + 8 * (doubles_per_sample_ - 1))
                                              : std::numeric_limits<double>::quiet_NaN();
    p += 8 * doubles_per_sample_;
  }
  return BlockStatus::Valid;
}

std::uint64_t NativeLogReader::find_block_magic(std::uint64_t from) {
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<unsigned char> chunk(kChunk + sizeof kBlockMagic);
  for (std::uint64_t at = from; at < report_.file_size; at += kChunk) {
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(chunk.size(), report_.file_size - at));
    if (n < sizeof kBlockMagic) break;
    read_at(at, chunk.data(), n);
    // Overlapping reads of kChunk + 3 bytes so that a magic across chunks is found.
    for (std::size_t i = 0; i + sizeof kBlockMagic <= n && i < kChunk; ++i)
      if (std::memcmp(chunk.data() + i, kBlockMagic, sizeof kBlockMagic) == 0) return at + i;
  }
  return report_.file_size;
}

bool NativeLogReader::next_block(std::vector<ImuSample>& samples) {
  SkippedRange skip;
  bool skipping = false;
  std::uint64_t expected_bytes = 0;  // what the declared block sizes in the skipped range add up to
  while (pos_ < report_.file_size) {
    std::uint32_t count = 0;
    std::string reason;
    if (try_block(pos_, samples, count, reason) == BlockStatus::Valid) {
      if (skipping) {
        skip.length = pos_ - skip.offset;
        skip.samples_estimated = expected_bytes != skip.length;
        if (skip.samples_estimated) skip.samples = skip.length / (8 * doubles_per_sample_);
        report_.skipped.push_back(skip);
      }
      pos_ += kBlockOverhead + std::uint64_t{count} * doubles_per_sample_ * 8;
      report_.valid_end = pos_;
      ++report_.blocks;
      report_.samples += count;
      return true;
    }
    if (!skipping) {
      skipping = true;
      skip.offset = pos_;
      skip.reason = reason;
    }
    if (count > 0) {
      skip.samples += count;
      expected_bytes += kBlockOverhead + std::uint64_t{count} * doubles_per_sample_ * 8;
    }
    pos_ = find_block_magic(pos_ + 1);
  }
  if (skipping) {
    skip.length = report_.file_size - skip.offset;
    // A torn last block declares its count; anything else is estimated from its size.
    skip.samples_estimated = skip.samples == 0 && expected_bytes == 0;
    if (skip.samples_estimated) skip.samples = skip.length / (8 * doubles_per_sample_);
    report_.skipped.push_back(skip);
  }
  samples.clear();
  return false;
}

ImuLog read_native_log(const std::string& filename, RecoveryReport* report) {
  return read_log(filename, LogFormat::Native, report);
}

void write_native_log(const ImuLog& log, const std::string& filename, std::size_t block_samples) {
  NativeLogWriter w(filename, log.header, block_samples);
  for (const ImuSample& s : log.samples) w.append(s);
  w.sync();
  w.close();
}

// ---- writer -----------------------------------------------------------------

NativeLogWriter::NativeLogWriter(int fd, std::string filename, LogHeader header, std::size_t block_samples,
                                 std::size_t samples_in_file)
    : filename_(std::move(filename)),
      header_(std::move(header)),
      block_samples_(block_samples),
      fd_(fd),
      samples_in_file_(samples_in_file) {
  pending_.reserve(block_samples_);
}

NativeLogWriter::NativeLogWriter(const std::string& filename, const LogHeader& header,
                                 std::size_t block_samples)
    : filename_(filename), header_(header), block_samples_(block_samples) {
  if (block_samples < 1 || block_samples > kMaxBlockSamples)
    throw LogError(filename + ": block size " + std::to_string(block_samples) + " samples outside [1, " +
                   std::to_string(kMaxBlockSamples) + "]");
  std::vector<unsigned char> head;
  try {
    head = encode_header(header, block_samples);
  } catch (const json::type_error&) {  // JSON text must be UTF-8
    throw LogError(filename + ": header text (serial or metadata) is not valid UTF-8");
  }
  if (head.size() > kFixedHeaderBytes + kMaxHeaderBytes + 4)
    throw LogError(filename + ": header longer than " + std::to_string(kMaxHeaderBytes) +
                   " bytes (metadata?)");
  fd_ = ::open(filename.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw LogError(filename + ": cannot create: " + errno_text());
  try {
    write_all(head.data(), head.size());
    sync();
  } catch (const LogError&) {
    ::close(fd_);
    throw;
  }
  pending_.reserve(block_samples_);
}

NativeLogWriter NativeLogWriter::append_to(const std::string& filename, std::size_t block_samples,
                                           RecoveryReport* report) {
  if (block_samples < 1 || block_samples > kMaxBlockSamples)
    throw LogError(filename + ": block size " + std::to_string(block_samples) + " samples outside [1, " +
                   std::to_string(kMaxBlockSamples) + "]");
  LogHeader header;
  RecoveryReport found;
  {
    NativeLogReader reader(filename);
    std::vector<ImuSample> block;
    while (reader.next_block(block)) {
    }
    header = reader.header();
    found = reader.report();
    // Readers refuse blocks larger than the header's max_block_samples.
    block_samples = std::min<std::size_t>(block_samples, reader.max_block_samples());
  }
  const int fd = ::open(filename.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw LogError(filename + ": cannot open for writing: " + errno_text());
  if (::ftruncate(fd, static_cast<off_t>(found.valid_end)) != 0 ||
      ::lseek(fd, static_cast<off_t>(found.valid_end), SEEK_SET) < 0) {
    const std::string err = errno_text();
    ::close(fd);
    throw LogError(filename + ": byte " + std::to_string(found.valid_end) +
                   ": cannot cut the torn tail: " + err);
  }
  if (report) *report = found;
  return NativeLogWriter(fd, filename, header, block_samples, found.samples);
}

NativeLogWriter::NativeLogWriter(NativeLogWriter&& o) noexcept
    : filename_(std::move(o.filename_)),
      header_(std::move(o.header_)),
      block_samples_(o.block_samples_),
      fd_(o.fd_),
      pending_(std::move(o.pending_)),
      bytes_(std::move(o.bytes_)),
      samples_in_file_(o.samples_in_file_) {
  o.fd_ = -1;
}

NativeLogWriter::~NativeLogWriter() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (const LogError&) {
    // A destructor cannot report; close() is the checked path.
  }
  ::close(fd_);
}

void NativeLogWriter::write_all(const unsigned char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw LogError(filename_ + ": cannot write: " + errno_text());
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void NativeLogWriter::append(const ImuSample& sample) {
  if (fd_ < 0) throw LogError(filename_ + ": append after close");
  pending_.push_back(sample);
  if (pending_.size() >= block_samples_) flush();
}

void NativeLogWriter::flush() {
  if (fd_ < 0 || pending_.empty()) return;
  // The whole block goes out in one write(): a crash leaves it complete or torn
  // at the end of the file, where readers drop it.
  bytes_.assign(kBlockMagic, kBlockMagic + sizeof kBlockMagic);
  put_u32(bytes_, static_cast<std::uint32_t>(pending_.size()));
  for (const ImuSample& s : pending_) {
    put_f64(bytes_, s.t_s);
    for (int i = 0; i < 3; ++i) put_f64(bytes_, s.dtheta_rad[i]);
    for (int i = 0; i < 3; ++i) put_f64(bytes_, s.dv_m_s[i]);
    if (header_.has_gimbal) {
      put_f64(bytes_, s.outer_rad);
      put_f64(bytes_, s.inner_rad);
    }
    if (header_.has_temperature) put_f64(bytes_, s.temperature_c);
  }
  put_u32(bytes_, crc32_of(bytes_.data(), bytes_.size()));
  write_all(bytes_.data(), bytes_.size());
  samples_in_file_ += pending_.size();
  pending_.clear();
}

void NativeLogWriter::sync() {
  flush();
  if (fd_ >= 0 && ::fsync(fd_) != 0) throw LogError(filename_ + ": fsync failed: " + errno_text());
}

void NativeLogWriter::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    flush();
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    throw;
  }
  fd_ = -1;
  if (::close(fd) != 0) throw LogError(filename_ + ": cannot close: " + errno_text());
}

}  // namespace rinscal
