#include "rinscal/io/log/imu_csv.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string_view>
#include <system_error>

#include "../decimal.h"
#include "file_output.h"
#include "rinscal/math/units.h"
#include "text_lines.h"

namespace rinscal {
namespace {

constexpr const char* kMagicLine = "# rinscal-imu-csv 1";
constexpr std::array<const char*, 9> kColumns = {"t",    "dtheta_x", "dtheta_y",  "dtheta_z", "dv_x",
                                                 "dv_y", "dv_z",     "outer_deg", "inner_deg"};
constexpr std::size_t kBaseColumns = 7;
constexpr std::size_t kMaxColumns = kColumns.size() + 1;
constexpr const char* kTemperatureColumn = "temperature_c";

// The columns of a layout: the base, the gimbal angles, the temperature last.
struct Layout {
  bool gimbal = false;
  bool temperature = false;
  std::size_t size() const { return (gimbal ? kColumns.size() : kBaseColumns) + (temperature ? 1 : 0); }
  const char* name(std::size_t i) const {
    return i < size() - (temperature ? 1 : 0) ? kColumns[i] : kTemperatureColumn;
  }
};

using detail::is_space;
using detail::LineReader;
using detail::quoted;
using detail::trim;

constexpr const char* kWhat = "a rinscal-imu-csv file";

// Parses a whole field as a finite double; `what` names it in errors.
double parse_number(const LineReader& in, std::string_view text, const std::string& what) {
  const std::string_view s = trim(text);
  double v = 0.0;
  if (const char* why = detail::parse_decimal(s, '.', v))
    in.error(in.line(), what + ": " + quoted(s) + " " + why);
  return v;
}

struct Metadata {
  std::optional<double> rate_hz, latitude_deg, longitude_deg, height_m;
  bool rate_quantity = false;
};

void parse_metadata_line(const LineReader& in, std::string_view text, Metadata& md, LogHeader& h,
                         std::vector<std::string>& seen) {
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j])) ++j;
    if (i == j) break;
    const std::string_view token = text.substr(i, j - i);
    i = j;
    const std::size_t eq = token.find('=');
    if (eq == std::string_view::npos || eq == 0)
      in.error(in.line(), "metadata " + quoted(token) + " is not key=value");
    const std::string key(token.substr(0, eq));
    const std::string_view value = token.substr(eq + 1);
    for (const std::string& k : seen)
      if (k == key) in.error(in.line(), "metadata key " + key + " given twice");
    seen.push_back(key);
    if (key == "rate_hz") {
      md.rate_hz = parse_number(in, value, "rate_hz");
      if (!(*md.rate_hz > 0.0)) in.error(in.line(), "rate_hz must be positive");
    } else if (key == "latitude_deg") {
      md.latitude_deg = parse_number(in, value, "latitude_deg");
      if (std::abs(*md.latitude_deg) > 90.0) in.error(in.line(), "latitude_deg is outside [-90, 90]");
    } else if (key == "longitude_deg") {
      md.longitude_deg = parse_number(in, value, "longitude_deg");
    } else if (key == "height_m") {
      md.height_m = parse_number(in, value, "height_m");
    } else if (key == "unit_serial") {
      h.unit_serial = std::string(value);
    } else if (key == "quantity") {
      if (value != "increment" && value != "rate")
        in.error(in.line(), "quantity must be increment or rate, not " + quoted(value));
      md.rate_quantity = value == "rate";
    } else {
      h.metadata.emplace_back(key, std::string(value));
    }
  }
}

// Splits a row at commas into at most fields.size() views; returns the column count.
std::size_t split_row(std::string_view row, std::array<std::string_view, kMaxColumns>& fields) {
  std::size_t n = 0, start = 0;
  for (;;) {
    const std::size_t comma = row.find(',', start);
    const std::string_view f = row.substr(start, comma == std::string_view::npos ? row.npos : comma - start);
    if (n < fields.size()) fields[n] = f;
    ++n;
    if (comma == std::string_view::npos) return n;
    start = comma + 1;
  }
}

std::string expected_header() {
  std::string s;
  for (std::size_t i = 0; i < kBaseColumns; ++i) s += (i ? "," : "") + std::string(kColumns[i]);
  return s + "[,outer_deg,inner_deg][," + kTemperatureColumn + "]";
}

Layout parse_header_row(const LineReader& in, std::string_view row) {
  std::array<std::string_view, kMaxColumns> f;
  const std::size_t n = split_row(row, f);
  if (n < kBaseColumns || n > kMaxColumns)
    in.error(in.line(), "bad header row: " + std::to_string(n) + " columns, expected " + expected_header());
  // 8 columns is the base and the temperature (the gimbal angles come in pairs).
  const Layout layout{n >= kColumns.size(), n == kBaseColumns + 1 || n == kMaxColumns};
  for (std::size_t i = 0; i < n; ++i)
    if (trim(f[i]) != layout.name(i))
      in.error(in.line(), "bad header row: column " + std::to_string(i + 1) + " is " + quoted(trim(f[i])) +
                              ", expected \"" + layout.name(i) + "\"");
  return layout;
}

bool metadata_token_ok(const std::string& s) {
  for (char c : s)
    if (is_space(c) || c == '\n') return false;
  return true;
}

}  // namespace

struct ImuCsvReader::Impl {
  explicit Impl(const std::string& filename) : in(filename, kWhat) {}
  LineReader in;
  LogHeader header;
  Layout layout;
  bool rate_quantity = false;
  double prev_t_s = 0.0;
  std::size_t prev_line = 0;  // 0 before the first row
};

ImuCsvReader::ImuCsvReader(const std::string& filename) : impl_(std::make_unique<Impl>(filename)) {
  LineReader& in = impl_->in;
  LogHeader& h = impl_->header;
  std::string_view line;
  if (!in.next(line)) in.error(1, std::string("empty file, expected \"") + kMagicLine + "\"");
  if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte-order mark
  line = trim(line);
  if (line != kMagicLine) {
    if (line.substr(0, std::strlen(kImuCsvMagicPrefix)) == kImuCsvMagicPrefix)
      in.error(1, "unsupported version " + quoted(line.substr(std::strlen(kImuCsvMagicPrefix))) +
                      " (this program reads rinscal-imu-csv 1)");
    in.error(1, std::string("not a rinscal-imu-csv file (first line must be \"") + kMagicLine + "\")");
  }

  Metadata md;
  std::vector<std::string> seen;
  bool header_row = false;
  while (in.next(line)) {
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() != '#') {
      impl_->layout = parse_header_row(in, line);
      header_row = true;
      break;
    }
    parse_metadata_line(in, line.substr(1), md, h, seen);
  }
  if (!header_row) in.error(in.line(), "no header row (expected " + expected_header() + ")");
  const std::pair<const std::optional<double>*, const char*> required[] = {
      {&md.rate_hz, "rate_hz"},
      {&md.latitude_deg, "latitude_deg"},
      {&md.longitude_deg, "longitude_deg"},
      {&md.height_m, "height_m"}};
  for (const auto& [value, key] : required)
    if (!value->has_value())
      in.error(in.line(), std::string("missing required metadata ") + key + " (a \"# " + key +
                              "=...\" line before the header row)");
  h.rate_hz = *md.rate_hz;
  h.site = {units::deg(*md.latitude_deg), units::deg(*md.longitude_deg), *md.height_m};
  h.has_gimbal = impl_->layout.gimbal;
  h.has_temperature = impl_->layout.temperature;
  impl_->rate_quantity = md.rate_quantity;
}

ImuCsvReader::~ImuCsvReader() = default;

const LogHeader& ImuCsvReader::header() const { return impl_->header; }

bool ImuCsvReader::next_block(std::vector<ImuSample>& samples, std::size_t max_samples) {
  Impl& m = *impl_;
  LineReader& in = m.in;
  const double dt = 1.0 / m.header.rate_hz;
  samples.clear();
  std::array<std::string_view, kMaxColumns> f;
  std::array<double, kMaxColumns> v{};
  const std::size_t columns = m.layout.size();
  std::string_view line;
  while (samples.size() < max_samples && in.next(line)) {
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == '#') in.error(in.line(), "metadata line after the header row");
    const std::size_t n = split_row(line, f);
    if (n != columns)
      in.error(in.line(), "expected " + std::to_string(columns) + " columns, found " + std::to_string(n));
    for (std::size_t i = 0; i < n; ++i)
      v[i] = parse_number(in, f[i], std::string("column ") + m.layout.name(i));
    ImuSample s;
    s.t_s = v[0];
    if (m.prev_line > 0 && !(s.t_s > m.prev_t_s))
      in.error(in.line(), "t = " + detail::shortest(s.t_s) + " is not after the previous sample's t = " +
                              detail::shortest(m.prev_t_s) + " (line " + std::to_string(m.prev_line) + ")");
    s.dtheta_rad = Vec3(v[1], v[2], v[3]);
    s.dv_m_s = Vec3(v[4], v[5], v[6]);
    if (m.rate_quantity) {  // rad/s and m/s^2 held over the nominal interval
      s.dtheta_rad *= dt;
      s.dv_m_s *= dt;
    }
    if (m.header.has_gimbal) {
      s.outer_rad = units::deg(v[7]);
      s.inner_rad = units::deg(v[8]);
    }
    if (m.layout.temperature) {
      s.temperature_c = v[n - 1];
      if (!(s.temperature_c >= kMinTemperatureC && s.temperature_c <= kMaxTemperatureC))
        in.error(in.line(), std::string("column ") + kTemperatureColumn + ": " + quoted(trim(f[n - 1])) +
                                " degC is outside " + detail::shortest(kMinTemperatureC) + ".." +
                                detail::shortest(kMaxTemperatureC) + " degC (a sensor fault?)");
    }
    samples.push_back(s);
    m.prev_t_s = s.t_s;
    m.prev_line = in.line();
  }
  return !samples.empty();
}

ImuLog read_imu_csv(const std::string& filename) { return read_log(filename, LogFormat::ImuCsv); }

void write_imu_csv(const ImuLog& log, const std::string& filename) {
  ImuCsvWriter w(filename, log.header);
  for (const ImuSample& s : log.samples) w.append(s);
  w.close();
}

ImuCsvWriter::ImuCsvWriter(const std::string& filename, const LogHeader& header)
    : filename_(filename), header_(header) {
  if (!(header.rate_hz > 0.0) || !std::isfinite(header.rate_hz))
    throw LogError(filename + ": rate_hz must be positive, not " + detail::shortest(header.rate_hz));
  auto check = [&](const std::string& what, const std::string& s) {
    if (s.empty() || !metadata_token_ok(s))
      throw LogError(filename + ": metadata " + what + " " + quoted(s) +
                     " cannot be written (empty or contains white space)");
  };
  if (!header.unit_serial.empty()) check("unit_serial", header.unit_serial);
  for (const auto& [key, value] : header.metadata) {
    check("key", key);
    check(key, value);
    if (key.find('=') != std::string::npos)
      throw LogError(filename + ": metadata key " + quoted(key) + " contains =");
    for (const char* known :
         {"rate_hz", "latitude_deg", "longitude_deg", "height_m", "unit_serial", "quantity"})
      if (key == known) throw LogError(filename + ": metadata key " + key + " is reserved by the format");
  }
  file_ = detail::create_file(filename);
  buffer_ = std::string(kMagicLine) + "\n# rate_hz=" + detail::shortest(header.rate_hz) +
            "\n# latitude_deg=" + detail::user_decimal(header.site.latitude_rad, units::to_deg, units::deg) +
            " longitude_deg=" + detail::user_decimal(header.site.longitude_rad, units::to_deg, units::deg) +
            " height_m=" + detail::shortest(header.site.height_m) + "\n";
  if (!header.unit_serial.empty()) buffer_ += "# unit_serial=" + header.unit_serial + "\n";
  for (const auto& [key, value] : header.metadata) buffer_ += "# " + key + "=" + value + "\n";
  const Layout layout{header.has_gimbal, header.has_temperature};
  for (std::size_t i = 0; i < layout.size(); ++i) buffer_ += (i ? "," : "") + std::string(layout.name(i));
  buffer_ += "\n";
}

ImuCsvWriter::~ImuCsvWriter() { detail::close_file_quietly(file_, buffer_); }

void ImuCsvWriter::append(const ImuSample& sample) {
  if (!file_) throw LogError(filename_ + ": append after close");
  if (header_.has_gimbal && !sample.has_gimbal())
    throw LogError(filename_ + ": sample at t = " + detail::shortest(sample.t_s) +
                   " has no gimbal angles but the header declares them");
  if (header_.has_temperature &&
      !(sample.temperature_c >= kMinTemperatureC && sample.temperature_c <= kMaxTemperatureC))
    throw LogError(filename_ + ": sample at t = " + detail::shortest(sample.t_s) + " has temperature " +
                   detail::shortest(sample.temperature_c) + " degC, outside " +
                   detail::shortest(kMinTemperatureC) + ".." + detail::shortest(kMaxTemperatureC) +
                   " degC (the header declares a temperature column)");
  const ImuSample s = to_increments(header_, sample);
  char buf[32];
  auto put = [&](double x) {
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    buffer_.append(buf, r.ptr);
  };
  put(s.t_s);
  for (int i = 0; i < 3; ++i) buffer_ += ',', put(s.dtheta_rad[i]);
  for (int i = 0; i < 3; ++i) buffer_ += ',', put(s.dv_m_s[i]);
  if (header_.has_gimbal) {
    buffer_ += ',' + detail::user_decimal(s.outer_rad, units::to_deg, units::deg);
    buffer_ += ',' + detail::user_decimal(s.inner_rad, units::to_deg, units::deg);
  }
  if (header_.has_temperature) buffer_ += ',', put(s.temperature_c);
  buffer_ += '\n';
  detail::write_when_full(file_, buffer_, filename_);
}

void ImuCsvWriter::close() { detail::close_file(file_, buffer_, filename_); }

}  // namespace rinscal
