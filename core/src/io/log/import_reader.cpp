#include "import_reader.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>

#include "../decimal.h"
#include "rinscal/io/log/imr.h"
#include "rinscal/math/units.h"
#include "text_lines.h"

namespace rinscal::detail {
namespace {

constexpr const char* kWhat = "a text log";

// One row of a text file cut into fields by a profile's TextLayout; numbers
// read with its decimal mark, errors "FILE:LINE: column N: why (field)".
class ColumnFile {
 public:
  ColumnFile(const std::string& filename, const TextLayout& layout) : in_(filename, kWhat), layout_(layout) {}

  // The next data row: after the skip_lines, not blank, not a "#" comment.
  bool next_row() {
    std::string_view line;
    for (;;) {
      if (!in_.next(line)) return false;
      if (in_.line() == 1 && line.substr(0, 3) == "\xEF\xBB\xBF")
        line.remove_prefix(3);  // UTF-8 byte-order mark
      if (in_.line() <= layout_.skip_lines) continue;
      line = trim(line);
      if (!line.empty() && line.front() != '#') break;
    }
    split(line);
    return true;
  }

  double value(std::size_t column, const std::string& field) const {
    if (column > fields_.size())
      in_.error(in_.line(), "column " + std::to_string(column) + ": beyond the line's " +
                                std::to_string(fields_.size()) + " columns (profile field " + field + ")");
    const std::string_view text = trim(fields_[column - 1]);
    double v = 0.0;
    if (const char* why = parse_decimal(text, layout_.decimal, v))
      in_.error(in_.line(),
                "column " + std::to_string(column) + ": " + quoted(text) + " " + why + " (" + field + ")");
    return v;
  }
  double value(const SignedColumn& c) const { return c.sign * value(c.column, c.field); }

  const std::string& filename() const { return in_.filename(); }
  std::size_t line() const { return in_.line(); }
  std::string place(std::size_t column) const {
    return in_.filename() + ":" + std::to_string(in_.line()) + ": column " + std::to_string(column);
  }

 private:
  void split(std::string_view line) {
    fields_.clear();
    if (layout_.whitespace) {
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) fields_.push_back(line.substr(i, j - i));
        i = j;
      }
      return;
    }
    for (std::size_t start = 0;;) {
      const std::size_t d = line.find(layout_.delimiter, start);
      fields_.push_back(line.substr(start, d == std::string_view::npos ? line.npos : d - start));
      if (d == std::string_view::npos) return;
      start = d + 1;
    }
  }

  LineReader in_;
  TextLayout layout_;
  std::vector<std::string_view> fields_;  // views into the reader's line
};

// A record as the file states it, in SI: increments (rad, m/s) or rates
// (rad/s, m/s^2) as the source's flags say; the angles NaN when it has none.
struct RawSample {
  double t_s = 0.0;
  Vec3 gyro = Vec3::Zero(), accel = Vec3::Zero();
  double outer_rad = std::numeric_limits<double>::quiet_NaN();
  double inner_rad = std::numeric_limits<double>::quiet_NaN();
  double temperature_c = std::numeric_limits<double>::quiet_NaN();
};

class RecordSource {
 public:
  virtual ~RecordSource() = default;
  virtual bool next(RawSample& s) = 0;
  // Where the record just read is, for messages: "FILE:LINE: column N" of its
  // time, or "FILE: byte N".
  virtual std::string place() const = 0;
};

class TextSource : public RecordSource {
 public:
  TextSource(const std::string& filename, const ImportProfile& p) : file_(filename, p.text), p_(p) {}
  bool next(RawSample& s) override {
    if (!file_.next_row()) return false;
    s.t_s = file_.value(p_.time.column, p_.time.field) * p_.time.s_per_unit;
    for (int i = 0; i < 3; ++i) {
      s.gyro[i] = file_.value(p_.gyro.axes[i]) * p_.gyro.si_per_unit;
      s.accel[i] = file_.value(p_.accel.axes[i]) * p_.accel.si_per_unit;
    }
    if (p_.gimbal) {
      s.outer_rad = file_.value(p_.gimbal->outer) * p_.gimbal->rad_per_unit;
      s.inner_rad = file_.value(p_.gimbal->inner) * p_.gimbal->rad_per_unit;
    }
    if (const auto& t = p_.temperature) {
      const double value = file_.value(t->column, t->field);
      s.temperature_c = (value + t->offset) * t->c_per_unit;
      if (!(s.temperature_c >= kMinTemperatureC && s.temperature_c <= kMaxTemperatureC))
        throw LogError(file_.place(t->column) + ": temperature " + shortest(value) + " " + t->unit + " is " +
                       shortest(s.temperature_c) + " degC, outside " + shortest(kMinTemperatureC) + ".." +
                       shortest(kMaxTemperatureC) + " degC (" + t->field + ")");
    }
    return true;
  }
  std::string place() const override { return file_.place(p_.time.column); }

 private:
  ColumnFile file_;
  const ImportProfile& p_;
};

class ImrSource : public RecordSource {
 public:
  ImrSource(const std::string& filename, std::vector<std::string>& warnings)
      : filename_(filename), file_(std::fopen(filename.c_str(), "rb")), warnings_(warnings) {
    if (!file_) throw LogError(filename + ": cannot open: " + std::strerror(errno));
    unsigned char bytes[kImrHeaderBytes];
    if (std::fread(bytes, 1, sizeof bytes, file_) != sizeof bytes) {
      std::fclose(file_);
      throw LogError(filename + ": byte 0: shorter than the 512-byte NovAtel IMR header");
    }
    try {
      header_ = decode_imr_header(bytes, filename);
    } catch (...) {
      std::fclose(file_);
      throw;
    }
    offset_ = kImrHeaderBytes;
    gyro_si_ = units::deg(header_.gyro_scale);
  }
  ~ImrSource() override { std::fclose(file_); }
  ImrSource(const ImrSource&) = delete;
  ImrSource& operator=(const ImrSource&) = delete;

  const ImrHeader& imr() const { return header_; }

  bool next(RawSample& s) override {
    if (pos_ == buffer_.size() && !fill()) return false;
    const ImrRecord r = decode_imr_record(&buffer_[pos_], header_.big_endian);
    record_offset_ = offset_ - (buffer_.size() - pos_);
    pos_ += kImrRecordBytes;
    s.t_s = r.t_s;
    for (int i = 0; i < 3; ++i) {
      s.gyro[i] = r.gyro[i] * gyro_si_;
      s.accel[i] = r.accel[i] * header_.accel_scale;
    }
    return true;
  }
  std::string place() const override { return filename_ + ": byte " + std::to_string(record_offset_); }

 private:
  // Whole records into the buffer; a torn last record (a crash while writing) is reported, not read.
  bool fill() {
    buffer_.resize(4096 * kImrRecordBytes);
    const std::size_t got = std::fread(buffer_.data(), 1, buffer_.size(), file_);
    if (got < buffer_.size() && std::ferror(file_))
      throw LogError(filename_ + ": read error: " + std::strerror(errno));
    const std::size_t whole = got - got % kImrRecordBytes;
    if (whole < got)
      warnings_.push_back(filename_ + ": byte " + std::to_string(offset_ + whole) + ": the last " +
                          std::to_string(got - whole) + " bytes are not a whole 32-byte record, ignored");
    buffer_.resize(whole);
    offset_ += got;
    pos_ = 0;
    return whole > 0;
  }

  std::string filename_;
  std::FILE* file_;
  std::vector<std::string>& warnings_;
  ImrHeader header_;
  double gyro_si_ = 0.0;  // rad (or rad/s) per count
  std::vector<unsigned char> buffer_;
  std::size_t pos_ = 0;
  std::uint64_t offset_ = 0;         // file offset after the buffer
  std::uint64_t record_offset_ = 0;  // of the record last read
};

double wrap_pi(double a) { return a - 2.0 * units::kPi * std::round(a / (2.0 * units::kPi)); }

// The angles of a separate gimbal log at the IMU time stamps, read along
// with the IMU log: linear between the two records around each stamp, the
// shorter way round where an encoder wraps. It must cover the IMU log.
class GimbalLog {
 public:
  GimbalLog(const std::string& filename, const GimbalLogLayout& layout)
      : file_(filename, layout.text), layout_(layout) {}

  // t_s never decreases from call to call (the IMU log's time is checked first).
  void at(double t_s, const RecordSource& imu, double& outer_rad, double& inner_rad) {
    if (!started_) {
      started_ = true;
      if (!advance()) throw LogError(file_.filename() + ": no gimbal records");
      prev_ = next_;
      if (t_s < prev_.t_s)
        throw LogError(file_.filename() + ": starts at t = " + shortest(prev_.t_s) +
                       " s, after the IMU log's first sample at t = " + shortest(t_s) + " s (" + imu.place() +
                       "): the gimbal log does not cover the IMU log (both must be on one clock)");
    }
    while (next_.t_s < t_s) {
      prev_ = next_;
      if (!advance()) {
        if (first_sample_)
          throw LogError(file_.filename() +
                         ": its clock does not overlap the IMU log's: the gimbal log spans t = " +
                         shortest(first_t_s_) + " to " + shortest(prev_.t_s) +
                         " s, the IMU log starts at t = " + shortest(t_s) + " s (" + imu.place() + ")");
        throw LogError(file_.filename() + ": ends at t = " + shortest(prev_.t_s) +
                       " s, before the IMU log's sample at t = " + shortest(t_s) + " s (" + imu.place() +
                       "): the gimbal log does not cover the IMU log");
      }
    }
    first_sample_ = false;
    // From the nearer record, so that a stamp on a record gets its angles as
    // written, and every angle is within half a step of one in the file.
    const double f = next_.t_s > prev_.t_s ? (t_s - prev_.t_s) / (next_.t_s - prev_.t_s) : 0.0;
    const auto between = [f](double a, double b) {
      const double d = wrap_pi(b - a);
      return f <= 0.5 ? a + f * d : b - (1.0 - f) * d;
    };
    outer_rad = between(prev_.outer_rad, next_.outer_rad);
    inner_rad = between(prev_.inner_rad, next_.inner_rad);
  }

 private:
  struct Record {
    double t_s = 0.0, outer_rad = 0.0, inner_rad = 0.0;
    std::size_t line = 0;
  };

  bool advance() {
    if (!file_.next_row()) return false;
    Record r;
    r.t_s = file_.value(layout_.time.column, layout_.time.field) * layout_.time.s_per_unit;
    r.outer_rad = file_.value(layout_.angles.outer) * layout_.angles.rad_per_unit;
    r.inner_rad = file_.value(layout_.angles.inner) * layout_.angles.rad_per_unit;
    r.line = file_.line();
    if (have_record_ && !(r.t_s > next_.t_s))
      throw LogError(file_.place(layout_.time.column) + ": t = " + shortest(r.t_s) +
                     " s is not after the previous record's t = " + shortest(next_.t_s) + " s (line " +
                     std::to_string(next_.line) + ")");
    if (!have_record_) first_t_s_ = r.t_s;
    have_record_ = true;
    next_ = r;
    return true;
  }

  ColumnFile file_;
  GimbalLogLayout layout_;
  Record prev_, next_;
  double first_t_s_ = 0.0;
  bool started_ = false, have_record_ = false, first_sample_ = true;
};

}  // namespace

bool is_imr_file(const std::string& filename) {
  char magic[sizeof kImrMagic] = {};
  std::ifstream in(filename, std::ios::binary);
  in.read(magic, sizeof magic);
  return in && std::memcmp(magic, kImrMagic, sizeof magic) == 0;
}

struct ImportReader::Impl {
  LogHeader header;
  ImportProfile profile;
  std::unique_ptr<RecordSource> source;
  std::optional<GimbalLog> gimbal_log;
  bool gyro_rate = false, accel_rate = false;
  bool have_prev = false;
  double prev_t_s = 0.0;
  std::vector<std::string> warnings;
};

ImportReader::ImportReader(const std::string& filename, const LogImport& import)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.profile = import.profile;
  const ImportProfile& p = m.profile;
  const auto refuse = [&](const std::string& field, const std::string& why) {
    throw ImportProfileError(p.source + ": " + field + ": " + why);
  };
  if (is_imr_file(filename)) {
    if (p.has_text_layout)
      refuse("time", filename +
                         " is a NovAtel IMR log, which carries its own layout: its profile gives only"
                         " site, unit_serial and gimbal_log");
    auto imr = std::make_unique<ImrSource>(filename, m.warnings);
    m.header.rate_hz = imr->imr().rate_hz;
    m.gyro_rate = !imr->imr().delta_theta;
    m.accel_rate = !imr->imr().delta_velocity;
    m.source = std::move(imr);
  } else {
    if (!p.has_text_layout)
      refuse("time",
             "missing: " + filename +
                 " is a text log, and this profile has no text layout (time, gyro, accel); a NovAtel IMR"
                 " log would start with \"$IMURAW\"");
    m.header.rate_hz = p.rate_hz;
    m.gyro_rate = p.gyro.rate;
    m.accel_rate = p.accel.rate;
    m.source = std::make_unique<TextSource>(filename, m.profile);
  }
  if (!import.gimbal_log.empty()) {
    if (!p.gimbal_log) refuse("gimbal_log", "missing: the layout of the gimbal log " + import.gimbal_log);
    if (p.gimbal)
      refuse("gimbal", "the angles would come from two places, the log's columns and the gimbal log " +
                           import.gimbal_log);
    m.gimbal_log.emplace(import.gimbal_log, *p.gimbal_log);
  }
  m.header.site = p.site;
  m.header.unit_serial = p.unit_serial;
  m.header.has_gimbal = p.gimbal.has_value() || m.gimbal_log.has_value();
  m.header.has_temperature = p.temperature.has_value();
}

ImportReader::~ImportReader() = default;

const LogHeader& ImportReader::header() const { return impl_->header; }
const std::vector<std::string>& ImportReader::warnings() const { return impl_->warnings; }

bool ImportReader::next_block(std::vector<ImuSample>& samples, std::size_t max_samples) {
  Impl& m = *impl_;
  samples.clear();
  RawSample raw;
  while (samples.size() < max_samples && m.source->next(raw)) {
    const auto fail = [&](const std::string& why) { throw LogError(m.source->place() + ": " + why); };
    if (!std::isfinite(raw.t_s) || !raw.gyro.allFinite() || !raw.accel.allFinite() ||
        std::isinf(raw.outer_rad) || std::isinf(raw.inner_rad))
      fail("a value is out of range once in SI units");
    if (m.have_prev && !(raw.t_s > m.prev_t_s))
      fail("t = " + shortest(raw.t_s) + " s is not after the previous sample's t = " + shortest(m.prev_t_s) +
           " s");
    // A rate is the mean over the interval that ends at its stamp; the first
    // sample's interval is the nominal one, as no stamp precedes it.
    const double dt_s = m.have_prev ? raw.t_s - m.prev_t_s : 1.0 / m.header.rate_hz;
    ImuSample s;
    s.t_s = raw.t_s;
    s.dtheta_rad = m.gyro_rate ? Vec3(raw.gyro * dt_s) : raw.gyro;
    s.dv_m_s = m.accel_rate ? Vec3(raw.accel * dt_s) : raw.accel;
    if (m.gimbal_log) {
      m.gimbal_log->at(raw.t_s, *m.source, s.outer_rad, s.inner_rad);
    } else {
      s.outer_rad = raw.outer_rad;
      s.inner_rad = raw.inner_rad;
    }
    s.temperature_c = raw.temperature_c;
    samples.push_back(s);
    m.have_prev = true;
    m.prev_t_s = raw.t_s;
  }
  return !samples.empty();
}

}  // namespace rinscal::detail
