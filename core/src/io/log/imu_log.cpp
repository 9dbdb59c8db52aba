#include "rinscal/io/log/imu_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>

#include "../decimal.h"
#include "import_reader.h"
#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/nav/sample_gap.h"

namespace rinscal {

namespace {

// Gap finding one block at a time, so that a gap across a block boundary is
// found as within one vector.
class GapScan {
 public:
  explicit GapScan(double rate_hz) : rate_hz_(rate_hz) {}
  void add(const std::vector<ImuSample>& samples) {
    if (!(rate_hz_ > 0.0)) return;
    const double dt = 1.0 / rate_hz_;
    for (const ImuSample& s : samples) {
      const double step = s.t_s - prev_t_s_;
      if (!first_ && is_gap(step, dt)) {
        // A step of k intervals means k - 1 samples are missing.
        const auto missing = static_cast<std::size_t>(std::llround(step / dt)) - 1;
        gaps_.push_back({prev_t_s_, step, missing});
      }
      prev_t_s_ = s.t_s;
      first_ = false;
    }
  }
  const std::vector<LogGap>& gaps() const { return gaps_; }

 private:
  double rate_hz_;
  bool first_ = true;
  double prev_t_s_ = 0.0;
  std::vector<LogGap> gaps_;
};

LogFormat format_of(const std::string& filename) {
  char magic[sizeof kNativeLogMagic] = {};
  std::ifstream in(filename, std::ios::binary);
  if (!in) throw LogError(filename + ": cannot open");
  in.read(magic, sizeof magic);
  return std::memcmp(magic, kNativeLogMagic, sizeof magic) == 0 ? LogFormat::Native : LogFormat::ImuCsv;
}

void refuse_imr_without_profile(const std::string& filename) {
  if (detail::is_imr_file(filename))
    throw LogError(
        filename +
        ": a NovAtel IMR log: read it with an import profile (rinscal-import/1) that gives its site");
}

}  // namespace

LogKind detect_log_kind(const std::string& filename) {
  if (format_of(filename) == LogFormat::Native) return LogKind::Native;
  if (detail::is_imr_file(filename)) return LogKind::Imr;
  std::ifstream in(filename, std::ios::binary);
  std::string head(64, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.compare(0, 3, "\xEF\xBB\xBF") == 0) head.erase(0, 3);  // UTF-8 byte-order mark
  const std::size_t start = head.find_first_not_of(" \t");
  return start != std::string::npos &&
                 head.compare(start, std::strlen(kImuCsvMagicPrefix), kImuCsvMagicPrefix) == 0
             ? LogKind::ImuCsv
             : LogKind::Text;
}

std::vector<LogGap> find_gaps(const std::vector<ImuSample>& samples, double rate_hz) {
  GapScan scan(rate_hz);
  scan.add(samples);
  return scan.gaps();
}

std::string describe_gaps(const std::vector<LogGap>& gaps) {
  if (gaps.empty()) return {};
  std::size_t missing = 0;
  const LogGap* largest = &gaps.front();
  for (const LogGap& g : gaps) {
    missing += g.missing_samples;
    if (g.length_s > largest->length_s) largest = &g;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%zu gap%s in the sample times, %zu samples missing, largest %.6g s after t = %.6g s",
                gaps.size(), gaps.size() == 1 ? "" : "s", missing, largest->length_s, largest->after_t_s);
  return buf;
}

ImuSample to_increments(const LogHeader& h, const ImuSample& s) {
  if (h.raw_units != "pulses") return s;
  ImuSample out = s;
  out.dtheta_rad = s.dtheta_rad.cwiseProduct(h.gyro_nominal_scale);
  out.dv_m_s = s.dv_m_s.cwiseProduct(h.accel_nominal_scale);
  return out;
}

void convert_to_increments(ImuLog& log) {
  for (ImuSample& s : log.samples) s = to_increments(log.header, s);
  log.header.raw_units = "increments";
  log.header.gyro_nominal_scale = Vec3::Ones();
  log.header.accel_nominal_scale = Vec3::Ones();
}

// Samples of a log with a temperature column that have none or an absurd
// one: a native log stores what the recorder had, so these are reported,
// not refused (the CSV and import readers refuse them at their line).
struct TemperatureScan {
  struct Count {
    std::size_t samples = 0;
    double first_t_s = 0.0, first_value = 0.0;
    void add(const ImuSample& s) {
      if (samples++ == 0) first_t_s = s.t_s, first_value = s.temperature_c;
    }
  };
  void add(const std::vector<ImuSample>& block) {
    for (const ImuSample& s : block)
      if (!s.has_temperature())
        missing.add(s);
      else if (!(s.temperature_c >= kMinTemperatureC && s.temperature_c <= kMaxTemperatureC))
        absurd.add(s);
  }
  static std::string count(std::size_t n) { return std::to_string(n) + (n == 1 ? " sample" : " samples"); }
  void report(const std::string& filename, std::vector<std::string>& warnings) const {
    if (missing.samples > 0)
      warnings.push_back(filename + ": " + count(missing.samples) +
                         " without a temperature, the first at t = " + detail::shortest(missing.first_t_s) +
                         " s");
    if (absurd.samples > 0)
      warnings.push_back(filename + ": " + count(absurd.samples) + " with a temperature outside " +
                         detail::shortest(kMinTemperatureC) + ".." + detail::shortest(kMaxTemperatureC) +
                         " degC, the first " + detail::shortest(absurd.first_value) +
                         " degC at t = " + detail::shortest(absurd.first_t_s) + " s");
  }
  Count missing, absurd;
};

// One of the three readers, re-blocked to at most kBlockSamples because a
// native block may hold up to kMaxBlockSamples.
struct LogReader::Impl {
  Impl(const std::string& name, LogFormat format) : filename(name) {
    if (format == LogFormat::Detect) format = format_of(name);
    if (format == LogFormat::Native) {
      native.emplace(name);
    } else {
      refuse_imr_without_profile(name);
      csv.emplace(name);
    }
    gaps = GapScan(header().rate_hz);
  }
  Impl(const std::string& name, const LogImport& import) : filename(name) {
    if (format_of(name) == LogFormat::Native)
      throw LogError(name + ": a native log carries its own layout; an import profile is for other logs");
    imported.emplace(name, import);
    gaps = GapScan(header().rate_hz);
  }
  const LogHeader& header() const {
    return native ? native->header() : csv ? csv->header() : imported->header();
  }
  bool next_file_block() {
    taken = 0;
    if (native) return native->next_block(file_block);
    return csv ? csv->next_block(file_block, kBlockSamples) : imported->next_block(file_block, kBlockSamples);
  }
  void finish() {
    done = true;
    if (imported) warnings = imported->warnings();
    if (native)
      for (const SkippedRange& s : native->report().skipped)
        warnings.push_back(filename + ": byte " + std::to_string(s.offset) + ": skipped " +
                           std::to_string(s.length) + " bytes (" + (s.samples_estimated ? "about " : "") +
                           std::to_string(s.samples) + " samples): " + s.reason);
    temperatures.report(filename, warnings);
    if (!gaps.gaps().empty()) warnings.push_back(filename + ": " + describe_gaps(gaps.gaps()));
  }

  std::string filename;
  std::optional<NativeLogReader> native;  // exactly one of the three
  std::optional<ImuCsvReader> csv;
  std::optional<detail::ImportReader> imported;
  std::vector<ImuSample> file_block;
  std::size_t taken = 0;  // samples of file_block already returned
  GapScan gaps{0.0};
  TemperatureScan temperatures;
  std::vector<std::string> warnings;
  std::size_t samples = 0;
  bool done = false;
};

LogReader::LogReader(const std::string& filename, LogFormat format)
    : impl_(std::make_unique<Impl>(filename, format)) {}

LogReader::LogReader(const std::string& filename, const LogImport& import)
    : impl_(std::make_unique<Impl>(filename, import)) {}

LogReader::~LogReader() = default;

const LogHeader& LogReader::header() const { return impl_->header(); }
const std::vector<LogGap>& LogReader::gaps() const { return impl_->gaps.gaps(); }
const std::vector<std::string>& LogReader::warnings() const { return impl_->warnings; }
std::size_t LogReader::samples_read() const { return impl_->samples; }
const RecoveryReport* LogReader::recovery() const {
  return impl_->native ? &impl_->native->report() : nullptr;
}

bool LogReader::next(std::vector<ImuSample>& block) {
  Impl& m = *impl_;
  block.clear();
  if (m.done) return false;
  if (m.taken == m.file_block.size() && !m.next_file_block()) {
    m.finish();
    return false;
  }
  const std::size_t n = std::min(kBlockSamples, m.file_block.size() - m.taken);
  const auto from = m.file_block.begin() + static_cast<std::ptrdiff_t>(m.taken);
  block.assign(from, from + static_cast<std::ptrdiff_t>(n));
  m.taken += n;
  m.samples += n;
  m.gaps.add(block);
  if (m.header().has_temperature) m.temperatures.add(block);
  return true;
}

namespace {

ImuLog read_all(LogReader& reader, RecoveryReport* recovery) {
  ImuLog log;
  log.header = reader.header();
  if (const RecoveryReport* r = reader.recovery()) {
    // Reserve once from the file size so that the samples are not copied while growing.
    const std::size_t record =
        8 * (7 + (log.header.has_gimbal ? 2 : 0) + (log.header.has_temperature ? 1 : 0));
    log.samples.reserve(static_cast<std::size_t>(r->file_size / record));
  }
  std::vector<ImuSample> block;
  while (reader.next(block)) log.samples.insert(log.samples.end(), block.begin(), block.end());
  log.gaps = reader.gaps();
  log.warnings = reader.warnings();
  if (recovery && reader.recovery()) *recovery = *reader.recovery();
  return log;
}

}  // namespace

ImuLog read_log(const std::string& filename, LogFormat format, RecoveryReport* recovery) {
  LogReader reader(filename, format);
  return read_all(reader, recovery);
}

ImuLog read_log(const std::string& filename, const LogImport& import) {
  LogReader reader(filename, import);
  return read_all(reader, nullptr);
}

}  // namespace rinscal
