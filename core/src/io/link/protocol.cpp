#include "rinscal/io/link/protocol.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace rinscal::link {
namespace {

// Little-endian writer and bounds-checked reader of a payload.
class Writer {
 public:
  void u8(std::uint8_t v) { b_.push_back(v); }
  void u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) b_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void vec3(const Vec3& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void str(const std::string& s) {
    const std::size_t n = std::min(s.size(), kMaxText);
    u8(static_cast<std::uint8_t>(n));
    b_.insert(b_.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
  }
  std::vector<std::uint8_t>& bytes() { return b_; }

 private:
  std::vector<std::uint8_t> b_;
};

class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& b) : b_(b) {}
  bool ok() const { return ok_; }
  bool at_end() const { return ok_ && pos_ == b_.size(); }
  std::uint8_t u8() { return static_cast<std::uint8_t>(take(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(take(2)); }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(take(4)); }
  double f64() {
    const std::uint64_t bits = take(8);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  Vec3 vec3() {
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = f64();
    return v;
  }
  std::string str() {
    const std::size_t n = u8();
    if (!ok_ || n > kMaxText || pos_ + n > b_.size()) {
      ok_ = false;
      return {};
    }
    std::string s(b_.begin() + static_cast<std::ptrdiff_t>(pos_),
                  b_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
    pos_ += n;
    return s;
  }

 private:
  std::uint64_t take(std::size_t n) {
    if (!ok_ || pos_ + n > b_.size()) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= std::uint64_t{b_[pos_ + i]} << (8 * i);
    pos_ += n;
    return v;
  }
  const std::vector<std::uint8_t>& b_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

const char* to_string(MessageType type) {
  switch (type) {
    case MessageType::Hello:
      return "hello";
    case MessageType::Identify:
      return "identify";
    case MessageType::Stream:
      return "stream";
    case MessageType::ImuSample:
      return "imu-sample";
    case MessageType::GimbalCommand:
      return "gimbal-command";
    case MessageType::CommandAck:
      return "command-ack";
    case MessageType::Status:
      return "status";
    case MessageType::Error:
      return "error";
  }
  return "unknown";
}

bool Hello::operator==(const Hello& o) const {
  return min_version == o.min_version && max_version == o.max_version && client == o.client;
}

bool Identify::operator==(const Identify& o) const {
  return version == o.version && serial == o.serial && model == o.model && firmware == o.firmware &&
         rate_hz == o.rate_hz && raw_units == o.raw_units && gyro_nominal_scale == o.gyro_nominal_scale &&
         accel_nominal_scale == o.accel_nominal_scale && has_encoders == o.has_encoders &&
         latitude_rad == o.latitude_rad && longitude_rad == o.longitude_rad && height_m == o.height_m &&
         gyro_arw_rad_sqrt_s == o.gyro_arw_rad_sqrt_s && accel_vrw_m_s_sqrt_s == o.accel_vrw_m_s_sqrt_s &&
         gyro_quantum_rad == o.gyro_quantum_rad && accel_quantum_m_s == o.accel_quantum_m_s;
}

bool Sample::operator==(const Sample& o) const {
  return index == o.index && sample.t_s == o.sample.t_s && sample.dtheta_rad == o.sample.dtheta_rad &&
         sample.dv_m_s == o.sample.dv_m_s && same(sample.outer_rad, o.sample.outer_rad) &&
         same(sample.inner_rad, o.sample.inner_rad) && status == o.status &&
         temperature_cdeg == o.temperature_cdeg;
}

bool GimbalCommand::operator==(const GimbalCommand& o) const {
  return id == o.id && action == o.action && axis == o.axis && angle_deg == o.angle_deg &&
         rate_deg_s == o.rate_deg_s && accel_deg_s2 == o.accel_deg_s2;
}

bool CommandAck::operator==(const CommandAck& o) const {
  return id == o.id && state == o.state && t_s == o.t_s && reason == o.reason;
}

bool Status::operator==(const Status& o) const {
  return t_s == o.t_s && flags == o.flags && outer_rad == o.outer_rad && inner_rad == o.inner_rad &&
         temperature_cdeg == o.temperature_cdeg && frames_sent == o.frames_sent;
}

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size) {
  return static_cast<std::uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), data, static_cast<uInt>(size)));
}

std::vector<std::uint8_t> encode_frame(MessageType type, std::uint32_t sequence,
                                       const std::vector<std::uint8_t>& payload) {
  Writer w;
  w.u8(kSync0);
  w.u8(kSync1);
  w.u8(kProtocolVersion);
  w.u8(static_cast<std::uint8_t>(type));
  w.u16(static_cast<std::uint16_t>(payload.size()));
  w.u32(sequence);
  auto& b = w.bytes();
  b.insert(b.end(), payload.begin(), payload.end());
  // The CRC covers everything after the sync word.
  w.u32(crc32_of(b.data() + 2, b.size() - 2));
  return std::move(b);
}

std::vector<std::uint8_t> encode(const Hello& m, std::uint32_t sequence) {
  Writer w;
  w.u8(m.min_version);
  w.u8(m.max_version);
  w.str(m.client);
  return encode_frame(MessageType::Hello, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const Identify& m, std::uint32_t sequence) {
  Writer w;
  w.u8(m.version);
  w.str(m.serial);
  w.str(m.model);
  w.str(m.firmware);
  w.f64(m.rate_hz);
  w.u8(static_cast<std::uint8_t>(m.raw_units));
  w.vec3(m.gyro_nominal_scale);
  w.vec3(m.accel_nominal_scale);
  w.u8(m.has_encoders ? 1 : 0);
  w.f64(m.latitude_rad);
  w.f64(m.longitude_rad);
  w.f64(m.height_m);
  w.f64(m.gyro_arw_rad_sqrt_s);
  w.f64(m.accel_vrw_m_s_sqrt_s);
  w.f64(m.gyro_quantum_rad);
  w.f64(m.accel_quantum_m_s);
  return encode_frame(MessageType::Identify, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const Stream& m, std::uint32_t sequence) {
  Writer w;
  w.u8(m.start ? 1 : 0);
  return encode_frame(MessageType::Stream, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const Sample& m, std::uint32_t sequence) {
  Writer w;
  w.u32(m.index);
  w.f64(m.sample.t_s);
  w.vec3(m.sample.dtheta_rad);
  w.vec3(m.sample.dv_m_s);
  w.f64(m.sample.outer_rad);
  w.f64(m.sample.inner_rad);
  w.u16(m.status);
  w.i16(m.temperature_cdeg);
  return encode_frame(MessageType::ImuSample, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const GimbalCommand& m, std::uint32_t sequence) {
  Writer w;
  w.u32(m.id);
  w.u8(static_cast<std::uint8_t>(m.action));
  w.u8(m.axis == GimbalAxis::Outer ? 1 : 0);
  w.f64(m.angle_deg);
  w.f64(m.rate_deg_s);
  w.f64(m.accel_deg_s2);
  return encode_frame(MessageType::GimbalCommand, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const CommandAck& m, std::uint32_t sequence) {
  Writer w;
  w.u32(m.id);
  w.u8(static_cast<std::uint8_t>(m.state));
  w.f64(m.t_s);
  w.str(m.reason);
  return encode_frame(MessageType::CommandAck, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const Status& m, std::uint32_t sequence) {
  Writer w;
  w.f64(m.t_s);
  w.u16(m.flags);
  w.f64(m.outer_rad);
  w.f64(m.inner_rad);
  w.i16(m.temperature_cdeg);
  w.u32(m.frames_sent);
  return encode_frame(MessageType::Status, sequence, w.bytes());
}

std::vector<std::uint8_t> encode(const Error& m, std::uint32_t sequence) {
  Writer w;
  w.u16(static_cast<std::uint16_t>(m.code));
  w.str(m.message);
  return encode_frame(MessageType::Error, sequence, w.bytes());
}

std::optional<Hello> decode_hello(const Frame& f) {
  if (f.type != MessageType::Hello) return std::nullopt;
  Reader r(f.payload);
  Hello m;
  m.min_version = r.u8();
  m.max_version = r.u8();
  m.client = r.str();
  if (!r.at_end() || m.min_version > m.max_version) return std::nullopt;
  return m;
}

std::optional<Identify> decode_identify(const Frame& f) {
  if (f.type != MessageType::Identify) return std::nullopt;
  Reader r(f.payload);
  Identify m;
  m.version = r.u8();
  m.serial = r.str();
  m.model = r.str();
  m.firmware = r.str();
  m.rate_hz = r.f64();
  const std::uint8_t units = r.u8();
  m.gyro_nominal_scale = r.vec3();
  m.accel_nominal_scale = r.vec3();
  const std::uint8_t flags = r.u8();
  m.latitude_rad = r.f64();
  m.longitude_rad = r.f64();
  m.height_m = r.f64();
  m.gyro_arw_rad_sqrt_s = r.f64();
  m.accel_vrw_m_s_sqrt_s = r.f64();
  m.gyro_quantum_rad = r.f64();
  m.accel_quantum_m_s = r.f64();
  if (!r.at_end() || units > 1 || !(m.rate_hz > 0.0) || !std::isfinite(m.rate_hz)) return std::nullopt;
  m.raw_units = static_cast<RawUnits>(units);
  m.has_encoders = (flags & 1u) != 0;
  return m;
}

std::optional<Stream> decode_stream(const Frame& f) {
  if (f.type != MessageType::Stream) return std::nullopt;
  Reader r(f.payload);
  const std::uint8_t v = r.u8();
  if (!r.at_end() || v > 1) return std::nullopt;
  return Stream{v == 1};
}

std::optional<Sample> decode_sample(const Frame& f) {
  if (f.type != MessageType::ImuSample) return std::nullopt;
  Reader r(f.payload);
  Sample m;
  m.index = r.u32();
  m.sample.t_s = r.f64();
  m.sample.dtheta_rad = r.vec3();
  m.sample.dv_m_s = r.vec3();
  m.sample.outer_rad = r.f64();
  m.sample.inner_rad = r.f64();
  m.status = r.u16();
  m.temperature_cdeg = r.i16();
  if (!r.at_end() || !std::isfinite(m.sample.t_s) || !m.sample.dtheta_rad.allFinite() ||
      !m.sample.dv_m_s.allFinite())
    return std::nullopt;
  return m;
}

std::optional<GimbalCommand> decode_command(const Frame& f) {
  if (f.type != MessageType::GimbalCommand) return std::nullopt;
  Reader r(f.payload);
  GimbalCommand m;
  m.id = r.u32();
  const std::uint8_t action = r.u8(), axis = r.u8();
  m.angle_deg = r.f64();
  m.rate_deg_s = r.f64();
  m.accel_deg_s2 = r.f64();
  if (!r.at_end() || action > 2 || axis > 1 || !std::isfinite(m.angle_deg) || !std::isfinite(m.rate_deg_s) ||
      !std::isfinite(m.accel_deg_s2))
    return std::nullopt;
  m.action = static_cast<CommandAction>(action);
  m.axis = axis == 1 ? GimbalAxis::Outer : GimbalAxis::Inner;
  return m;
}

std::optional<CommandAck> decode_ack(const Frame& f) {
  if (f.type != MessageType::CommandAck) return std::nullopt;
  Reader r(f.payload);
  CommandAck m;
  m.id = r.u32();
  const std::uint8_t state = r.u8();
  m.t_s = r.f64();
  m.reason = r.str();
  if (!r.at_end() || state > 3) return std::nullopt;
  m.state = static_cast<AckState>(state);
  return m;
}

std::optional<Status> decode_status(const Frame& f) {
  if (f.type != MessageType::Status) return std::nullopt;
  Reader r(f.payload);
  Status m;
  m.t_s = r.f64();
  m.flags = r.u16();
  m.outer_rad = r.f64();
  m.inner_rad = r.f64();
  m.temperature_cdeg = r.i16();
  m.frames_sent = r.u32();
  if (!r.at_end()) return std::nullopt;
  return m;
}

std::optional<Error> decode_error(const Frame& f) {
  if (f.type != MessageType::Error) return std::nullopt;
  Reader r(f.payload);
  Error m;
  m.code = static_cast<ErrorCode>(r.u16());
  m.message = r.str();
  if (!r.at_end()) return std::nullopt;
  return m;
}

void Parser::feed(const std::uint8_t* data, std::size_t size) {
  stats_.bytes += size;
  buffer_.insert(buffer_.end(), data, data + size);
  scan();
  // Compact: keep only the unparsed tail (at most one frame).
  if (pos_ > 0) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(pos_));
    pos_ = 0;
  }
}

void Parser::scan() {
  for (;;) {
    const std::size_t avail = buffer_.size() - pos_;
    const std::uint8_t* p = buffer_.data() + pos_;
    // Find a sync word.
    std::size_t skip = 0;
    while (skip + 1 < avail && !(p[skip] == kSync0 && p[skip + 1] == kSync1)) ++skip;
    if (skip + 1 >= avail) {
      // Keep a trailing first sync byte, it may be completed by the next feed.
      const std::size_t keep = (avail > 0 && p[avail - 1] == kSync0) ? 1 : 0;
      const std::size_t drop = avail - keep;
      stats_.garbage_bytes += drop;
      pos_ += drop;
      return;
    }
    stats_.garbage_bytes += skip;
    pos_ += skip;
    p += skip;
    const std::size_t left = avail - skip;
    if (left < kHeaderBytes) return;
    const std::uint8_t version = p[2];
    const std::size_t length = std::size_t{p[4]} | std::size_t{p[5]} << 8;
    if (length > kMaxPayload) {
      ++stats_.oversize;
      pos_ += 1;  // resume one byte after the sync word
      stats_.garbage_bytes += 1;
      continue;
    }
    const std::size_t total = kHeaderBytes + length + kCrcBytes;
    if (left < total) return;
    const std::uint32_t crc = le32(p + kHeaderBytes + length);
    if (crc32_of(p + 2, kHeaderBytes - 2 + length) != crc) {
      ++stats_.crc_errors;
      pos_ += 1;
      stats_.garbage_bytes += 1;
      continue;
    }
    if (version != kProtocolVersion) {
      ++stats_.bad_version;
      pos_ += total;
      continue;
    }
    Frame f;
    f.type = static_cast<MessageType>(p[3]);
    f.sequence = le32(p + 6);
    f.payload.assign(p + kHeaderBytes, p + kHeaderBytes + length);
    pos_ += total;
    ++stats_.frames;
    if (last_sequence_ && f.sequence != *last_sequence_ + 1) {
      const std::uint32_t expected = *last_sequence_ + 1;
      // A jump forward by less than 2^31 is a gap; anything else is a restart
      // of the counter by the unit, reported as a gap of zero frames.
      SequenceGap g{expected, f.sequence};
      ++stats_.sequence_gaps;
      if (g.missing() < (1u << 31)) stats_.missing_frames += g.missing();
      gaps_.push_back(g);
    }
    last_sequence_ = f.sequence;
    ready_.push_back(std::move(f));
  }
}

bool Parser::next(Frame& out) {
  if (ready_pos_ >= ready_.size()) {
    ready_.clear();
    ready_pos_ = 0;
    return false;
  }
  out = std::move(ready_[ready_pos_++]);
  return true;
}

std::vector<SequenceGap> Parser::take_gaps() {
  std::vector<SequenceGap> g;
  g.swap(gaps_);
  return g;
}

void Parser::reset_stream() {
  stats_.garbage_bytes += buffer_.size() - pos_;
  buffer_.clear();
  pos_ = 0;
  last_sequence_.reset();
}

}  // namespace rinscal::link
