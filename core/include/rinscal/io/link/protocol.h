#pragma once
// The RINS link protocol "rinscal-link/1" (byte tables in docs/protocol.md):
// framed little-endian messages with a sync word, message type, payload
// length, sequence number and CRC-32. Pure encode/decode and a streaming
// parser that resynchronises after garbage; no I/O, no Qt.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rinscal/gimbal/path.h"
#include "rinscal/nav/imu.h"

namespace rinscal::link {

inline constexpr std::uint8_t kSync0 = 0xA5, kSync1 = 0x5A;
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderBytes = 10;  // sync 2, version 1, type 1, length 2, sequence 4
inline constexpr std::size_t kCrcBytes = 4;
// Longest payload any message may declare; a length field above this is damage.
inline constexpr std::size_t kMaxPayload = 512;
inline constexpr std::size_t kMaxText = 64;  // bytes of a string field (longer ones are cut)

enum class MessageType : std::uint8_t {
  Hello = 0x01,     // host -> unit
  Identify = 0x02,  // unit -> host
  Stream = 0x03,    // host -> unit: start or stop the sample stream
  ImuSample = 0x10,
  GimbalCommand = 0x20,  // host -> unit
  CommandAck = 0x21,     // unit -> host
  Status = 0x30,         // both ways: heartbeat
  Error = 0x3F,
};
const char* to_string(MessageType type);

struct Hello {
  std::uint8_t min_version = kProtocolVersion, max_version = kProtocolVersion;
  std::string client;  // e.g. "rinscal 0.1.0"
  bool operator==(const Hello& o) const;
};

enum class RawUnits : std::uint8_t { Increments = 0, Pulses = 1 };

struct Identify {
  std::uint8_t version = kProtocolVersion;  // the version the unit speaks
  std::string serial, model, firmware;
  double rate_hz = 0.0;
  RawUnits raw_units = RawUnits::Increments;
  Vec3 gyro_nominal_scale = Vec3::Ones();   // rad per pulse (1 for increments)
  Vec3 accel_nominal_scale = Vec3::Ones();  // m/s per pulse (1 for increments)
  bool has_encoders = true;
  // The site the unit is configured for, and its datasheet noise.
  double latitude_rad = 0.0, longitude_rad = 0.0, height_m = 0.0;
  double gyro_arw_rad_sqrt_s = 0.0, accel_vrw_m_s_sqrt_s = 0.0;
  double gyro_quantum_rad = 0.0, accel_quantum_m_s = 0.0;
  bool operator==(const Identify& o) const;
};

struct Stream {
  bool start = true;
  bool operator==(const Stream& o) const { return start == o.start; }
};

// Status bits of a sample and of a status message.
enum StatusBits : std::uint16_t {
  kStatusMoving = 1u << 0,  // the gimbal is executing a command
  kStatusQueued = 1u << 1,  // commands are waiting
  kStatusFault = 1u << 2,   // sensor or gimbal fault
  kStatusHoming = 1u << 3,  // a go-home is running
  kStatusStreaming = 1u << 4
};

struct Sample {
  std::uint32_t index = 0;  // sample counter since the stream started (wraps)
  ImuSample sample;         // t_s, increments (or pulse counts, RawUnits), encoder angles (NaN: none)
  std::uint16_t status = 0;
  std::int16_t temperature_cdeg = 0;  // 0.01 degC
  bool operator==(const Sample& o) const;
};

enum class CommandAction : std::uint8_t { Rotate = 0, Stop = 1, Home = 2 };

struct GimbalCommand {
  std::uint32_t id = 0;
  CommandAction action = CommandAction::Rotate;
  GimbalAxis axis = GimbalAxis::Outer;
  double angle_deg = 0.0, rate_deg_s = 0.0, accel_deg_s2 = 0.0;  // Rotate only
  bool operator==(const GimbalCommand& o) const;
};

enum class AckState : std::uint8_t { Accepted = 0, Started = 1, Completed = 2, Rejected = 3 };

struct CommandAck {
  std::uint32_t id = 0;
  AckState state = AckState::Accepted;
  double t_s = 0.0;  // unit time of the event
  std::string reason;
  bool operator==(const CommandAck& o) const;
};

struct Status {
  double t_s = 0.0;
  std::uint16_t flags = 0;
  double outer_rad = 0.0, inner_rad = 0.0;  // encoder angles
  std::int16_t temperature_cdeg = 0;        // 0.01 degC
  std::uint32_t frames_sent = 0;
  bool operator==(const Status& o) const;
};

enum class ErrorCode : std::uint16_t {
  Unknown = 0,
  UnsupportedVersion = 1,
  BadMessage = 2,
  CommandRejected = 3,
  Fault = 4
};

struct Error {
  ErrorCode code = ErrorCode::Unknown;
  std::string message;
  bool operator==(const Error& o) const { return code == o.code && message == o.message; }
};

// A complete frame as it came off the wire.
struct Frame {
  MessageType type = MessageType::Status;
  std::uint32_t sequence = 0;
  std::vector<std::uint8_t> payload;
};

// Encoders: the whole frame, ready to send.
std::vector<std::uint8_t> encode_frame(MessageType type, std::uint32_t sequence,
                                       const std::vector<std::uint8_t>& payload);
std::vector<std::uint8_t> encode(const Hello& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const Identify& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const Stream& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const Sample& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const GimbalCommand& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const CommandAck& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const Status& m, std::uint32_t sequence);
std::vector<std::uint8_t> encode(const Error& m, std::uint32_t sequence);

// Decoders of a payload: nullopt when the frame has another type or the
// payload has the wrong size or invalid fields.
std::optional<Hello> decode_hello(const Frame& f);
std::optional<Identify> decode_identify(const Frame& f);
std::optional<Stream> decode_stream(const Frame& f);
std::optional<Sample> decode_sample(const Frame& f);
std::optional<GimbalCommand> decode_command(const Frame& f);
std::optional<CommandAck> decode_ack(const Frame& f);
std::optional<Status> decode_status(const Frame& f);
std::optional<Error> decode_error(const Frame& f);

// What a parser has seen; all counters since construction or reset_sequence.
struct ParserStats {
  std::uint64_t bytes = 0;           // fed
  std::uint64_t frames = 0;          // complete with a good CRC
  std::uint64_t garbage_bytes = 0;   // skipped while looking for a frame
  std::uint64_t crc_errors = 0;      // frames rejected for their CRC
  std::uint64_t oversize = 0;        // length fields above kMaxPayload
  std::uint64_t bad_version = 0;     // frames of another protocol version (rejected)
  std::uint64_t sequence_gaps = 0;   // places where sequence numbers jumped
  std::uint64_t missing_frames = 0;  // frames missing at those places
};

// Where sequence numbers jumped: expected `expected`, got `got`.
struct SequenceGap {
  std::uint32_t expected = 0, got = 0;
  std::uint32_t missing() const { return got - expected; }
};

// Streaming parser: feed bytes as they arrive, take frames out. Bytes that
// cannot start a frame are skipped (counted); a frame with a bad CRC, a bad
// version or an oversize length is rejected and the search resumes one byte
// after its sync word, so a damaged frame never hides the good ones after it.
// Memory is bounded: at most one maximal frame is buffered.
class Parser {
 public:
  // Appends bytes; frames found are queued for next().
  void feed(const std::uint8_t* data, std::size_t size);
  void feed(const std::vector<std::uint8_t>& bytes) { feed(bytes.data(), bytes.size()); }
  // The next complete frame, in arrival order.
  bool next(Frame& out);
  const ParserStats& stats() const { return stats_; }
  // Gaps found since the last call.
  std::vector<SequenceGap> take_gaps();
  // A new connection: discard partial input and forget the last sequence
  // number (the first frame after it is not compared). Counters are kept.
  void reset_stream();
  std::size_t buffered() const { return buffer_.size() - pos_; }

 private:
  void scan();
  std::vector<std::uint8_t> buffer_;
  std::size_t pos_ = 0;
  std::vector<Frame> ready_;
  std::size_t ready_pos_ = 0;
  std::optional<std::uint32_t> last_sequence_;
  std::vector<SequenceGap> gaps_;
  ParserStats stats_;
};

std::uint32_t crc32_of(const std::uint8_t* data, std::size_t size);

}  // namespace rinscal::link
