#pragma once
// What the batch jobs print and write alike: the parameter table with its
// verdicts, the acceptance summary, the filter passes, the progress line, and
// the small text outputs. Write errors are Failure (exit 2) naming the file.

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "options.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/document/station_file.h"
#include "rinscal/report/calibration_report.h"

namespace rinscal::db {
class Archive;
}

namespace rinscal::app {

// --operator, else the login name: who the archive and the report name.
QString operator_name(const Options& o);
// Opens location (--db, or the default for the jobs that read one) with
// --operator as the actor and --station as the station; Failure (exit 2) with
// the archive's message otherwise.
void open_archive(db::Archive& archive, const Options& o, const QString& location);

// Parameter table in user units; with a truth, its error and error/sigma too;
// with a previous active set, the change; and the acceptance verdict of each row.
void print_table(const CalibrationResult& r, const std::optional<ImuErrors>& truth,
                 const AcceptanceResult& acceptance);
void print_acceptance(const AcceptanceResult& a, const std::string& limits_name);
// The path's steps with the attitude letters after each (path_job.cpp).
void print_path(const RotationPath& path);
// "backtracking calibration, 2 passes: reverse NIS 5.98; forward NIS 6.01;"
void print_passes(const char* what, const CalibrationResult& r);

// The noise the filter used, where it came from, and what the data showed.
void print_noise(const NoiseReport& noise);
// "mean 20.00 degC, span 0.40 degC, rate +1.20 degC/h", or "not in the log".
std::string temperature_text(const SessionTemperature& t);
// "temperature: " and that.
void print_temperature(const SessionTemperature& t);
// --settings and --noise: the filter's settings and where its white noise
// comes from (rinscal/calibration/noise_identification.h has the precedence).
CalibrationSettings calibration_settings(const Options& o);

std::string read_text(const std::string& filename);
void write_text(const std::string& text, const std::string& filename);
// The convergence history as CSV (rinscal-history 1).
void write_history(const CalibrationResult& r, const std::string& filename);

// --limits FILE or the shipped defaults: the limits, their text (archived
// with the verdict) and the name the verdict gives them.
struct LimitsOption {
  AcceptanceLimits limits;
  std::string text, name;
};
LimitsOption limits_option(const Options& o);
// --station-file FILE (rinscal-station/1), read when the run starts so that a
// bad file fails before the computation (exit 2, naming the file and the
// field); empty without the option.
std::optional<StationRecord> station_option(const Options& o);

// The language of the report (--language, default English), checked when
// the run starts: Failure (exit 2) for one the report does not speak.
QString report_language(const Options& o);

// A --report that cannot be written fails before the long computation.
void check_report_folder(const Options& o);
// Writes --report with draw(filename) in the language of the report, then
// says so (verbose); Failure for a report that cannot be written.
void write_pdf(const Options& o, bool verbose, const std::function<QString(const QString& filename)>& draw);
// Writes the acceptance report as --report with the provenance (software
// version and build, time, the station: --station, else the host name) filled in.
void write_report(report::CalibrationReportData data, const Options& o, bool verbose);

// The progress line on stderr (--progress; on by default on a terminal): phase,
// percent and ETA, at most four updates a second. On a terminal the line is
// rewritten in place; otherwise each update is a line of its own.
class ProgressLine : public CalibrationObserver {
 public:
  explicit ProgressLine(bool terminal) : terminal_(terminal) {}
  ~ProgressLine() override {
    if (terminal_ && printed_) std::fputc('\n', stderr);
  }
  void on_progress(const CalibrationProgress& p) override;

 private:
  bool terminal_;
  bool printed_ = false;
  Phase phase_ = Phase::Alignment;
  int round_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
};

}  // namespace rinscal::app
