#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "rinscal/io/link/protocol.h"

using namespace rinscal;
using namespace rinscal::link;

namespace {

Sample some_sample(std::uint32_t i) {
  Sample s;
  s.index = i;
  s.sample.t_s = 0.005 * (i + 1);
  s.sample.dtheta_rad = Vec3(1e-8 * i, -2.5e-9, 3.0e-7);
  s.sample.dv_m_s = Vec3(1e-4, -2e-4, 0.049 + 1e-9 * i);
  s.sample.outer_rad = 0.25 * i;
  s.sample.inner_rad = -1.0;
  s.status = kStatusMoving | kStatusStreaming;
  s.temperature_cdeg = 2537;
  return s;
}

std::vector<Frame> parse_all(Parser& p, const std::vector<std::uint8_t>& bytes, std::size_t chunk = 0) {
  if (chunk == 0) {
    p.feed(bytes);
  } else {
    for (std::size_t i = 0; i < bytes.size(); i += chunk)
      p.feed(bytes.data() + i, std::min(chunk, bytes.size() - i));
  }
  std::vector<Frame> out;
  Frame f;
  while (p.next(f)) out.push_back(f);
  return out;
}

Frame one_frame(const std::vector<std::uint8_t>& bytes) {
  Parser p;
  const auto frames = parse_all(p, bytes);
  EXPECT_EQ(frames.size(), 1u);
  return frames.empty() ? Frame{} : frames[0];
}

}  // namespace

TEST(Protocol, EveryMessageRoundTrips) {
  Hello h{1, 1, "rinscal 0.1.0"};
  EXPECT_EQ(decode_hello(one_frame(encode(h, 7))), h);

  Identify id;
  id.serial = "RINS-0042";
  id.model = "RINS-E dual-axis emulator";
  id.firmware = "emu-1.0";
  id.rate_hz = 200.0;
  id.raw_units = RawUnits::Pulses;
  id.gyro_nominal_scale = Vec3(4.8e-6, 4.9e-6, 5e-6);
  id.accel_nominal_scale = Vec3(1e-5, 1.1e-5, 1.2e-5);
  id.has_encoders = true;
  id.latitude_rad = 0.69;
  id.longitude_rad = 2.03;
  id.height_m = 50.0;
  id.gyro_arw_rad_sqrt_s = 1.45e-7;
  id.accel_vrw_m_s_sqrt_s = 1.96e-4;
  id.gyro_quantum_rad = 9.7e-7;
  const Frame idf = one_frame(encode(id, 1));
  EXPECT_EQ(idf.type, MessageType::Identify);
  EXPECT_EQ(idf.sequence, 1u);
  EXPECT_EQ(decode_identify(idf), id);
  EXPECT_FALSE(decode_hello(idf)) << "another type's decoder refuses the frame";

  EXPECT_EQ(decode_stream(one_frame(encode(Stream{false}, 2))), Stream{false});
  const Sample s = some_sample(42);
  EXPECT_EQ(decode_sample(one_frame(encode(s, 3))), s);
  Sample no_enc = s;
  no_enc.sample.outer_rad = no_enc.sample.inner_rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decode_sample(one_frame(encode(no_enc, 3))), no_enc);

  GimbalCommand c{9, CommandAction::Rotate, GimbalAxis::Inner, -180.0, 20.0, 20.0};
  EXPECT_EQ(decode_command(one_frame(encode(c, 4))), c);
  GimbalCommand home{10, CommandAction::Home, GimbalAxis::Outer, 0, 0, 0};
  EXPECT_EQ(decode_command(one_frame(encode(home, 5))), home);
  CommandAck a{9, AckState::Rejected, 12.5, "rate above the gimbal limit"};
  EXPECT_EQ(decode_ack(one_frame(encode(a, 6))), a);
  Status st{12.5, kStatusQueued, 1.5, -0.5, -120, 12345};
  EXPECT_EQ(decode_status(one_frame(encode(st, 7))), st);
  Error e{ErrorCode::UnsupportedVersion, "protocol 2 not supported"};
  EXPECT_EQ(decode_error(one_frame(encode(e, 8))), e);
}

TEST(Protocol, FrameLayoutIsLittleEndianWithCrcAfterTheSync) {
  const auto b = encode(Stream{true}, 0x01020304u);
  ASSERT_EQ(b.size(), kHeaderBytes + 1 + kCrcBytes);
  EXPECT_EQ(b[0], 0xA5);
  EXPECT_EQ(b[1], 0x5A);
  EXPECT_EQ(b[2], kProtocolVersion);
  EXPECT_EQ(b[3], 0x03);
  EXPECT_EQ(b[4], 1);
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 0x04);
  EXPECT_EQ(b[9], 0x01);
  EXPECT_EQ(b[10], 1);
  const std::uint32_t crc = crc32_of(b.data() + 2, 9);
  EXPECT_EQ(b[11], crc & 0xFF);
  EXPECT_EQ(b[14], crc >> 24);
  EXPECT_EQ(encode(some_sample(0), 0).size(), kHeaderBytes + 80 + kCrcBytes);
}

TEST(Protocol, ByteByByteEqualsAllAtOnce) {
  std::vector<std::uint8_t> bytes;
  for (std::uint32_t i = 0; i < 50; ++i) {
    const auto f = encode(some_sample(i), i);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  Parser a, b;
  const auto fa = parse_all(a, bytes), fb = parse_all(b, bytes, 1);
  ASSERT_EQ(fa.size(), 50u);
  ASSERT_EQ(fb.size(), 50u);
  for (std::size_t i = 0; i < 50; ++i)
    EXPECT_EQ(decode_sample(fb[i]), some_sample(static_cast<std::uint32_t>(i)));
  EXPECT_EQ(b.stats().garbage_bytes, 0u);
  EXPECT_EQ(b.stats().sequence_gaps, 0u);
  EXPECT_EQ(b.buffered(), 0u);
}

TEST(Protocol, ParserResynchronisesAfterGarbage) {
  std::mt19937 rng(5);
  std::vector<std::uint8_t> bytes;
  std::size_t garbage = 0;
  for (std::uint32_t i = 0; i < 200; ++i) {
    // Random garbage between frames, sync bytes included on purpose.
    const int n = static_cast<int>(rng() % 20);
    for (int k = 0; k < n; ++k) bytes.push_back(k % 7 == 0 ? kSync0 : static_cast<std::uint8_t>(rng()));
    garbage += static_cast<std::size_t>(n);
    const auto f = encode(some_sample(i), i);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  Parser p;
  const auto frames = parse_all(p, bytes, 37);
  ASSERT_EQ(frames.size(), 200u);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i].sequence, i);
  EXPECT_EQ(p.stats().garbage_bytes, garbage);
  EXPECT_EQ(p.stats().sequence_gaps, 0u);
}

TEST(Protocol, BadCrcIsRejectedAndTheNextFrameFound) {
  auto good0 = encode(some_sample(0), 0), bad = encode(some_sample(1), 1), good2 = encode(some_sample(2), 2);
  bad[20] ^= 0x10;  // a payload bit
  std::vector<std::uint8_t> bytes = good0;
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  bytes.insert(bytes.end(), good2.begin(), good2.end());
  Parser p;
  const auto frames = parse_all(p, bytes);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].sequence, 0u);
  EXPECT_EQ(frames[1].sequence, 2u);
  EXPECT_EQ(p.stats().crc_errors, 1u);
  EXPECT_EQ(p.stats().sequence_gaps, 1u);
  EXPECT_EQ(p.stats().missing_frames, 1u);
}

TEST(Protocol, CorruptedLengthFieldCostsOnlyItsFrame) {
  // The length of frame 1 grows to the maximum: the parser waits for that
  // many bytes, the CRC fails, and it resumes right after frame 1's sync,
  // finding frames 2..9 that it had buffered meanwhile.
  std::vector<std::uint8_t> bytes;
  for (std::uint32_t i = 0; i < 10; ++i) {
    auto f = encode(some_sample(i), i);
    if (i == 1) {
      f[4] = static_cast<std::uint8_t>(kMaxPayload & 0xFF);
      f[5] = static_cast<std::uint8_t>(kMaxPayload >> 8);
    }
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  Parser p;
  const auto frames = parse_all(p, bytes, 13);
  ASSERT_EQ(frames.size(), 9u);
  EXPECT_EQ(frames[1].sequence, 2u);
  EXPECT_EQ(p.stats().crc_errors, 1u);
}

TEST(Protocol, HugeLengthFieldIsRefusedWithoutBuffering) {
  std::vector<std::uint8_t> bytes = {kSync0, kSync1, kProtocolVersion, 0x10, 0xFF, 0xFF, 0, 0, 0, 0};
  const auto good = encode(some_sample(3), 3);
  bytes.insert(bytes.end(), good.begin(), good.end());
  Parser p;
  const auto frames = parse_all(p, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].sequence, 3u);
  EXPECT_EQ(p.stats().oversize, 1u);
  EXPECT_EQ(p.buffered(), 0u);
}

TEST(Protocol, TruncatedFrameWaitsAndThenCompletes) {
  const auto f = encode(some_sample(1), 1);
  Parser p;
  p.feed(f.data(), f.size() - 1);
  Frame out;
  EXPECT_FALSE(p.next(out));
  EXPECT_EQ(p.buffered(), f.size() - 1);
  p.feed(f.data() + f.size() - 1, 1);
  ASSERT_TRUE(p.next(out));
  EXPECT_EQ(decode_sample(out), some_sample(1));
  // A truncated frame followed by a new connection is discarded.
  p.feed(f.data(), 30);
  p.reset_stream();
  EXPECT_EQ(p.buffered(), 0u);
  p.feed(encode(some_sample(7), 70));
  ASSERT_TRUE(p.next(out));
  EXPECT_EQ(out.sequence, 70u);
  EXPECT_EQ(p.stats().sequence_gaps, 0u) << "the first frame after reset_stream is not compared";
}

TEST(Protocol, SequenceGapsAreReported) {
  std::vector<std::uint8_t> bytes;
  for (std::uint32_t seq : {0u, 1u, 2u, 5u, 6u, 100u}) {
    const auto f = encode(some_sample(seq), seq);
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  Parser p;
  EXPECT_EQ(parse_all(p, bytes).size(), 6u);
  const auto gaps = p.take_gaps();
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].expected, 3u);
  EXPECT_EQ(gaps[0].missing(), 2u);
  EXPECT_EQ(gaps[1].missing(), 93u);
  EXPECT_EQ(p.stats().missing_frames, 95u);
  EXPECT_TRUE(p.take_gaps().empty());
}

TEST(Protocol, MalformedPayloadsAreRefused) {
  Frame f;
  f.type = MessageType::ImuSample;
  f.payload.assign(79, 0);
  EXPECT_FALSE(decode_sample(f)) << "short payload";
  f.payload.assign(81, 0);
  EXPECT_FALSE(decode_sample(f)) << "long payload";
  f.type = MessageType::GimbalCommand;
  f.payload.assign(30, 0);
  f.payload[4] = 7;  // no such action
  EXPECT_FALSE(decode_command(f));
  f.type = MessageType::Hello;
  f.payload = {1, 1, 200};  // string longer than the payload
  EXPECT_FALSE(decode_hello(f));
  // An over-long string is cut at kMaxText on encoding.
  Hello h{1, 1, std::string(300, 'x')};
  const auto back = decode_hello(one_frame(encode(h, 0)));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->client.size(), kMaxText);
}

TEST(Protocol, RandomBytesNeverCrashAndYieldNoFrames) {
  std::mt19937 rng(11);
  std::vector<std::uint8_t> bytes(200000);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() % 4 == 0 ? (rng() % 2 ? kSync0 : kSync1) : rng());
  Parser p;
  EXPECT_EQ(parse_all(p, bytes, 1000).size(), 0u);
  EXPECT_LE(p.buffered(), kHeaderBytes + kMaxPayload + kCrcBytes);
}
