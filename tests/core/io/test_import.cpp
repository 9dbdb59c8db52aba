// Import of logs in a unit's own layout: the rinscal-import/1
// profile parser, text logs through a profile, separate gimbal logs, NovAtel IMR.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include "import_layouts.h"
#include "rinscal/io/log/gimbal_log.h"
#include "rinscal/io/log/import_profile.h"
#include "rinscal/io/log/imr.h"
#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/math/units.h"
#include "test_files.h"

using namespace rinscal;
using rinscal::test::num;
using rinscal::test::rate_layout;
using rinscal::test::test_dir;
using rinscal::test::with_comma;
using rinscal::test::write_file;

namespace {

const std::string kSite = R"("site": {"latitude_deg": 39.7, "longitude_deg": 116.3, "height_m": 50})";

// Layout (a) of the issue: rates in deg/s and g, time in ms, permuted and
// negated axes, ';' between fields, decimal comma, three header lines.
const std::string kRateProfile =
    R"({"format": "rinscal-import/1", "delimiter": ";", "decimal": ",", "skip_lines": 3,
  "time": {"column": 1, "unit": "ms"},
  "gyro": {"kind": "rate", "unit": "deg/s", "x": "+5", "y": "-4", "z": "+6"},
  "accel": {"kind": "rate", "unit": "g", "x": "+8", "y": "-7", "z": "+9"},
  "gimbal": {"unit": "deg", "outer": "+10", "inner": "+11"},
  "rate_hz": 1000, )" +
    kSite + R"(, "unit_serial": "RINS-0042"})";

void expect_near_samples(const std::vector<ImuSample>& got, const std::vector<ImuSample>& want, double rel,
                         double abs_angle_rad) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_NEAR(got[i].t_s, want[i].t_s, 1e-12) << i;
    for (int k = 0; k < 3; ++k) {
      ASSERT_NEAR(got[i].dtheta_rad[k], want[i].dtheta_rad[k], rel * std::abs(want[i].dtheta_rad[k]) + 1e-300)
          << "sample " << i << " gyro " << k;
      ASSERT_NEAR(got[i].dv_m_s[k], want[i].dv_m_s[k], rel * std::abs(want[i].dv_m_s[k]) + 1e-300)
          << "sample " << i << " accel " << k;
    }
    if (abs_angle_rad >= 0.0) {
      ASSERT_NEAR(got[i].outer_rad, want[i].outer_rad, abs_angle_rad) << i;
      ASSERT_NEAR(got[i].inner_rad, want[i].inner_rad, abs_angle_rad) << i;
    }
  }
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

LogImport import_of(const std::string& profile, const std::string& gimbal_log = {}) {
  return {parse_import_profile(profile, "p.json"), gimbal_log};
}

}  // namespace

TEST(ImportProfile, ParsesLayoutA) {
  const ImportProfile p = parse_import_profile(kRateProfile, "lab.json");
  EXPECT_EQ(p.source, "lab.json");
  EXPECT_TRUE(p.has_text_layout);
  EXPECT_EQ(p.text.delimiter, ';');
  EXPECT_EQ(p.text.decimal, ',');
  EXPECT_EQ(p.text.skip_lines, 3u);
  EXPECT_EQ(p.time.column, 1u);
  EXPECT_DOUBLE_EQ(p.time.s_per_unit, 1e-3);
  EXPECT_TRUE(p.gyro.rate);
  EXPECT_DOUBLE_EQ(p.gyro.si_per_unit, units::kDeg);
  EXPECT_EQ(p.gyro.axes[1].column, 4u);
  EXPECT_EQ(p.gyro.axes[1].sign, -1.0);
  EXPECT_EQ(p.gyro.axes[1].field, "gyro.y");
  EXPECT_DOUBLE_EQ(p.accel.si_per_unit, units::kG0);
  ASSERT_TRUE(p.gimbal);
  EXPECT_EQ(p.gimbal->inner.column, 11u);
  EXPECT_EQ(p.rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(p.site.latitude_rad, units::deg(39.7));
  EXPECT_EQ(p.unit_serial, "RINS-0042");
  EXPECT_FALSE(p.gimbal_log);
}

TEST(ImportProfile, CounterPulsesAndAnImrProfile) {
  const ImportProfile p = parse_import_profile(R"({"format": "rinscal-import/1", "delimiter": "whitespace",
    "time": {"counter": 1, "rate_hz": 200},
    "gyro": {"kind": "increment", "unit": "pulse", "scale": 0.2, "x": "+2", "y": "+3", "z": "+4"},
    "accel": {"kind": "increment", "unit": "pulse", "scale": 1e-5, "x": "+5", "y": "+6", "z": "+7"},
    "gimbal": {"unit": "counts", "counts_per_rev": 4096, "outer": "-8", "inner": "+9"}, )" +
                                                   kSite + "}",
                                               "p.json");
  EXPECT_TRUE(p.text.whitespace);
  EXPECT_TRUE(p.time.counter);
  EXPECT_DOUBLE_EQ(p.time.s_per_unit, 1.0 / 200);
  EXPECT_DOUBLE_EQ(p.rate_hz, 200.0);  // the counter's rate when rate_hz is not given
  EXPECT_DOUBLE_EQ(p.gyro.si_per_unit, units::arcsec(0.2));
  EXPECT_DOUBLE_EQ(p.accel.si_per_unit, 1e-5);
  EXPECT_DOUBLE_EQ(p.gimbal->rad_per_unit, 2 * units::kPi / 4096);
  EXPECT_EQ(p.gimbal->outer.sign, -1.0);

  const ImportProfile imr = parse_import_profile(R"({"format": "rinscal-import/1", )" + kSite + R"(,
    "gimbal_log": {"delimiter": ",", "skip_lines": 1, "time": {"column": 1, "unit": "s"},
                   "outer": "+2", "inner": "+3", "unit": "deg"}})",
                                                 "imr.json");
  EXPECT_FALSE(imr.has_text_layout);
  ASSERT_TRUE(imr.gimbal_log);
  EXPECT_EQ(imr.gimbal_log->text.skip_lines, 1u);
  EXPECT_EQ(imr.gimbal_log->angles.inner.column, 3u);
  EXPECT_DOUBLE_EQ(imr.gimbal_log->angles.rad_per_unit, units::kDeg);
}

namespace {

void expect_same_columns(const SignedColumn& a, const SignedColumn& b) {
  EXPECT_EQ(a.column, b.column) << a.field;
  EXPECT_EQ(a.sign, b.sign) << a.field;
  EXPECT_EQ(a.field, b.field);
}

void expect_same_layout(const TextLayout& a, const TextLayout& b) {
  EXPECT_EQ(a.whitespace, b.whitespace);
  EXPECT_EQ(a.delimiter, b.delimiter);
  EXPECT_EQ(a.decimal, b.decimal);
  EXPECT_EQ(a.skip_lines, b.skip_lines);
}

void expect_same_time(const TimeColumn& a, const TimeColumn& b) {
  EXPECT_EQ(a.column, b.column);
  EXPECT_EQ(a.s_per_unit, b.s_per_unit);
  EXPECT_EQ(a.counter, b.counter);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.field, b.field);
}

void expect_same_angles(const GimbalColumns& a, const GimbalColumns& b) {
  EXPECT_EQ(a.rad_per_unit, b.rad_per_unit);
  EXPECT_EQ(a.unit, b.unit);
  EXPECT_EQ(a.counts_per_rev, b.counts_per_rev);
  expect_same_columns(a.outer, b.outer);
  expect_same_columns(a.inner, b.inner);
}

// Every field, derived factors and site bits included.
void expect_same_profile(const ImportProfile& a, const ImportProfile& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.comment, b.comment);
  ASSERT_EQ(a.has_text_layout, b.has_text_layout);
  if (a.has_text_layout) {
    expect_same_layout(a.text, b.text);
    expect_same_time(a.time, b.time);
    for (const auto& [x, y] : {std::pair{&a.gyro, &b.gyro}, std::pair{&a.accel, &b.accel}}) {
      EXPECT_EQ(x->rate, y->rate);
      EXPECT_EQ(x->si_per_unit, y->si_per_unit);
      EXPECT_EQ(x->unit, y->unit);
      EXPECT_EQ(x->scale, y->scale);
      for (int i = 0; i < 3; ++i) expect_same_columns(x->axes[i], y->axes[i]);
    }
    ASSERT_EQ(a.gimbal.has_value(), b.gimbal.has_value());
    if (a.gimbal) expect_same_angles(*a.gimbal, *b.gimbal);
    ASSERT_EQ(a.temperature.has_value(), b.temperature.has_value());
    if (a.temperature) {
      EXPECT_EQ(a.temperature->column, b.temperature->column);
      EXPECT_EQ(a.temperature->unit, b.temperature->unit);
      EXPECT_EQ(a.temperature->offset, b.temperature->offset);
      EXPECT_EQ(a.temperature->c_per_unit, b.temperature->c_per_unit);
    }
    EXPECT_EQ(a.rate_hz, b.rate_hz);
  }
  EXPECT_TRUE(rinscal::test::same_bits(a.site.latitude_rad, b.site.latitude_rad));
  EXPECT_TRUE(rinscal::test::same_bits(a.site.longitude_rad, b.site.longitude_rad));
  EXPECT_EQ(a.site.height_m, b.site.height_m);
  EXPECT_EQ(a.unit_serial, b.unit_serial);
  ASSERT_EQ(a.gimbal_log.has_value(), b.gimbal_log.has_value());
  if (a.gimbal_log) {
    expect_same_layout(a.gimbal_log->text, b.gimbal_log->text);
    expect_same_time(a.gimbal_log->time, b.gimbal_log->time);
    expect_same_angles(a.gimbal_log->angles, b.gimbal_log->angles);
  }
}

}  // namespace

// The writer keeps every word of the three layouts of the issue (a text log
// in rates, pulses with a counter and encoder counts, an IMR profile with a
// gimbal log), and what it writes parses to the same profile, bit for bit.
TEST(ImportProfile, WriterAndParserRoundTrip) {
  const std::vector<std::string> profiles = {
      std::string(R"x({"name": "lab (a)", "comment": "rates in deg/s and g",)x") + kRateProfile.substr(1),
      R"({"format": "rinscal-import/1", "delimiter": "whitespace", "skip_lines": 1,
        "time": {"counter": 1, "rate_hz": 1000},
        "gyro":  {"kind": "increment", "unit": "pulse", "scale": 0.2, "x": "-3", "y": "+2", "z": "+4"},
        "accel": {"kind": "increment", "unit": "pulse", "scale": 1e-5, "x": "+6", "y": "+5", "z": "-7"},
        "gimbal": {"unit": "counts", "counts_per_rev": 16777216, "outer": "+8", "inner": "+9"},
        "temperature": {"column": 10, "unit": "K"},
        "site": {"latitude_deg": -33.8688, "longitude_deg": 151.2093, "height_m": 12.5}})",
      R"({"format": "rinscal-import/1", "site": {"latitude_deg": 0.1, "longitude_deg": -0.3, "height_m": 0},
        "unit_serial": "RINS-0042",
        "gimbal_log": {"delimiter": "\t", "decimal": ",", "skip_lines": 2, "time": {"column": 3, "unit": "us"},
                       "outer": "-1", "inner": "+2", "unit": "rad"}})"};
  for (const std::string& text : profiles) {
    SCOPED_TRACE(text);
    const ImportProfile p = parse_import_profile(text, "p.json");
    const std::string written = write_import_profile(p);
    const ImportProfile q = parse_import_profile(written, "p.json");
    expect_same_profile(p, q);
    EXPECT_EQ(write_import_profile(q), written);
  }
  // The site is written in the degrees it was given, not one ulp off.
  const std::string written = write_import_profile(parse_import_profile(profiles[1], "p.json"));
  EXPECT_NE(written.find("\"latitude_deg\": -33.8688"), std::string::npos) << written;
  EXPECT_NE(written.find("\"scale\": 1e-05"), std::string::npos) << written;
  EXPECT_NE(written.find("\"temperature\": {\n    \"column\": 10,\n    \"unit\": \"K\"\n  }"),
            std::string::npos)
      << written;
}

// A profile filled in word by word (as the GUI's form does) is checked by
// parsing what the writer makes of it: a wrong word comes back naming its field.
TEST(ImportProfile, WordsFromAFormAreCheckedByTheParser) {
  ImportProfile p = parse_import_profile(kRateProfile, "lab.json");
  p.accel.unit = "gee";
  EXPECT_EQ(error_of([&] { parse_import_profile(write_import_profile(p), "form"); }),
            "form: accel.unit: expected m/s^2 or g for kind rate, not \"gee\"");
  p.accel.unit = "g";
  p.gyro.axes[2].column = 4;
  EXPECT_EQ(error_of([&] { parse_import_profile(write_import_profile(p), "form"); }),
            "form: gyro.z: column 4 is already gyro.y");
}

TEST(ImportProfile, SaveAndLoad) {
  const auto dir = test_dir();
  const ImportProfile p = parse_import_profile(kRateProfile, "lab.json");
  const std::string file = (dir / "saved.json").string();
  save_import_profile(p, file);
  const ImportProfile q = load_import_profile(file);
  EXPECT_EQ(q.source, file);
  expect_same_profile(p, q);
  const std::string bad = (dir / "no" / "such.json").string();
  EXPECT_EQ(error_of([&] { save_import_profile(p, bad); }), bad + ": cannot write");
}

TEST(ImportProfile, UnitNamesForAForm) {
  EXPECT_EQ(import_unit_names(ImportUnits::GyroRate), (std::vector<std::string>{"rad/s", "deg/s", "deg/h"}));
  EXPECT_EQ(import_unit_names(ImportUnits::AccelIncrement), (std::vector<std::string>{"m/s", "pulse"}));
  EXPECT_EQ(import_unit_names(ImportUnits::Time), (std::vector<std::string>{"s", "ms", "us"}));
  EXPECT_EQ(import_unit_names(ImportUnits::Angle), (std::vector<std::string>{"deg", "rad", "counts"}));
}

// What a file is, by its first bytes: the drop on the window opens the
// first two as they are and the others in the import dialog.
TEST(ImportText, LogKindByContentNotName) {
  const auto dir = test_dir();
  const auto kind = [&](const std::string& name, const std::string& bytes) {
    write_file(dir / name, bytes);
    return detect_log_kind((dir / name).string());
  };
  EXPECT_EQ(kind("a.txt", std::string(kNativeLogMagic, sizeof kNativeLogMagic) + "rest"), LogKind::Native);
  EXPECT_EQ(kind("b.rlog", "\xEF\xBB\xBF# rinscal-imu-csv 1\n"), LogKind::ImuCsv);
  EXPECT_EQ(kind("c.csv", "# rinscal-imu-csv 2\n"), LogKind::ImuCsv);  // the reader names the version
  EXPECT_EQ(kind("d.csv", std::string(kImrMagic, sizeof kImrMagic)), LogKind::Imr);
  EXPECT_EQ(kind("e.csv", "time_ms;gx;gy\n1;2;3\n"), LogKind::Text);
  EXPECT_EQ(kind("f.imr", ""), LogKind::Text);
  const std::string missing = (dir / "missing.txt").string();
  EXPECT_EQ(error_of([&] { detect_log_kind(missing); }), missing + ": cannot open");
}

struct ProfileCase {
  const char* name;
  std::string from, to;  // kRateProfile with the first `from` replaced by `to`
  std::string message;
};

// Shown by GoogleTest instead of the struct's bytes.
void PrintTo(const ProfileCase& c, std::ostream* os) { *os << c.name; }

class ImportProfileErrors : public ::testing::TestWithParam<ProfileCase> {};

TEST_P(ImportProfileErrors, NameTheField) {
  std::string text = kRateProfile;
  const ProfileCase& c = GetParam();
  const std::size_t at = text.find(c.from);
  ASSERT_NE(at, std::string::npos) << c.from;
  text.replace(at, c.from.size(), c.to);
  const std::string msg = error_of([&] { parse_import_profile(text, "lab.json"); });
  EXPECT_EQ(msg.rfind("lab.json: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Profile, ImportProfileErrors,
    ::testing::Values(
        ProfileCase{"Format", "rinscal-import/1", "rinscal-import/2",
                    "format: expected \"rinscal-import/1\""},
        ProfileCase{"UnknownField", "\"rate_hz\": 1000", "\"rate\": 1000", "lab.json: rate: unknown field"},
        ProfileCase{"UnknownGyroUnit", "\"deg/s\"", "\"dps\"",
                    "gyro.unit: expected rad/s, deg/s or deg/h for kind rate, not \"dps\""},
        ProfileCase{"UnitOfTheOtherKind", "\"unit\": \"g\"", "\"unit\": \"m/s\"",
                    "accel.unit: expected m/s^2 or g for kind rate, not \"m/s\""},
        ProfileCase{"UnknownKind", "\"kind\": \"rate\", \"unit\": \"deg/s\"",
                    "\"kind\": \"rates\", \"unit\": \"deg/s\"",
                    "gyro.kind: expected \"rate\" or \"increment\""},
        ProfileCase{"PulseWithoutScale", "\"kind\": \"rate\", \"unit\": \"deg/s\"",
                    "\"kind\": \"increment\", \"unit\": \"pulse\"", "gyro.scale: missing"},
        ProfileCase{"ScaleWithoutPulse", "\"unit\": \"g\"", "\"unit\": \"g\", \"scale\": 2",
                    "accel.scale: only with unit \"pulse\""},
        ProfileCase{"UnknownTriadField", "\"unit\": \"g\"", "\"unit\": \"g\", \"w\": \"+3\"",
                    "accel.w: unknown field"},
        ProfileCase{"AxisUsedTwice", "\"y\": \"-4\"", "\"y\": \"-5\"", "gyro.y: column 5 is already gyro.x"},
        ProfileCase{"ColumnOfTime", "\"x\": \"+8\"", "\"x\": \"-1\"", "accel.x: column 1 is already time"},
        ProfileCase{"GimbalOnAnAxis", "\"inner\": \"+11\"", "\"inner\": \"+9\"",
                    "gimbal.inner: column 9 is already accel.z"},
        ProfileCase{"UnsignedColumn", "\"x\": \"+5\"", "\"x\": \"5\"",
                    "gyro.x: expected a signed column like \"+5\""},
        ProfileCase{"ColumnZero", "\"x\": \"+5\"", "\"x\": \"+0\"", "gyro.x: expected a signed column"},
        ProfileCase{"MissingAxis", ", \"z\": \"+6\"", "", "gyro.z: missing"},
        ProfileCase{"NoTime", "\"time\": {\"column\": 1, \"unit\": \"ms\"},", "", "lab.json: time: missing"},
        ProfileCase{"TimeUnit", "\"unit\": \"ms\"", "\"unit\": \"min\"", "time.unit: expected s, ms or us"},
        ProfileCase{"TimeColumnAndCounter", "\"unit\": \"ms\"", "\"unit\": \"ms\", \"counter\": 2",
                    "time: expected either"},
        ProfileCase{"TimeColumnNotANumber", "\"column\": 1", "\"column\": \"+1\"",
                    "time.column: expected a column"},
        ProfileCase{"CounterWithoutRate", "{\"column\": 1, \"unit\": \"ms\"}", "{\"counter\": 1}",
                    "time.rate_hz: missing"},
        ProfileCase{"NoRate", "\"rate_hz\": 1000, ", "", "rate_hz: missing"},
        ProfileCase{"Delimiter", "\"delimiter\": \";\"", "\"delimiter\": \";;\"",
                    "delimiter: expected one character"},
        ProfileCase{"DelimiterInNumbers", "\"delimiter\": \";\"", "\"delimiter\": \".\"",
                    "delimiter: \".\" can be part of a number"},
        ProfileCase{"DecimalIsDelimiter", "\"delimiter\": \";\"", "\"delimiter\": \",\"",
                    "decimal: \",\" cannot be both the delimiter and the decimal mark"},
        ProfileCase{"Decimal", "\"decimal\": \",\"", "\"decimal\": \"'\"",
                    "decimal: expected \".\" or \",\""},
        ProfileCase{"SkipLines", "\"skip_lines\": 3", "\"skip_lines\": -1",
                    "skip_lines: expected a whole number"},
        ProfileCase{"GimbalUnit", "\"unit\": \"deg\"", "\"unit\": \"grad\"",
                    "gimbal.unit: expected deg, rad or counts"},
        ProfileCase{"CountsWithoutRevolution", "\"unit\": \"deg\"", "\"unit\": \"counts\"",
                    "gimbal.counts_per_rev: missing"},
        ProfileCase{"NoSite", kSite, "\"x\": 1", "x: unknown field"},
        ProfileCase{"SiteField", "\"height_m\": 50", "\"height\": 50", "site.height: unknown field"},
        ProfileCase{"Latitude", "\"latitude_deg\": 39.7", "\"latitude_deg\": 95",
                    "site.latitude_deg: outside"},
        ProfileCase{"Serial", "\"RINS-0042\"", "42", "unit_serial: expected a string"},
        ProfileCase{
            "GimbalLogField", "\"rate_hz\": 1000,",
            "\"rate_hz\": 1000, \"gimbal_log\": {\"time\": {\"column\": 1, \"unit\": \"s\"}, \"rate\": 1},",
            "gimbal_log.rate: unknown field"},
        ProfileCase{"GimbalLogColumnTwice", "\"rate_hz\": 1000,",
                    "\"rate_hz\": 1000, \"gimbal_log\": {\"time\": {\"column\": 2, \"unit\": \"s\"}, "
                    "\"unit\": \"deg\","
                    " \"outer\": \"+3\", \"inner\": \"-2\"},",
                    "gimbal_log.inner: column 2 is already gimbal_log.time"},
        ProfileCase{"TemperatureUnit", "\"rate_hz\": 1000,",
                    "\"rate_hz\": 1000, \"temperature\": {\"column\": 3, \"unit\": \"degC\"},",
                    "temperature.unit: expected C, K or F, not \"degC\""},
        ProfileCase{"TemperatureWithoutUnit", "\"rate_hz\": 1000,",
                    "\"rate_hz\": 1000, \"temperature\": {\"column\": 3},", "temperature.unit: missing"},
        ProfileCase{"TemperatureSignedColumn", "\"rate_hz\": 1000,",
                    "\"rate_hz\": 1000, \"temperature\": {\"column\": \"+3\", \"unit\": \"C\"},",
                    "temperature.column: expected a column number from 1 to 10000"},
        ProfileCase{"TemperatureOnAnAxis", "\"rate_hz\": 1000,",
                    "\"rate_hz\": 1000, \"temperature\": {\"column\": 5, \"unit\": \"C\"},",
                    "temperature.column: column 5 is already gyro.x"},
        ProfileCase{"TemperatureField", "\"rate_hz\": 1000,",
                    "\"rate_hz\": 1000, \"temperature\": {\"column\": 3, \"unit\": \"C\", \"scale\": 2},",
                    "temperature.scale: unknown field (expected column or unit)"},
        ProfileCase{"NotJson", "{\"format\"", "{format", "not valid JSON"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ImportProfile, NoSiteIsRefused) {
  const std::string msg =
      error_of([] { parse_import_profile(R"({"format": "rinscal-import/1"})", "p.json"); });
  EXPECT_NE(msg.find("p.json: site: missing"), std::string::npos) << msg;
}

TEST(ImportProfile, LoadNamesTheFile) {
  const auto dir = test_dir();
  const std::string msg = error_of([&] { load_import_profile((dir / "none.json").string()); });
  EXPECT_NE(msg.find("none.json: cannot open"), std::string::npos) << msg;
}

TEST(ImportText, RatesInDegPerSAndGWithPermutedAxesReadBack) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(500, true, 3);
  write_file(dir / "a.txt", rate_layout(log));
  const ImuLog got = read_log((dir / "a.txt").string(), import_of(kRateProfile));
  EXPECT_EQ(got.header.rate_hz, 1000.0);
  EXPECT_EQ(got.header.unit_serial, "RINS-0042");
  EXPECT_TRUE(got.header.has_gimbal);
  EXPECT_EQ(got.header.raw_units, "increments");
  // %.17g text: rate * dt and the unit factors cost a few ulps.
  expect_near_samples(got.samples, log.samples, 1e-12, 1e-12);
  EXPECT_TRUE(got.warnings.empty());
}

// The layout's column 3 holds 21,5 degC in every row.
TEST(ImportText, TemperatureColumnInCelsiusRoundTripsThroughCsvAndNativeBitForBit) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(500, true, 3);
  write_file(dir / "a.txt", rate_layout(log));
  std::string profile = kRateProfile;
  profile.replace(profile.find("\"rate_hz\""), 0, R"("temperature": {"column": 3, "unit": "C"}, )");
  const ImuLog got = read_log((dir / "a.txt").string(), import_of(profile));
  EXPECT_TRUE(got.header.has_temperature);
  ASSERT_EQ(got.samples.size(), 500u);
  for (const ImuSample& s : got.samples) ASSERT_EQ(s.temperature_c, 21.5);
  write_imu_csv(got, (dir / "a.csv").string());
  write_native_log(got, (dir / "a.rlog").string());
  for (const char* name : {"a.csv", "a.rlog"}) {
    const ImuLog back = read_log((dir / name).string());
    EXPECT_TRUE(back.header.has_temperature) << name;
    test::expect_same_samples(back.samples, got.samples);
  }
  // Without the mapping the column is not read: the log has no temperature.
  const ImuLog without = read_log((dir / "a.txt").string(), import_of(kRateProfile));
  EXPECT_FALSE(without.header.has_temperature);
  EXPECT_TRUE(std::isnan(without.samples[0].temperature_c));
}

TEST(ImportText, TemperatureInKelvinAndFahrenheit) {
  const auto dir = test_dir();
  // 21.5 degC, -40 (where C and F meet), 0 and 100 degC.
  write_file(dir / "k.txt",
             "0.01 0 0 0 0 0 1 294.65 70.7\n0.02 0 0 0 0 0 1 233.15 -40\n0.03 0 0 0 0 0 1 273.15 32\n"
             "0.04 0 0 0 0 0 1 373.15 212\n");
  const std::string layout = R"({"format": "rinscal-import/1", "delimiter": "whitespace", "rate_hz": 100,
    "time": {"column": 1, "unit": "s"},
    "gyro": {"kind": "rate", "unit": "deg/s", "x": "+2", "y": "+3", "z": "+4"},
    "accel": {"kind": "increment", "unit": "m/s", "x": "+5", "y": "+6", "z": "+7"}, )" +
                             kSite;
  const ImuLog k = read_log((dir / "k.txt").string(),
                            import_of(layout + R"(, "temperature": {"column": 8, "unit": "K"}})"));
  const ImuLog f = read_log((dir / "k.txt").string(),
                            import_of(layout + R"(, "temperature": {"column": 9, "unit": "F"}})"));
  const double want[] = {21.5, -40.0, 0.0, 100.0};
  ASSERT_EQ(k.samples.size(), 4u);
  ASSERT_EQ(f.samples.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    // K - 273.15 and (F - 32) * 5/9 in doubles: a few ulps of 373 (5.7e-14 each).
    EXPECT_NEAR(k.samples[i].temperature_c, want[i], 1e-13) << i;
    EXPECT_NEAR(f.samples[i].temperature_c, want[i], 1e-13) << i;
  }
  // Where the conversion is exact in doubles, the degC are too.
  EXPECT_EQ(f.samples[3].temperature_c, 100.0);  // 180 * 5/9
  EXPECT_EQ(k.samples[2].temperature_c, 0.0);
}

TEST(ImportText, AnAbsurdOrMissingTemperatureNamesFileLineAndColumn) {
  const auto dir = test_dir();
  const std::string layout = R"({"format": "rinscal-import/1", "delimiter": "whitespace", "rate_hz": 100,
    "time": {"column": 1, "unit": "s"},
    "gyro": {"kind": "rate", "unit": "deg/s", "x": "+2", "y": "+3", "z": "+4"},
    "accel": {"kind": "increment", "unit": "m/s", "x": "+5", "y": "+6", "z": "+7"},
    "temperature": {"column": 8, "unit": "K"}, )" +
                             kSite + "}";
  const std::string x = (dir / "x.txt").string();
  const auto read = [&](const std::string& text) {
    write_file(x, text);
    return error_of([&] { read_log(x, import_of(layout)); });
  };
  EXPECT_EQ(read("0.01 0 0 0 0 0 1 300\n0.02 0 0 0 0 0 1 20\n"),
            x + ":2: column 8: temperature 20 K is -253.14999999999998 degC, outside -100..200 degC "
                "(temperature.column)");
  EXPECT_EQ(read("0.01 0 0 0 0 0 1 300\n0.02 0 0 0 0 0 1 nan\n"),
            x + ":2: column 8: \"nan\" is not finite (temperature.column)");
  EXPECT_EQ(read("0.01 0 0 0 0 0 1 300\n0.02 0 0 0 0 0 1\n"),
            x + ":2: column 8: beyond the line's 7 columns (profile field temperature.column)");
  EXPECT_EQ(read("0.01 0 0 0 0 0 1 473.15\n0.02 0 0 0 0 0 1 173.15\n"), "(no error)");  // +200, -100 degC
}

TEST(ImportText, ARateIsTheMeanOverTheIntervalEndingAtItsStamp) {
  const auto dir = test_dir();
  // 1 deg/s about z: the first sample over the nominal 0.01 s, the second over
  // the 0.02 s since the first stamp (a sample is missing), the third 0.01 s.
  write_file(dir / "r.txt", "0.01 0 0 1 0 0 1\n0.03 0 0 1 0 0 1\n0.04 0 0 1 0 0 1\n");
  const std::string profile = R"({"format": "rinscal-import/1", "delimiter": "whitespace", "rate_hz": 100,
    "time": {"column": 1, "unit": "s"},
    "gyro": {"kind": "rate", "unit": "deg/s", "x": "+2", "y": "+3", "z": "+4"},
    "accel": {"kind": "increment", "unit": "m/s", "x": "+5", "y": "+6", "z": "+7"}, )" +
                              kSite + "}";
  const ImuLog got = read_log((dir / "r.txt").string(), import_of(profile));
  ASSERT_EQ(got.samples.size(), 3u);
  EXPECT_NEAR(got.samples[0].dtheta_rad.z(), units::deg(0.01), 1e-15);
  EXPECT_NEAR(got.samples[1].dtheta_rad.z(), units::deg(0.02), 1e-15);
  EXPECT_NEAR(got.samples[2].dtheta_rad.z(), units::deg(0.01), 1e-15);
  EXPECT_EQ(got.samples[1].dv_m_s.z(), 1.0);  // increments stay as they are
  EXPECT_FALSE(got.header.has_gimbal);
  EXPECT_TRUE(std::isnan(got.samples[0].outer_rad));
  ASSERT_EQ(got.gaps.size(), 1u);  // the reader's gap account holds for imported logs too
}

TEST(ImportText, PulsesWithACounterAndEncoderCounts) {
  const auto dir = test_dir();
  std::string text = "n gx gy gz ax ay az outer inner\n";
  for (int n = 1; n <= 5; ++n) text += std::to_string(n) + "\t3 -2 1   100 0 -7 1024 -2048\n";
  write_file(dir / "b.txt", text);
  const std::string profile = R"({"format": "rinscal-import/1", "delimiter": "whitespace", "skip_lines": 1,
    "time": {"counter": 1, "rate_hz": 200},
    "gyro": {"kind": "increment", "unit": "pulse", "scale": 0.2, "x": "+2", "y": "-3", "z": "+4"},
    "accel": {"kind": "increment", "unit": "pulse", "scale": 1e-5, "x": "+5", "y": "+6", "z": "+7"},
    "gimbal": {"unit": "counts", "counts_per_rev": 4096, "outer": "+8", "inner": "+9"}, )" +
                              kSite + "}";
  const ImuLog got = read_log((dir / "b.txt").string(), import_of(profile));
  ASSERT_EQ(got.samples.size(), 5u);
  EXPECT_DOUBLE_EQ(got.samples[4].t_s, 5.0 / 200);
  EXPECT_DOUBLE_EQ(got.samples[0].dtheta_rad.x(), units::arcsec(0.6));
  EXPECT_DOUBLE_EQ(got.samples[0].dtheta_rad.y(), units::arcsec(0.4));
  EXPECT_DOUBLE_EQ(got.samples[0].dv_m_s.x(), 1e-3);
  EXPECT_DOUBLE_EQ(got.samples[0].outer_rad, units::kPi / 2);
  EXPECT_DOUBLE_EQ(got.samples[0].inner_rad, -units::kPi);
  EXPECT_EQ(got.header.rate_hz, 200.0);
}

TEST(ImportText, ALineThatDoesNotFitNamesFileLineAndColumn) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(3, true);
  const std::string good = rate_layout(log);
  const auto read = [&](const std::string& text) {
    write_file(dir / "x.txt", text);
    return error_of([&] { read_log((dir / "x.txt").string(), import_of(kRateProfile)); });
  };
  const std::string x = (dir / "x.txt").string();
  // Line 5 is the second data row (three header lines).
  std::string text = good;
  std::size_t row2 = text.find('\n', text.find('\n', text.find("---")) + 1) + 1;
  text.replace(text.find(';', text.find(';', row2) + 1) + 1, 4, "warm");
  EXPECT_EQ(read(text), "(no error)");  // column 3 is not read
  text = good;
  const std::size_t col5 = [&] {
    std::size_t at = row2;
    for (int k = 0; k < 4; ++k) at = text.find(';', at) + 1;
    return at;
  }();
  text.insert(col5, "x");
  EXPECT_NE(read(text).find(x + ":5: column 5: \"x"), std::string::npos) << read(text);
  EXPECT_NE(read(text).find("is not a number (gyro.x)"), std::string::npos) << read(text);
  text = good;
  text.replace(row2, text.find('\n', row2) - row2, "2;21,5;1;2;3");
  EXPECT_NE(read(text).find(x + ":5: column 8: beyond the line's 5 columns (profile field accel.x)"),
            std::string::npos)
      << read(text);
  text = good;
  text.replace(row2, text.find(';', row2) - row2, "1");  // the first row is at 1 ms too
  EXPECT_NE(read(text).find(x + ":5: column 1: t = 0.001 s is not after the previous sample's t = 0.001 s"),
            std::string::npos)
      << read(text);
  text = good;
  text.insert(row2, "1.5;");  // a '.' where the profile says the decimal mark is ','
  EXPECT_NE(read(text).find(x + ":5: column 1: \"1.5\" is not a number (time)"), std::string::npos)
      << read(text);
}

TEST(ImportText, ANativeLogOrAnImrLogWithoutItsProfileIsRefused) {
  const auto dir = test_dir();
  const ImuLog log = test::random_log(10, false);
  ImrWriter w((dir / "u.imr").string(), log.header);
  for (const ImuSample& s : log.samples) w.append(s);
  w.close();
  std::string msg = error_of([&] { read_log((dir / "u.imr").string()); });
  EXPECT_NE(msg.find("u.imr: a NovAtel IMR log: read it with an import profile"), std::string::npos) << msg;
  msg = error_of([&] { read_log((dir / "u.imr").string(), import_of(kRateProfile)); });
  EXPECT_NE(msg.find("p.json: time: " + (dir / "u.imr").string() + " is a NovAtel IMR log"),
            std::string::npos)
      << msg;
  msg = error_of([&] {
    read_log((dir / "t.txt").string(), import_of("{\"format\": \"rinscal-import/1\", " + kSite + "}"));
  });
  EXPECT_NE(msg.find("t.txt: cannot open"), std::string::npos) << msg;
  write_file(dir / "t.txt", "1,2,3\n");
  msg = error_of([&] {
    read_log((dir / "t.txt").string(), import_of("{\"format\": \"rinscal-import/1\", " + kSite + "}"));
  });
  EXPECT_NE(msg.find("p.json: time: missing: " + (dir / "t.txt").string() + " is a text log"),
            std::string::npos)
      << msg;
}

// A separate gimbal log: IMU samples at 100 Hz, the gimbal log at 10 Hz.
class GimbalLogTest : public ::testing::Test {
 protected:
  const std::string kProfile = R"({"format": "rinscal-import/1", "delimiter": ",", "rate_hz": 100,
    "time": {"column": 1, "unit": "s"},
    "gyro": {"kind": "increment", "unit": "rad", "x": "+2", "y": "+3", "z": "+4"},
    "accel": {"kind": "increment", "unit": "m/s", "x": "+5", "y": "+6", "z": "+7"}, )" +
                               kSite + R"(,
    "gimbal_log": {"delimiter": ";", "decimal": ",", "skip_lines": 2, "time": {"column": 2, "unit": "ms"},
                   "outer": "-3", "inner": "+1", "unit": "deg"}})";

  // IMU stamps from t0 to t1 s, every 0.01 s.
  std::string imu_log(double t0, double t1) {
    std::string s;
    for (double t = t0; t < t1 + 1e-9; t += 0.01) s += num(t, "%.2f") + ",0,0,0,0,0,0\n";
    return s;
  }
  // outer(t) = -(10 t) deg as the file has it negated, inner(t) = 170 + 50 t deg wrapped to [-180, 180).
  std::string gimbal_log(double t0, double t1) {
    std::string s = "Turntable log\ninner;t_ms;outer\n";
    for (double t = t0; t < t1 + 1e-9; t += 0.1) {
      double inner = 170 + 50 * t;
      if (inner >= 180) inner -= 360;
      s += with_comma(num(inner, "%.6f") + ";" + num(t * 1e3, "%.3f") + ";" + num(10 * t, "%.6f")) + "\n";
    }
    return s;
  }
  ImuLog read(double imu0, double imu1, double g0, double g1) {
    dir_ = test_dir();
    write_file(dir_ / "imu.csv", imu_log(imu0, imu1));
    write_file(dir_ / "gimbal.csv", gimbal_log(g0, g1));
    return read_log((dir_ / "imu.csv").string(), import_of(kProfile, (dir_ / "gimbal.csv").string()));
  }
  std::filesystem::path dir_;
};

TEST_F(GimbalLogTest, AnglesAreInterpolatedToTheImuStamps) {
  const ImuLog got = read(0.01, 2.0, 0.0, 2.0);
  EXPECT_TRUE(got.header.has_gimbal);
  ASSERT_EQ(got.samples.size(), 200u);
  for (const ImuSample& s : got.samples) {
    ASSERT_NEAR(s.outer_rad, units::deg(-10 * s.t_s), 1e-9) << s.t_s;
    // Across the encoder's wrap at 180 deg (t = 0.2 s) the shorter way round.
    const double inner = units::deg(170 + 50 * s.t_s);
    ASSERT_NEAR(std::remainder(s.inner_rad - inner, 2 * units::kPi), 0.0, 1e-9) << s.t_s;
  }
  EXPECT_NEAR(got.samples[14].inner_rad, units::deg(177.5),
              1e-9);  // t = 0.15 s: between 175 and -180 in the file
}

TEST_F(GimbalLogTest, ALogThatDoesNotCoverTheImuLogIsRefused) {
  std::string msg = error_of([&] { read(0.01, 2.0, 0.1, 2.0); });
  EXPECT_NE(msg.find("gimbal.csv: starts at t = 0.1 s, after the IMU log's first sample at t = 0.01 s ("),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("imu.csv:1: column 1): the gimbal log does not cover the IMU log"), std::string::npos)
      << msg;
  msg = error_of([&] { read(0.01, 2.0, 0.0, 1.5); });
  EXPECT_NE(msg.find("gimbal.csv: ends at t = 1.5 s, before the IMU log's sample at t = 1.51 s (" +
                     (dir_ / "imu.csv").string() + ":151: column 1)"),
            std::string::npos)
      << msg;
  msg = error_of([&] { read(100.01, 102.0, 0.0, 2.0); });
  EXPECT_NE(
      msg.find("gimbal.csv: its clock does not overlap the IMU log's: the gimbal log spans t = 0 to 2 s, the "
               "IMU log starts at t = 100.01 s"),
      std::string::npos)
      << msg;
}

TEST_F(GimbalLogTest, TheProfileMustDescribeItAndTheAnglesComeFromOnePlace) {
  dir_ = test_dir();
  write_file(dir_ / "imu.csv", imu_log(0.01, 1.0));
  write_file(dir_ / "gimbal.csv", gimbal_log(0.0, 1.0));
  const std::string g = (dir_ / "gimbal.csv").string();
  const std::string no_section = kProfile.substr(0, kProfile.find(",\n    \"gimbal_log\"")) + "}";
  std::string msg = error_of([&] { read_log((dir_ / "imu.csv").string(), import_of(no_section, g)); });
  EXPECT_NE(msg.find("p.json: gimbal_log: missing: the layout of the gimbal log " + g), std::string::npos)
      << msg;
  std::string both = kProfile;
  both.insert(both.find("\"gimbal_log\""),
              "\"gimbal\": {\"unit\": \"deg\", \"outer\": \"+8\", \"inner\": \"+9\"}, ");
  msg = error_of([&] { read_log((dir_ / "imu.csv").string(), import_of(both, g)); });
  EXPECT_NE(msg.find("p.json: gimbal: the angles would come from two places"), std::string::npos) << msg;
  // A gimbal log whose time does not increase names its line.
  write_file(dir_ / "gimbal.csv", "x\ny\n0;0;0\n0;100;0\n0;100;0\n");
  msg = error_of([&] { read_log((dir_ / "imu.csv").string(), import_of(kProfile, g)); });
  EXPECT_NE(msg.find(g + ":5: column 2: t = 0.1 s is not after the previous record's t = 0.1 s (line 4)"),
            std::string::npos)
      << msg;
}

TEST(Imr, HeaderFieldsSitAtNovatelsOffsets) {
  ImrHeader h;
  h.rate_hz = 200.0;
  h.gyro_scale = 1e-7;
  h.accel_scale = 2e-6;
  h.delta_velocity = false;
  h.utc_or_gps = 2;
  h.time_tag_bias_s = 0.25;
  h.imu_name = "LN-200";
  h.program_name = "rinscal";
  for (bool big : {false, true}) {
    h.big_endian = big;
    unsigned char b[kImrHeaderBytes];
    encode_imr_header(h, b);
    EXPECT_EQ(std::memcmp(b, "$IMURAW\0", 8), 0);
    EXPECT_EQ(b[8], big ? 1 : 0);
    // dDataRateHz at byte 25: 200.0 is 0x4069000000000000.
    EXPECT_EQ(b[big ? 25 : 32], 0x40);
    EXPECT_EQ(b[big ? 26 : 31], 0x69);
    // bDeltaTheta at 17 = 1, bDeltaVelocity at 21 = 0, iUtcOrGpsTime at 49 = 2.
    EXPECT_EQ(b[big ? 20 : 17], 1);
    EXPECT_EQ(b[big ? 24 : 21], 0);
    EXPECT_EQ(b[big ? 52 : 49], 2);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(b + 65)), "LN-200");    // szImuName
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(b + 101)), "rinscal");  // szProgramName
    const ImrHeader back = decode_imr_header(b, "x.imr");
    EXPECT_EQ(back.big_endian, big);
    EXPECT_EQ(back.rate_hz, 200.0);
    EXPECT_EQ(back.gyro_scale, 1e-7);
    EXPECT_EQ(back.accel_scale, 2e-6);
    EXPECT_TRUE(back.delta_theta);
    EXPECT_FALSE(back.delta_velocity);
    EXPECT_EQ(back.utc_or_gps, 2);
    EXPECT_EQ(back.time_tag_bias_s, 0.25);
    EXPECT_EQ(back.imu_name, "LN-200");
  }
}

TEST(Imr, BadHeaderFieldsNameTheirByte) {
  ImrHeader h;
  h.rate_hz = 100;
  h.gyro_scale = h.accel_scale = 1e-8;
  unsigned char b[kImrHeaderBytes];
  const auto msg = [&](auto&& spoil) {
    encode_imr_header(h, b);
    spoil();
    return error_of([&] { decode_imr_header(b, "x.imr"); });
  };
  EXPECT_EQ(msg([&] { b[1] = 'X'; }), "x.imr: byte 0: not a NovAtel IMR file (no \"$IMURAW\")");
  EXPECT_EQ(msg([&] { b[8] = 2; }), "x.imr: byte 8: bIsIntelOrMotorola is 2, not 0 or 1");
  EXPECT_EQ(msg([&] { b[17] = 7; }), "x.imr: byte 17: bDeltaTheta is 7, not 0 or 1");
  EXPECT_EQ(msg([&] { std::memset(b + 25, 0, 8); }),
            "x.imr: byte 25: dDataRateHz is 0, not a positive number");
  EXPECT_EQ(msg([&] { b[48] = 0xBF; }).rfind("x.imr: byte 41: dAccelScaleFactor is -", 0), 0u);
}

TEST(Imr, RecordsAreTimeThenSixInt32) {
  ImrRecord r;
  r.t_s = 345600.005;
  r.gyro = {1, -2, 2147483647};
  r.accel = {-2147483647 - 1, 5, 0};
  for (bool big : {false, true}) {
    unsigned char b[kImrRecordBytes];
    encode_imr_record(r, big, b);
    EXPECT_EQ(b[big ? 15 : 12], 0xFE);  // gy = -2 at byte 12: FE FF FF FF little-endian
    const ImrRecord back = decode_imr_record(b, big);
    EXPECT_EQ(back.t_s, r.t_s);
    EXPECT_EQ(back.gyro, r.gyro);
    EXPECT_EQ(back.accel, r.accel);
  }
}

TEST(Imr, WriterAndReaderKeepTheSamplesToACount) {
  const auto dir = test_dir();
  ImuLog log = test::random_log(3000, true, 5);
  ImrWriter w((dir / "s.imr").string(), log.header);
  for (const ImuSample& s : log.samples) w.append(s);
  w.close();
  EXPECT_EQ(std::filesystem::file_size(dir / "s.imr"), kImrHeaderBytes + 3000 * kImrRecordBytes);
  GimbalLogWriter g((dir / "g.csv").string());
  for (std::size_t i = 0; i < log.samples.size(); ++i)
    if (i % 10 == 0 || i + 1 == log.samples.size()) g.append(log.samples[i]);
  g.close();
  const std::string profile = "{\"format\": \"rinscal-import/1\", " + kSite + R"(, "unit_serial": "U-1",
    "gimbal_log": {"delimiter": ",", "skip_lines": 1, "time": {"column": 1, "unit": "s"},
                   "outer": "+2", "inner": "+3", "unit": "deg"}})";
  const ImuLog got = read_log((dir / "s.imr").string(), import_of(profile, (dir / "g.csv").string()));
  EXPECT_EQ(got.header.rate_hz, 1000.0);
  EXPECT_EQ(got.header.unit_serial, "U-1");
  ASSERT_EQ(got.samples.size(), log.samples.size());
  const double gyro_count = units::deg(kImrWriterGyroScaleDeg), accel_count = kImrWriterAccelScaleMps;
  Vec3 sum_gyro = Vec3::Zero(), sum_accel = Vec3::Zero();
  for (std::size_t i = 0; i < got.samples.size(); ++i) {
    ASSERT_EQ(got.samples[i].t_s, log.samples[i].t_s);
    const Vec3 dg = got.samples[i].dtheta_rad - log.samples[i].dtheta_rad;
    const Vec3 da = got.samples[i].dv_m_s - log.samples[i].dv_m_s;
    ASSERT_LE(dg.cwiseAbs().maxCoeff(), gyro_count * (1 + 1e-9)) << i;  // one count at the most
    ASSERT_LE(da.cwiseAbs().maxCoeff(), accel_count * (1 + 1e-9)) << i;
    sum_gyro += dg;
    sum_accel += da;
    // The remainder carried: no stretch drifts by more than half a count.
    ASSERT_LE(sum_gyro.cwiseAbs().maxCoeff(), 0.5 * gyro_count * (1 + 1e-6)) << i;
    ASSERT_LE(sum_accel.cwiseAbs().maxCoeff(), 0.5 * accel_count * (1 + 1e-6)) << i;
  }
  // The gimbal log at a tenth of the rate: the random angles are interpolated,
  // so only the records' own stamps give them back.
  for (std::size_t i = 0; i < got.samples.size(); i += 10) {
    ASSERT_NEAR(got.samples[i].outer_rad, log.samples[i].outer_rad, 1e-12) << i;
    ASSERT_NEAR(got.samples[i].inner_rad, log.samples[i].inner_rad, 1e-12) << i;
  }
}

TEST(Imr, BigEndianRatesAndATornLastRecord) {
  const auto dir = test_dir();
  ImrHeader h;
  h.big_endian = true;
  h.delta_theta = h.delta_velocity = false;  // scaled rates: deg/s and m/s^2 per count
  h.rate_hz = 100;
  h.gyro_scale = 1e-3;
  h.accel_scale = 1e-4;
  std::string bytes(kImrHeaderBytes, '\0');
  encode_imr_header(h, reinterpret_cast<unsigned char*>(bytes.data()));
  for (int k = 1; k <= 3; ++k) {
    ImrRecord r;
    r.t_s = 1000.0 + 0.01 * (k == 3 ? 4 : k);  // the third 0.02 s after the second
    r.gyro = {1000, 0, -2000};
    r.accel = {0, 0, 98066};
    unsigned char b[kImrRecordBytes];
    encode_imr_record(r, true, b);
    bytes.append(reinterpret_cast<const char*>(b), sizeof b);
  }
  bytes += std::string(20, '\x01');  // a record cut short by a crash
  write_file(dir / "r.imr", bytes);
  const ImuLog got =
      read_log((dir / "r.imr").string(), import_of("{\"format\": \"rinscal-import/1\", " + kSite + "}"));
  ASSERT_EQ(got.samples.size(), 3u);
  EXPECT_FALSE(got.header.has_gimbal);
  EXPECT_NEAR(got.samples[0].dtheta_rad.x(), units::deg(1.0) * 0.01,
              1e-15);  // 1 deg/s over the nominal 0.01 s
  EXPECT_NEAR(got.samples[2].dtheta_rad.z(), units::deg(-2.0) * 0.02,
              1e-13);  // 1000.04 - 1000.02 is not 0.02 exactly
  EXPECT_NEAR(got.samples[1].dv_m_s.z(), 9.8066 * 0.01, 1e-10);
  ASSERT_FALSE(got.warnings.empty());
  EXPECT_NE(got.warnings.front().find("r.imr: byte 608: the last 20 bytes are not a whole 32-byte record"),
            std::string::npos)
      << got.warnings.front();
  // Time that does not increase names the record's byte.
  bytes.resize(kImrHeaderBytes + 2 * kImrRecordBytes);
  bytes += bytes.substr(kImrHeaderBytes + kImrRecordBytes, kImrRecordBytes);
  write_file(dir / "r.imr", bytes);
  const std::string msg = error_of([&] {
    read_log((dir / "r.imr").string(), import_of("{\"format\": \"rinscal-import/1\", " + kSite + "}"));
  });
  EXPECT_NE(msg.find("r.imr: byte 576: t = 1000.02 s is not after the previous sample's t = 1000.02 s"),
            std::string::npos)
      << msg;
}
