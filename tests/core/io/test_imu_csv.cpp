#include <gtest/gtest.h>

#include <cmath>

#include "rinscal/io/log/imu_csv.h"
#include "rinscal/math/units.h"
#include "test_files.h"

using namespace rinscal;
using rinscal::test::read_file;
using rinscal::test::test_dir;
using rinscal::test::write_file;

namespace {

const char* kHead =
    "# rinscal-imu-csv 1\n"
    "# rate_hz=1000\n"
    "# latitude_deg=39.7 longitude_deg=116.3 height_m=50\n";

std::string error_of(const std::string& path) {
  try {
    read_imu_csv(path);
  } catch (const LogError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ImuCsv, ExportThenImportGivesTheSameDoubles) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(2000, true);
  write_imu_csv(log, (dir / "a.csv").string());
  const ImuLog back = read_imu_csv((dir / "a.csv").string());

  EXPECT_EQ(back.header.rate_hz, 1000.0);
  EXPECT_EQ(back.header.site.height_m, 50.0);
  EXPECT_EQ(back.header.unit_serial, "RINS-0042");
  EXPECT_EQ(back.header.metadata, log.header.metadata);
  EXPECT_TRUE(back.header.has_gimbal);
  EXPECT_FALSE(back.header.has_temperature);  // a log without the column reads as before
  EXPECT_TRUE(std::isnan(back.samples.front().temperature_c));
  EXPECT_TRUE(back.gaps.empty());
  EXPECT_TRUE(back.warnings.empty());
  // Latitude, longitude and gimbal angles are degrees in the file: deg -> rad
  // cannot reach every double, so an arbitrary rad value may come back one ulp
  // off (2.3e-16 relative here). Everything stored as is must be bit-identical.
  EXPECT_NEAR(back.header.site.latitude_rad, log.header.site.latitude_rad, 1.2e-16);  // 1 ulp at 0.69 rad
  ASSERT_EQ(back.samples.size(), log.samples.size());
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const ImuSample &a = log.samples[i], &b = back.samples[i];
    ASSERT_TRUE(test::same_bits(a.t_s, b.t_s)) << i;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(test::same_bits(a.dtheta_rad[k], b.dtheta_rad[k])) << i;
      ASSERT_TRUE(test::same_bits(a.dv_m_s[k], b.dv_m_s[k])) << i;
    }
    ASSERT_LE(std::abs(a.outer_rad - b.outer_rad), std::abs(a.outer_rad) * 2.3e-16) << i;
    ASSERT_LE(std::abs(a.inner_rad - b.inner_rad), std::abs(a.inner_rad) * 2.3e-16) << i;
  }
  // Values that came from a file always go back exactly: import(export(x)) == x.
  write_imu_csv(back, (dir / "b.csv").string());
  const ImuLog again = read_imu_csv((dir / "b.csv").string());
  test::expect_same_samples(again.samples, back.samples);
  EXPECT_TRUE(test::same_bits(again.header.site.latitude_rad, back.header.site.latitude_rad));
  EXPECT_TRUE(test::same_bits(again.header.site.longitude_rad, back.header.site.longitude_rad));
  write_imu_csv(again, (dir / "c.csv").string());
  EXPECT_EQ(read_file(dir / "c.csv"), read_file(dir / "b.csv"));
}

TEST(ImuCsv, TemperatureColumnRoundTripsBitForBit) {
  const auto dir = test_dir();
  for (const bool gimbal : {false, true}) {
    ImuLog log = test::random_log(2000, gimbal);
    test::add_temperature(log);
    const std::string path = (dir / "t.csv").string();
    write_imu_csv(log, path);
    const std::string text = read_file(path);
    EXPECT_NE(text.find(gimbal ? "dv_z,outer_deg,inner_deg,temperature_c\n" : "dv_z,temperature_c\n"),
              std::string::npos)
        << gimbal;
    const ImuLog back = read_imu_csv(path);
    EXPECT_TRUE(back.header.has_temperature);
    EXPECT_EQ(back.header.has_gimbal, gimbal);
    ASSERT_EQ(back.samples.size(), 2000u);
    for (std::size_t i = 0; i < log.samples.size(); ++i)
      ASSERT_TRUE(test::same_bits(back.samples[i].temperature_c, log.samples[i].temperature_c)) << i;
    EXPECT_EQ(back.samples.front().temperature_c, log.samples.front().temperature_c);  // -40 + noise
    EXPECT_NEAR(back.samples.back().temperature_c, 70.0, 0.1);
    write_imu_csv(back, (dir / "u.csv").string());
    test::expect_same_samples(read_imu_csv((dir / "u.csv").string()).samples, back.samples);
  }
}

TEST(ImuCsv, WriterRefusesAnAbsentTemperatureTheHeaderDeclares) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(3, false);
  test::add_temperature(log);
  log.samples[1].temperature_c = std::nan("");
  const std::string path = (dir / "t.csv").string();
  try {
    write_imu_csv(log, path);
    FAIL() << "written";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ": sample at t = 0.002 has temperature nan degC, outside -100..200 degC "
                  "(the header declares a temperature column)");
  }
}

TEST(ImuCsv, ReaderStreamsAtMostTheBlockSizeAsked) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(2500, true);
  write_imu_csv(log, (dir / "a.csv").string());
  ImuCsvReader reader((dir / "a.csv").string());
  EXPECT_TRUE(reader.header().has_gimbal);
  std::vector<ImuSample> block, all;
  std::vector<std::size_t> sizes;
  while (reader.next_block(block, 1000)) {
    sizes.push_back(block.size());
    all.insert(all.end(), block.begin(), block.end());
  }
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1000, 1000, 500}));
  EXPECT_TRUE(block.empty());
  // Times are stored as written: bit-identical, in order.
  ASSERT_EQ(all.size(), log.samples.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    ASSERT_TRUE(test::same_bits(all[i].t_s, log.samples[i].t_s)) << i;
}

TEST(ImuCsv, HandWrittenFileIsExportedAsWritten) {
  // Short decimals survive import and export unchanged, degrees included.
  const auto dir = test_dir();
  const std::string text = std::string(kHead) +
                           "# unit_serial=SN7 site=lab-3 note=x=y\n"
                           "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z,outer_deg,inner_deg\n"
                           "0.001,1.2e-08,-3e-09,0,0.0098,1e-05,-1e-04,90,-45.5\n"
                           "0.002,1.3e-08,-3e-09,0,0.0098,1e-05,-1e-04,90.03,-45.49\n";
  write_file(dir / "in.csv", text);
  const ImuLog log = read_imu_csv((dir / "in.csv").string());
  EXPECT_EQ(log.header.unit_serial, "SN7");
  const std::vector<std::pair<std::string, std::string>> md = {{"site", "lab-3"}, {"note", "x=y"}};
  EXPECT_EQ(log.header.metadata, md);
  EXPECT_EQ(log.samples[1].outer_rad, units::deg(90.03));
  write_imu_csv(log, (dir / "out.csv").string());
  const std::string expected =
      std::string(kHead) + "# unit_serial=SN7\n# site=lab-3\n# note=x=y\n" + text.substr(text.find("t,"));
  EXPECT_EQ(read_file(dir / "out.csv"), expected);
}

TEST(ImuCsv, AcceptsCrlfTrailingWhitespaceAndBlankLines) {
  const auto dir = test_dir();
  write_file(dir / "crlf.csv",
             "# rinscal-imu-csv 1 \r\n# rate_hz=100\r\n# latitude_deg=0 longitude_deg=0 height_m=0\t\r\n\r\n"
             "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z\r\n"
             "0.01, 1,2,3,4,5,6  \r\n0.02,1,2,3,4,5,6\r\n");
  const ImuLog log = read_imu_csv((dir / "crlf.csv").string());
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_FALSE(log.header.has_gimbal);
  EXPECT_FALSE(log.samples[0].has_gimbal());
  EXPECT_EQ(log.samples[0].dtheta_rad, Vec3(1, 2, 3));
  EXPECT_EQ(log.samples[1].dv_m_s, Vec3(4, 5, 6));
}

TEST(ImuCsv, RateQuantityIsIntegratedOverTheNominalInterval) {
  const auto dir = test_dir();
  write_file(dir / "rate.csv", std::string(kHead) +
                                   "# quantity=rate\n"
                                   "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z\n"
                                   "0.001,0.5,0,0,0,0,9.8\n");
  const ImuLog log = read_imu_csv((dir / "rate.csv").string());
  // 0.5 rad/s and 9.8 m/s^2 over 1 ms; one rounding of the product (1 ulp).
  EXPECT_DOUBLE_EQ(log.samples[0].dtheta_rad.x(), 0.5e-3);
  EXPECT_DOUBLE_EQ(log.samples[0].dv_m_s.z(), 9.8e-3);
  EXPECT_TRUE(log.header.metadata.empty());  // quantity is consumed, not kept
}

TEST(ImuCsv, GapsAreReportedNotRejected) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(100, false);
  log.samples.erase(log.samples.begin() + 50, log.samples.begin() + 55);  // 5 missing after t = 0.050
  log.samples.erase(log.samples.begin() + 10);                            // 1 missing after t = 0.010
  write_imu_csv(log, (dir / "gaps.csv").string());
  const ImuLog back = read_imu_csv((dir / "gaps.csv").string());
  ASSERT_EQ(back.gaps.size(), 2u);
  EXPECT_EQ(back.gaps[0].missing_samples, 1u);
  EXPECT_DOUBLE_EQ(back.gaps[0].after_t_s, 0.010);
  EXPECT_EQ(back.gaps[1].missing_samples, 5u);
  EXPECT_NEAR(back.gaps[1].length_s, 0.006, 1e-15);  // difference of two ms-grid doubles
  ASSERT_EQ(back.warnings.size(), 1u);
  EXPECT_EQ(back.warnings[0],
            (dir / "gaps.csv").string() +
                ": 2 gaps in the sample times, 6 samples missing, largest 0.006 s after t = 0.05 s");
}

TEST(ImuCsv, PulsesAreWrittenAsIncrements) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(3, false);
  log.header.raw_units = "pulses";
  log.header.gyro_nominal_scale = Vec3(1e-6, 2e-6, 4e-6);
  log.header.accel_nominal_scale = Vec3(1e-5, 1e-5, 1e-5);
  for (ImuSample& s : log.samples) s.dtheta_rad = s.dv_m_s = Vec3(100, 200, 300);
  write_imu_csv(log, (dir / "p.csv").string());
  const ImuLog back = read_imu_csv((dir / "p.csv").string());
  EXPECT_EQ(back.header.raw_units, "increments");
  EXPECT_EQ(back.samples[2].dtheta_rad, Vec3(100 * 1e-6, 200 * 2e-6, 300 * 4e-6));
  EXPECT_EQ(back.samples[2].dv_m_s, Vec3(100 * 1e-5, 200 * 1e-5, 300 * 1e-5));
}

TEST(ImuCsv, WriterRefusesMetadataTheFormatCannotHold) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(1, false);
  log.header.metadata = {{"note", "two words"}};
  const std::string path = (dir / "m.csv").string();
  try {
    write_imu_csv(log, path);
    FAIL() << "no error";
  } catch (const LogError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": metadata note \"two words\" cannot be written (empty or contains white space)");
  }
}

// One malformed file per error the reader reports, with the exact message.
struct Malformed {
  const char* name;
  std::string text;
  std::string message;  // after "FILE:"
};

// Test listings show the case name, not the bytes of the struct.
void PrintTo(const Malformed& m, std::ostream* os) { *os << m.name; }

class ImuCsvMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(ImuCsvMalformed, NamesFileLineAndField) {
  const auto dir = test_dir();
  const std::string path = (dir / "bad.csv").string();
  write_file(path, GetParam().text);
  EXPECT_EQ(error_of(path), path + ":" + GetParam().message);
}

const std::string kCols = "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z\n";
const std::string kTempCols = "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z,temperature_c\n";

INSTANTIATE_TEST_SUITE_P(
    Errors, ImuCsvMalformed,
    ::testing::Values(
        Malformed{"EmptyFile", "", "1: empty file, expected \"# rinscal-imu-csv 1\""},
        Malformed{"NotRinscal", "t,x\n1,2\n",
                  "1: not a rinscal-imu-csv file (first line must be \"# rinscal-imu-csv 1\")"},
        Malformed{"NewerVersion", "# rinscal-imu-csv 2\n",
                  "1: unsupported version \"2\" (this program reads rinscal-imu-csv 1)"},
        Malformed{"WrongColumnCount", kHead + kCols + "0.001,1,2,3,4,5,6\n0.002,1,2,3,4,5\n",
                  "6: expected 7 columns, found 6"},
        Malformed{"NonNumeric", kHead + kCols + "0.001,1,2,3,abc,5,6\n",
                  "5: column dv_x: \"abc\" is not a number"},
        Malformed{"EmptyField", kHead + kCols + "0.001,1,,3,4,5,6\n",
                  "5: column dtheta_y: \"\" is not a number"},
        Malformed{"NaN", kHead + kCols + "0.001,1,2,nan,4,5,6\n",
                  "5: column dtheta_z: \"nan\" is not finite"},
        Malformed{"Inf", kHead + kCols + "0.001,1,2,3,4,5,-inf\n", "5: column dv_z: \"-inf\" is not finite"},
        Malformed{"OutOfRange", kHead + kCols + "0.001,1e999,2,3,4,5,6\n",
                  "5: column dtheta_x: \"1e999\" is out of range"},
        Malformed{"TimeNotIncreasing", kHead + kCols + "0.001,1,2,3,4,5,6\n\n0.001,1,2,3,4,5,6\n",
                  "7: t = 0.001 is not after the previous sample's t = 0.001 (line 5)"},
        Malformed{"MissingRate", "# rinscal-imu-csv 1\n# latitude_deg=1 longitude_deg=2 height_m=3\n" + kCols,
                  "3: missing required metadata rate_hz (a \"# rate_hz=...\" line before the header row)"},
        Malformed{"MissingHeight",
                  "# rinscal-imu-csv 1\n# rate_hz=1000\n# latitude_deg=1 longitude_deg=2\n" + kCols,
                  "4: missing required metadata height_m (a \"# height_m=...\" line before the header row)"},
        Malformed{"BadMetadataNumber", "# rinscal-imu-csv 1\n# rate_hz=fast\n",
                  "2: rate_hz: \"fast\" is not a number"},
        Malformed{"MetadataNotKeyValue", "# rinscal-imu-csv 1\n# rate_hz=1000 recorded by li\n",
                  "2: metadata \"recorded\" is not key=value"},
        Malformed{"DuplicateMetadata", std::string(kHead) + "# rate_hz=100\n",
                  "4: metadata key rate_hz given twice"},
        Malformed{"LatitudeRange", "# rinscal-imu-csv 1\n# latitude_deg=91\n",
                  "2: latitude_deg is outside [-90, 90]"},
        Malformed{"BadQuantity", std::string(kHead) + "# quantity=pulses\n",
                  "4: quantity must be increment or rate, not \"pulses\""},
        Malformed{"HeaderColumnName", kHead + std::string("t,dtheta_x,dtheta_y,dtheta_q,dv_x,dv_y,dv_z\n"),
                  "4: bad header row: column 4 is \"dtheta_q\", expected \"dtheta_z\""},
        Malformed{"HeaderColumnCount", kHead + std::string("t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y\n"),
                  "4: bad header row: 6 columns, expected "
                  "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z[,outer_deg,inner_deg][,temperature_c]"},
        Malformed{"HeaderOuterWithoutInner",
                  kHead + std::string("t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z,outer_deg\n"),
                  "4: bad header row: column 8 is \"outer_deg\", expected \"temperature_c\""},
        Malformed{"HeaderTemperatureBeforeGimbal",
                  kHead + std::string("t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z,temperature_c,outer_deg,"
                                      "inner_deg\n"),
                  "4: bad header row: column 8 is \"temperature_c\", expected \"outer_deg\""},
        Malformed{"TemperatureNotANumber",
                  kHead + kTempCols + "0.001,1,2,3,4,5,6,21.5\n0.002,1,2,3,4,5,6,warm\n",
                  "6: column temperature_c: \"warm\" is not a number"},
        Malformed{"TemperatureEmpty", kHead + kTempCols + "0.001,1,2,3,4,5,6,\n",
                  "5: column temperature_c: \"\" is not a number"},
        Malformed{"TemperatureNaN", kHead + kTempCols + "0.001,1,2,3,4,5,6,nan\n",
                  "5: column temperature_c: \"nan\" is not finite"},
        Malformed{"TemperatureAbsurdlyHot",
                  kHead + kTempCols + "0.001,1,2,3,4,5,6,200\n0.002,1,2,3,4,5,6,200.5\n",
                  "6: column temperature_c: \"200.5\" degC is outside -100..200 degC (a sensor fault?)"},
        Malformed{"TemperatureBelowRange", kHead + kTempCols + "0.001,1,2,3,4,5,6,-273.15\n",
                  "5: column temperature_c: \"-273.15\" degC is outside -100..200 degC (a sensor fault?)"},
        Malformed{"TemperatureMissingInARow",
                  kHead + std::string("t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z,outer_deg,inner_deg,"
                                      "temperature_c\n0.001,1,2,3,4,5,6,7,8\n"),
                  "5: expected 10 columns, found 9"},
        Malformed{"NoHeaderRow", std::string(kHead),
                  "3: no header row (expected "
                  "t,dtheta_x,dtheta_y,dtheta_z,dv_x,dv_y,dv_z[,outer_deg,inner_deg][,temperature_c])"},
        Malformed{"MetadataAfterHeader", kHead + kCols + "# late=1\n",
                  "5: metadata line after the header row"},
        Malformed{"LineLongerThan1MiB", kHead + kCols + std::string(3u << 20, '1'),
                  "5: line longer than 1 MiB (not a rinscal-imu-csv file?)"},
        Malformed{"LineJustOver1MiB", kHead + kCols + std::string((1u << 20) + 1, '1') + "\n",
                  "5: line longer than 1 MiB (not a rinscal-imu-csv file?)"}),
    [](const ::testing::TestParamInfo<Malformed>& info) { return std::string(info.param.name); });

TEST(ImuCsv, MissingFileIsNamed) {
  EXPECT_EQ(error_of("/nonexistent/x.csv"), "/nonexistent/x.csv: cannot open: No such file or directory");
}
