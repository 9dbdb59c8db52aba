#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "test_files.h"

using namespace rinscal;
using rinscal::test::read_file;
using rinscal::test::test_dir;
using rinscal::test::write_file;

namespace {

// Bytes in a block of n samples with 7 or 9 doubles each (docs/formats.md).
std::uint64_t block_bytes(std::size_t n, bool gimbal) { return 12 + n * (gimbal ? 9 : 7) * 8; }

std::string error_of(const std::string& path) {
  try {
    read_native_log(path);
  } catch (const LogError& e) {
    return e.what();
  }
  return "(no error)";
}

// A file header with the given JSON text, a correct CRC and version 1.
std::string file_header(const std::string& json) {
  std::string h(kNativeLogMagic, sizeof kNativeLogMagic);
  h += '\x01';
  h += '\x00';
  const auto n = static_cast<std::uint32_t>(json.size());
  for (int i = 0; i < 4; ++i) h += static_cast<char>(n >> (8 * i));
  h += json;
  const auto crc = static_cast<std::uint32_t>(
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(h.data()), static_cast<uInt>(h.size())));
  for (int i = 0; i < 4; ++i) h += static_cast<char>(crc >> (8 * i));
  return h;
}

}  // namespace

TEST(NativeLog, RoundTripIsBitIdentical) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(2500, true);
  log.header.raw_units = "pulses";
  log.header.gyro_nominal_scale = Vec3(1.1e-6, 1.2e-6, 1.3e-6);
  log.header.accel_nominal_scale = Vec3(2.1e-5, 2.2e-5, 2.3e-5);
  const std::string path = (dir / "a.rlog").string();
  write_native_log(log, path, 1000);
  RecoveryReport report;
  const ImuLog back = read_native_log(path, &report);
  test::expect_same_samples(back.samples, log.samples);
  EXPECT_EQ(back.header.rate_hz, log.header.rate_hz);
  EXPECT_TRUE(test::same_bits(back.header.site.latitude_rad, log.header.site.latitude_rad));
  EXPECT_TRUE(test::same_bits(back.header.site.longitude_rad, log.header.site.longitude_rad));
  EXPECT_EQ(back.header.site.height_m, log.header.site.height_m);
  EXPECT_EQ(back.header.unit_serial, "RINS-0042");
  EXPECT_EQ(back.header.raw_units, "pulses");
  EXPECT_EQ(back.header.gyro_nominal_scale, log.header.gyro_nominal_scale);
  EXPECT_EQ(back.header.accel_nominal_scale, log.header.accel_nominal_scale);
  EXPECT_TRUE(back.header.has_gimbal);
  EXPECT_EQ(back.header.metadata, log.header.metadata);
  EXPECT_TRUE(report.clean());
  EXPECT_EQ(report.blocks, 3u);
  EXPECT_EQ(report.samples, 2500u);
  EXPECT_EQ(report.valid_end, report.file_size);
  EXPECT_TRUE(back.warnings.empty());
}

TEST(NativeLog, TemperatureRoundTripsBitForBitInVersion2) {
  const auto dir = test_dir();
  for (const bool gimbal : {false, true}) {
    ImuLog log = test::random_log(2500, gimbal);
    test::add_temperature(log);
    // A sample the unit sent without a reading stays absent, not 0 degC.
    log.samples[7].temperature_c = std::numeric_limits<double>::quiet_NaN();
    const std::string path = (dir / "t.rlog").string();
    write_native_log(log, path, 1000);
    const std::string bytes = read_file(path);
    EXPECT_EQ(bytes[8], '\x02');
    EXPECT_EQ(bytes[9], '\x00');
    EXPECT_NE(bytes.find(R"("dv_z",)" + std::string(gimbal ? R"("outer_rad","inner_rad",)" : "") +
                         R"("temperature_c"])"),
              std::string::npos);
    // Header, then 3 blocks of 8 or 10 doubles a sample.
    const std::size_t doubles = gimbal ? 10 : 8;
    RecoveryReport report;
    const ImuLog back = read_native_log(path, &report);
    EXPECT_EQ(report.file_size, report.valid_end);
    EXPECT_EQ(report.file_size - (3 * 12 + 2500 * doubles * 8),
              static_cast<std::uint64_t>(bytes.find("RBLK")));
    EXPECT_TRUE(back.header.has_temperature);
    EXPECT_EQ(back.header.has_gimbal, gimbal);
    test::expect_same_samples(back.samples, log.samples);
    EXPECT_TRUE(std::isnan(back.samples[7].temperature_c));
    EXPECT_EQ(back.samples[8].temperature_c, log.samples[8].temperature_c);
    EXPECT_EQ(back.warnings,
              std::vector<std::string>{path + ": 1 sample without a temperature, the first at t = 0.008 s"});
  }
}

// A recorder stores what the unit sent: an absurd reading is kept and
// reported, and the log still reads whole (the CSV reader refuses one).
TEST(NativeLog, AbsurdTemperaturesAreReportedNotRefused) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(2500, false);
  test::add_temperature(log);
  log.samples[10].temperature_c = 250.0;
  log.samples[11].temperature_c = -std::numeric_limits<double>::infinity();
  log.samples[2000].temperature_c = -100.5;
  const std::string path = (dir / "hot.rlog").string();
  write_native_log(log, path);
  const ImuLog back = read_native_log(path);
  test::expect_same_samples(back.samples, log.samples);
  EXPECT_EQ(
      back.warnings,
      std::vector<std::string>{
          path + ": 3 samples with a temperature outside -100..200 degC, the first 250 degC at t = 0.011 s"});
}

namespace {

// A version 1 file: the version 2 bytes of a log without temperature (the
// layouts are the same), with the version and the header CRC of version 1.
void make_version_1(const std::string& path) {
  std::string bytes = read_file(path);
  ASSERT_EQ(bytes[8], '\x02');
  std::uint32_t length = 0;
  for (int i = 0; i < 4; ++i) length |= std::uint32_t{static_cast<unsigned char>(bytes[10 + i])} << (8 * i);
  const std::string json = bytes.substr(14, length);
  ASSERT_EQ(json.find("temperature"), std::string::npos);
  const std::string v1 = file_header(json);
  ASSERT_EQ(v1.size(), 14 + length + 4);
  bytes.replace(0, v1.size(), v1);
  write_file(path, bytes);
}

}  // namespace

TEST(NativeLog, Version1StillReadsWithoutTemperature) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(2500, true);
  const std::string path = (dir / "v1.rlog").string();
  write_native_log(log, path, 1000);
  make_version_1(path);
  ASSERT_EQ(read_file(path)[8], '\x01');
  RecoveryReport report;
  const ImuLog back = read_native_log(path, &report);
  EXPECT_TRUE(report.clean());
  EXPECT_EQ(report.samples, 2500u);
  EXPECT_FALSE(back.header.has_temperature);
  EXPECT_TRUE(back.header.has_gimbal);
  test::expect_same_samples(back.samples, log.samples);
  EXPECT_TRUE(std::isnan(back.samples[0].temperature_c));

  // A recorder continuing a version 1 log keeps its layout.
  {
    NativeLogWriter w = NativeLogWriter::append_to(path, 1000);
    ImuSample s = log.samples.back();
    s.t_s += 0.001;
    w.append(s);
    w.close();
  }
  const ImuLog longer = read_native_log(path);
  EXPECT_EQ(longer.samples.size(), 2501u);
  EXPECT_EQ(read_file(path)[8], '\x01');
}

// The filter does not use the temperature: a 600 s session calibrates to
// the same bits from a version 1 log, from version 2 with a temperature
// ramp, and from IMU CSV with and without the column.
TEST(NativeLog, OldLogsAndCsvWithoutTemperatureCalibrateAsLogsWithIt) {
  const auto dir = test_dir();
  Scenario sc = default_scenario();
  sc.rate_hz = 200.0;
  sc.duration_s = 600.0;
  sc.path.steps.resize(6);
  sc.path.end_s = 600.0;
  const ImuLog plain = simulate_log(sc);
  ImuLog warm = plain;
  warm.header.has_temperature = true;
  for (ImuSample& s : warm.samples) s.temperature_c = 15.0 + 15.0 * s.t_s / sc.duration_s;
  const std::string v1 = (dir / "v1.rlog").string(), v2 = (dir / "v2.rlog").string(),
                    csv = (dir / "plain.csv").string(), csv_t = (dir / "warm.csv").string();
  write_native_log(plain, v1);
  make_version_1(v1);
  write_native_log(warm, v2);
  write_imu_csv(plain, csv);
  write_imu_csv(warm, csv_t);
  CalibrationSettings cs;
  cs.rounds = 1;
  cs.filter.filter_rate_hz = 50.0;
  cs.check_model = false;
  const auto calibrate = [&](const std::string& path) {
    const ImuLog log = read_log(path);
    EXPECT_EQ(log.header.has_temperature, path == v2 || path == csv_t) << path;
    EXPECT_EQ(log.samples.size(), 120000u) << path;
    Calibrator cal(log.header.site, cs);
    for (const ImuSample& s : log.samples) cal.push(s);
    CalibrationResult r = cal.run();
    EXPECT_TRUE(r.ok) << path << ": " << r.error;
    return r;
  };
  const CalibrationResult r1 = calibrate(v1), r2 = calibrate(v2), rc = calibrate(csv), rct = calibrate(csv_t);
  EXPECT_EQ(r1.estimate.to_vector(), r2.estimate.to_vector());
  EXPECT_EQ(r1.sigma.to_vector(), r2.sigma.to_vector());
  EXPECT_EQ(rc.estimate.to_vector(), rct.estimate.to_vector());
  EXPECT_EQ(rc.sigma.to_vector(), rct.sigma.to_vector());
  // And it is a calibration: the gyro biases of the simulated unit within 3 sigma.
  for (int i = 0; i < 3; ++i) {
    const double err = r1.estimate.gyro_bias[i] - sc.truth.gyro_bias[i];
    std::printf("gyro bias %d: error %.3g deg/h, sigma %.3g deg/h\n", i, units::to_deg_per_h(err),
                units::to_deg_per_h(r1.sigma.gyro_bias[i]));
    EXPECT_LE(std::abs(err), 3.0 * r1.sigma.gyro_bias[i]) << i;
  }
}

TEST(NativeLog, PulseLogsConvertToIncrementsWithTheNominalScales) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(10, false);
  log.header.raw_units = "pulses";
  log.header.gyro_nominal_scale = Vec3(1e-6, 2e-6, 4e-6);
  log.header.accel_nominal_scale = Vec3(1e-5, 2e-5, 4e-5);
  for (ImuSample& s : log.samples) s.dtheta_rad = s.dv_m_s = Vec3(3, -5, 7);  // counts
  write_native_log(log, (dir / "p.rlog").string());
  ImuLog back = read_native_log((dir / "p.rlog").string());
  EXPECT_EQ(back.samples[4].dtheta_rad, Vec3(3, -5, 7));  // stored as recorded
  convert_to_increments(back);
  EXPECT_EQ(back.header.raw_units, "increments");
  EXPECT_EQ(back.header.gyro_nominal_scale, Vec3::Ones());
  // One multiplication each, exact to the last bit.
  EXPECT_EQ(back.samples[4].dtheta_rad, Vec3(3 * 1e-6, -5 * 2e-6, 7 * 4e-6));
  EXPECT_EQ(back.samples[4].dv_m_s, Vec3(3 * 1e-5, -5 * 2e-5, 7 * 4e-5));
  EXPECT_EQ(back.samples[4].t_s, log.samples[4].t_s);
}

TEST(NativeLog, ReaderStreamsBlockByBlock) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(2500, false);
  write_native_log(log, (dir / "a.rlog").string(), 1000);
  NativeLogReader reader((dir / "a.rlog").string());
  std::vector<ImuSample> block;
  std::vector<std::size_t> sizes;
  while (reader.next_block(block)) sizes.push_back(block.size());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1000, 1000, 500}));
  EXPECT_FALSE(reader.header().has_gimbal);
}

TEST(NativeLog, WriterFlushesEveryBlockAndOnFlush) {
  const auto dir = test_dir();
  const std::string path = (dir / "rec.rlog").string();
  const ImuLog log = test::random_log(1500, false);
  NativeLogWriter w(path, log.header, 1000);
  for (const ImuSample& s : log.samples) w.append(s);
  EXPECT_EQ(read_native_log(path).samples.size(), 1000u);  // the 500 are still buffered
  w.sync();
  EXPECT_EQ(w.samples_in_file(), 1500u);
  test::expect_same_samples(read_native_log(path).samples, log.samples);
  w.close();
}

TEST(NativeLog, TruncationAnywhereInTheLastBlockKeepsEveryEarlierBlock) {
  const auto dir = test_dir();
  const std::string path = (dir / "t.rlog").string();
  const ImuLog log = test::random_log(300, true);
  write_native_log(log, path, 100);
  const std::uint64_t size = std::filesystem::file_size(path);
  const std::uint64_t last = size - block_bytes(100, true);
  const std::vector<ImuSample> first(log.samples.begin(), log.samples.begin() + 200);
  for (std::uint64_t cut = size - 1; cut >= last; --cut) {
    std::filesystem::resize_file(path, cut);
    RecoveryReport report;
    const ImuLog back = read_native_log(path, &report);
    ASSERT_EQ(back.samples.size(), 200u) << "cut at " << cut;
    test::expect_same_samples(back.samples, first);
    ASSERT_EQ(report.blocks, 2u);
    ASSERT_EQ(report.valid_end, last);
    if (cut == last) {
      ASSERT_TRUE(report.clean());
      continue;
    }
    ASSERT_EQ(report.skipped.size(), 1u) << cut;
    EXPECT_EQ(report.skipped[0].offset, last);
    EXPECT_EQ(report.skipped[0].length, cut - last);
    // Once the count field is there the loss is known exactly (100 samples).
    if (cut >= last + 8) {
      EXPECT_EQ(report.skipped[0].samples, 100u) << cut;
      EXPECT_FALSE(report.skipped[0].samples_estimated);
    }
  }
}

TEST(NativeLog, CorruptMiddleBlockIsSkippedAndReported) {
  const auto dir = test_dir();
  const std::string path = (dir / "c.rlog").string();
  const ImuLog log = test::random_log(500, false);
  write_native_log(log, path, 100);
  std::string bytes = read_file(path);
  const std::uint64_t header = bytes.size() - 5 * block_bytes(100, false);
  const std::uint64_t third = header + 2 * block_bytes(100, false);
  bytes[third + 8 + 1234] ^= 0x10;  // one bit of a sample in the third block
  write_file(path, bytes);

  RecoveryReport report;
  const ImuLog back = read_native_log(path, &report);
  std::vector<ImuSample> expected(log.samples.begin(), log.samples.begin() + 200);
  expected.insert(expected.end(), log.samples.begin() + 300, log.samples.end());
  test::expect_same_samples(back.samples, expected);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_EQ(report.skipped[0].offset, third);
  EXPECT_EQ(report.skipped[0].length, block_bytes(100, false));
  EXPECT_EQ(report.skipped[0].samples, 100u);
  EXPECT_FALSE(report.skipped[0].samples_estimated);
  EXPECT_EQ(report.skipped[0].reason, "checksum mismatch");
  EXPECT_EQ(report.blocks, 4u);
  // The lost block is also a gap, so that integration restarts across it.
  ASSERT_EQ(back.gaps.size(), 1u);
  EXPECT_EQ(back.gaps[0].missing_samples, 100u);
  ASSERT_EQ(back.warnings.size(), 2u);
  EXPECT_EQ(back.warnings[0], path + ": byte " + std::to_string(third) +
                                  ": skipped 5612 bytes (100 samples): checksum mismatch");
}

TEST(NativeLog, CorruptSampleCountIsSkippedWithAnEstimate) {
  const auto dir = test_dir();
  const std::string path = (dir / "n.rlog").string();
  write_native_log(test::random_log(300, false), path, 100);
  std::string bytes = read_file(path);
  const std::uint64_t second = bytes.size() - 2 * block_bytes(100, false);
  bytes[second + 7] = '\x7f';  // count becomes ~2^31
  write_file(path, bytes);
  RecoveryReport report;
  EXPECT_EQ(read_native_log(path, &report).samples.size(), 200u);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_EQ(report.skipped[0].offset, second);
  EXPECT_EQ(report.skipped[0].reason, "block declares 2130706532 samples (at most 100)");
  EXPECT_TRUE(report.skipped[0].samples_estimated);
  EXPECT_EQ(report.skipped[0].samples, 100u);  // 5612 bytes / 56 bytes per sample, rounded down
}

TEST(NativeLog, AppendAfterCrashCutsTheTornTail) {
  const auto dir = test_dir();
  const std::string path = (dir / "a.rlog").string();
  const ImuLog log = test::random_log(400, false);
  write_native_log(ImuLog{log.header, {log.samples.begin(), log.samples.begin() + 200}, {}, {}}, path, 100);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);  // tear the second block
  RecoveryReport report;
  {
    NativeLogWriter w = NativeLogWriter::append_to(path, 100, &report);
    EXPECT_EQ(w.samples_in_file(), 100u);
    for (std::size_t i = 100; i < 400; ++i) w.append(log.samples[i]);
    w.close();
  }
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_EQ(report.skipped[0].samples, 100u);
  RecoveryReport after;
  test::expect_same_samples(read_native_log(path, &after).samples, log.samples);
  EXPECT_TRUE(after.clean());
}

TEST(NativeLog, AbsurdOrForeignHeadersAreRefused) {
  const auto dir = test_dir();
  const std::string p = (dir / "h.rlog").string();
  const std::string good =
      R"({"rate_hz":1000,"latitude_rad":0.7,"longitude_rad":2,"height_m":50,"unit_serial":"","raw_units":"increments",)"
      R"("gyro_nominal_scale":[1,1,1],"accel_nominal_scale":[1,1,1],)"
      R"("columns":["t_s","dtheta_x","dtheta_y","dtheta_z","dv_x","dv_y","dv_z"],"metadata":[],)";
  write_file(p, file_header(good + R"("max_block_samples":1000})"));
  EXPECT_EQ(read_native_log(p).samples.size(), 0u);

  write_file(p, file_header(good + R"("max_block_samples":1000000000})"));
  EXPECT_EQ(error_of(p), p + ": byte 14: header: max_block_samples 1000000000 is absurd (at most 65536)");

  std::string huge = file_header(good + R"("max_block_samples":1000})");
  huge[10] = huge[11] = huge[12] = '\xff';
  huge[13] = '\x7f';
  write_file(p, huge);
  EXPECT_EQ(error_of(p), p + ": byte 10: header length 2147483647 bytes is absurd (at most 1048576)");

  std::string v3 = file_header(good + R"("max_block_samples":1000})");
  v3[8] = '\x03';
  write_file(p, v3);
  EXPECT_EQ(error_of(p), p + ": byte 8: unsupported format version 3 (this program reads versions 1 to 2)");

  // Version 1 had no temperature column.
  const std::string with_temperature =
      R"({"rate_hz":1000,"latitude_rad":0.7,"longitude_rad":2,"height_m":50,"unit_serial":"","raw_units":"increments",)"
      R"("gyro_nominal_scale":[1,1,1],"accel_nominal_scale":[1,1,1],"metadata":[],"max_block_samples":1000,)"
      R"("columns":["t_s","dtheta_x","dtheta_y","dtheta_z","dv_x","dv_y","dv_z","temperature_c"]})";
  write_file(p, file_header(with_temperature));
  EXPECT_EQ(error_of(p),
            p + ": byte 14: header: unknown column set "
                R"(["t_s","dtheta_x","dtheta_y","dtheta_z","dv_x","dv_y","dv_z","temperature_c"])"
                " for version 1");

  std::string flipped = file_header(good + R"("max_block_samples":1000})");
  flipped[20] ^= 1;
  write_file(p, flipped);
  EXPECT_EQ(error_of(p), p + ": byte " + std::to_string(flipped.size() - 4) + ": header checksum mismatch");

  write_file(p, file_header(R"({"rate_hz":1000})"));
  EXPECT_EQ(error_of(p), p + ": byte 14: header: missing field latitude_rad");

  write_file(p, "RINSLO");
  EXPECT_EQ(error_of(p), p + ": byte 6: file ends inside the header");
  write_file(p, "#rinscal-imu-csv 1\n");
  EXPECT_EQ(error_of(p), p + ": byte 0: not a native RINScal log (no \"RINSLOG\" magic)");
}

TEST(NativeLog, WriterRefusesHeaderTextThatIsNotUtf8) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(1, false);
  log.header.metadata = {{"site",
                          "Pr\xfc"
                          "fstand"}};  // Latin-1, as an old tool might write it
  const std::string path = (dir / "u.rlog").string();
  try {
    NativeLogWriter w(path, log.header);
    FAIL() << "no error";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": header text (serial or metadata) is not valid UTF-8");
  }
}

TEST(ReadLog, DispatchesOnContentNotName) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(50, false);
  write_native_log(log, (dir / "native.csv").string());
  write_imu_csv(log, (dir / "text.rlog").string());
  test::expect_same_samples(read_log((dir / "native.csv").string()).samples, log.samples);
  test::expect_same_samples(read_log((dir / "text.rlog").string()).samples, log.samples);
}
