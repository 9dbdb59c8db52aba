#include <gtest/gtest.h>

#include <filesystem>

#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/log/native_log.h"
#include "test_files.h"

using namespace rinscal;
using rinscal::test::read_file;
using rinscal::test::test_dir;
using rinscal::test::write_file;

namespace {

struct Streamed {
  LogHeader header;
  std::vector<ImuSample> samples;
  std::vector<std::size_t> block_sizes;
  std::vector<LogGap> gaps;
  std::vector<std::string> warnings;
  std::size_t samples_read = 0;
};

Streamed stream(const std::string& path) {
  LogReader reader(path);
  Streamed out;
  out.header = reader.header();
  std::vector<ImuSample> block;
  while (reader.next(block)) {
    out.block_sizes.push_back(block.size());
    out.samples.insert(out.samples.end(), block.begin(), block.end());
  }
  EXPECT_TRUE(block.empty());
  EXPECT_FALSE(reader.next(block));  // the end stays the end, and warnings are not added twice
  out.gaps = reader.gaps();
  out.warnings = reader.warnings();
  out.samples_read = reader.samples_read();
  return out;
}

void expect_same_gaps(const std::vector<LogGap>& a, const std::vector<LogGap>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(test::same_bits(a[i].after_t_s, b[i].after_t_s)) << i;
    EXPECT_TRUE(test::same_bits(a[i].length_s, b[i].length_s)) << i;
    EXPECT_EQ(a[i].missing_samples, b[i].missing_samples) << i;
  }
}

// 1 to kBlockSamples each, whatever the file's own blocks are.
void expect_bounded(const std::vector<std::size_t>& sizes) {
  for (std::size_t n : sizes) {
    EXPECT_GE(n, 1u);
    EXPECT_LE(n, LogReader::kBlockSamples);
  }
}

}  // namespace

TEST(LogReader, NativeBlocksEqualReadLogAcrossGapsAndADamagedBlock) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(18000, true);
  log.header.raw_units = "pulses";
  log.header.gyro_nominal_scale = Vec3(1.1e-6, 1.2e-6, 1.3e-6);
  log.header.accel_nominal_scale = Vec3(2.1e-5, 2.2e-5, 2.3e-5);
  // 3 samples missing after t = 4.096 s: between the first and second block
  // LogReader returns (4096 samples), inside the file's first 5000-sample block.
  log.samples.erase(log.samples.begin() + 4096, log.samples.begin() + 4099);
  const std::string path = (dir / "a.rlog").string();
  write_native_log(log, path, 5000);  // blocks of 5000, 5000, 5000, 2997 samples
  // One bit of a sample in the third file block: its 5000 samples are lost.
  std::string bytes = read_file(path);
  const std::uint64_t block_bytes = 12 + 5000 * 9 * 8;
  const std::uint64_t third = bytes.size() - (12 + 2997 * 9 * 8) - block_bytes;
  bytes[third + 8 + 777] ^= 0x04;
  write_file(path, bytes);

  std::vector<ImuSample> expected(log.samples.begin(), log.samples.begin() + 10000);
  expected.insert(expected.end(), log.samples.begin() + 15000, log.samples.end());

  const Streamed s = stream(path);
  RecoveryReport report;
  const ImuLog whole = read_log(path, LogFormat::Detect, &report);
  test::expect_same_samples(s.samples, expected);
  test::expect_same_samples(whole.samples, expected);
  EXPECT_EQ(s.samples_read, expected.size());
  // The file's 5000-sample blocks come out re-cut at 4096.
  EXPECT_EQ(s.block_sizes, (std::vector<std::size_t>{4096, 904, 4096, 904, 2997}));
  expect_bounded(s.block_sizes);

  // As read_log: the header as recorded (pulses, not converted).
  EXPECT_EQ(s.header.raw_units, "pulses");
  EXPECT_EQ(s.header.gyro_nominal_scale, log.header.gyro_nominal_scale);
  EXPECT_EQ(s.header.accel_nominal_scale, whole.header.accel_nominal_scale);
  EXPECT_EQ(s.header.metadata, whole.header.metadata);

  // Both gaps lie across a LogReader block boundary: the erased 3 samples, and
  // the lost block of 5000 between the samples at t = 10.003 s and 15.004 s.
  ASSERT_EQ(s.gaps.size(), 2u);
  EXPECT_EQ(s.gaps[0].after_t_s, 4.096);
  EXPECT_EQ(s.gaps[0].missing_samples, 3u);
  EXPECT_EQ(s.gaps[1].after_t_s, expected[9999].t_s);
  EXPECT_EQ(s.gaps[1].missing_samples, 5000u);
  expect_same_gaps(s.gaps, whole.gaps);
  EXPECT_EQ(s.gaps[1].after_t_s, 10.003);

  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0], path + ": byte " + std::to_string(third) + ": skipped " +
                               std::to_string(block_bytes) + " bytes (5000 samples): checksum mismatch");
  EXPECT_EQ(s.warnings, whole.warnings);
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_EQ(report.skipped[0].offset, third);
  EXPECT_EQ(report.blocks, 3u);
}

TEST(LogReader, CsvBlocksEqualReadLogAcrossAGap) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(10000, false);
  log.samples.erase(log.samples.begin() + 7000);  // 1 missing after t = 7 s
  // 3 missing after t = 4.096 s, between the first and second block of 4096 rows.
  log.samples.erase(log.samples.begin() + 4096, log.samples.begin() + 4099);
  const std::string path = (dir / "a.csv").string();
  write_imu_csv(log, path);

  const Streamed s = stream(path);
  const ImuLog whole = read_log(path);
  // Shortest round-trip decimals: every double comes back bit for bit.
  test::expect_same_samples(s.samples, log.samples);
  test::expect_same_samples(whole.samples, log.samples);
  EXPECT_EQ(s.samples_read, 9996u);
  EXPECT_EQ(s.block_sizes, (std::vector<std::size_t>{4096, 4096, 1804}));
  expect_bounded(s.block_sizes);
  EXPECT_EQ(s.header.rate_hz, whole.header.rate_hz);
  EXPECT_TRUE(test::same_bits(s.header.site.latitude_rad, whole.header.site.latitude_rad));
  EXPECT_EQ(s.header.metadata, log.header.metadata);

  ASSERT_EQ(s.gaps.size(), 2u);
  EXPECT_EQ(s.gaps[0].after_t_s, 4.096);
  EXPECT_EQ(s.gaps[0].missing_samples, 3u);
  EXPECT_EQ(s.gaps[1].after_t_s, 7.0);
  EXPECT_EQ(s.gaps[1].missing_samples, 1u);
  expect_same_gaps(s.gaps, whole.gaps);
  const std::vector<std::string> warnings = {
      path + ": 2 gaps in the sample times, 4 samples missing, largest 0.004 s after t = 4.096 s"};
  EXPECT_EQ(s.warnings, warnings);
  EXPECT_EQ(whole.warnings, warnings);
  EXPECT_EQ(LogReader(path).recovery(), nullptr);
}

TEST(LogReader, CsvErrorInALaterBlockNamesTheLineAsReadLogDoes) {
  const auto dir = test_dir();
  const std::string path = (dir / "bad.csv").string();
  write_imu_csv(test::random_log(5000, false), path);
  // 7 lines of metadata and header row, so row k (from 0) is line 8 + k. Row
  // 4096, the first of the second block, gets the time of row 4095 (4.096 s).
  std::string text = read_file(path);
  std::vector<std::string> lines;
  for (std::size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
    lines.push_back(text.substr(at, nl - at));
  ASSERT_EQ(lines.size(), 5007u);
  lines[4103] = lines[4102];
  text.clear();
  for (const std::string& l : lines) text += l + "\n";
  write_file(path, text);
  const std::string message =
      path + ":4104: t = 4.096 is not after the previous sample's t = 4.096 (line 4103)";

  LogReader reader(path);
  std::vector<ImuSample> block;
  ASSERT_TRUE(reader.next(block));
  EXPECT_EQ(block.size(), 4096u);
  try {
    reader.next(block);
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
  try {
    read_log(path);
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(LogReader, OpenErrorsAreReadLogs) {
  try {
    LogReader reader("/nonexistent/x.rlog");
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.rlog: cannot open");
  }
  // A forced format skips the dispatch and gets that reader's own message.
  try {
    LogReader reader("/nonexistent/x.rlog", LogFormat::Native);
    ADD_FAILURE() << "no error";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.rlog: cannot open: No such file or directory");
  }
}
