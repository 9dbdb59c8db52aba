// rinscal --batch (--log FILE | --simulate [--scenario FILE]) ...: one
// calibration, its verdict against the acceptance limits, its outputs and its
// archive session. The input is streamed block by block into the calibrator's
// sample store, so a log is never held beside its samples.

#include <unistd.h>

#include <QApplication>
#include <QDateTime>
#include <QFileInfo>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "batch.h"
#include "input/job_input.h"
#include "jobs.h"
#include "output.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/archive_run.h"
#include "rinscal/db/provenance.h"
#include "rinscal/db/sha256.h"
#include "rinscal/io/document/compensation_file.h"
#include "rinscal/io/document/noise_file.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/document/settings_file.h"
#include "rinscal/report/calibration_report.h"
#include "rinscal/simulation/scenario.h"

namespace rinscal::app {
namespace {

Scheme scheme_named(const QString& name) {
  if (name == QLatin1String("backtracking")) return Scheme::Backtracking;
  if (name == QLatin1String("traditional")) return Scheme::Traditional;
  throw Failure{kBadInput, "--scheme: expected backtracking or traditional, got \"" + str(name) + "\""};
}

// What a calibration is of, as its outputs and its archive session name it.
struct Run {
  QString unitSerial, operatorName;
  RotationPath path;  // the session's: the scenario's, else --path, else Table 2
  CalibrationSettings settings;
  LimitsOption limits;
  std::optional<StationRecord> station;  // --station-file
  QDateTime startedUtc;                  // the session's; its date is the one the certificate is judged on
};

// The run's session in the --db archive, opened before the long computation
// so that a bad --db fails fast.
struct ArchiveSession {
  db::Archive archive;
  std::optional<qint64> id;
  // The unit's active set before this run (what the change is measured against) and its session.
  std::optional<ImuErrors> previous;
  std::optional<qint64> previousSession;
  double previousTemperatureC = std::numeric_limits<double>::quiet_NaN();  // its session's mean

  // The failure to throw, the session (if any) marked failed with it.
  Failure fail(int code, const std::string& why) {
    if (id) archive.finishSession(*id, db::SessionState::Failed, QString::fromStdString(why));
    return Failure{code, why};
  }
};

void openSession(ArchiveSession& s, const Options& o, const JobInput& input, const Run& run) {
  open_archive(s.archive, o, o.value("db"));
  if (const auto active = s.archive.activeParameterSet(run.unitSerial)) {
    s.previous = active->parameters().value;
    s.previousSession = active->sessionId;
    if (const auto from = s.archive.session(active->sessionId))
      s.previousTemperatureC = from->temperature.mean_c;
  }
  db::NewSession ns;
  ns.unitSerial = run.unitSerial;
  ns.operatorName = run.operatorName;
  ns.notes = o.value("notes");
  ns.source = input.simulated() ? db::SessionSource::Simulation : db::SessionSource::Log;
  ns.logPath = input.archivedLogPath();
  ns.rotationPathJson = QString::fromStdString(path_to_json(run.path));
  ns.settingsJson = QString::fromStdString(settings_file_json(run.settings));
  ns.softwareVersion = db::softwareVersion();
  ns.softwareBuild = db::softwareBuild();
  ns.limitsJson = QString::fromStdString(run.limits.text);
  if (run.station) ns.stationJson = QString::fromStdString(station_to_json(*run.station));
  ns.startedUtc = run.startedUtc;
  s.id = s.archive.createSession(ns);
  if (!s.id) throw Failure{kBadInput, str(s.archive.lastError())};
}

// The calibrator's result over the whole input, and the length of the data (s).
struct Calibrated {
  CalibrationResult result;
  double durationS = 0.0;
};

Calibrated calibrate(const Options& o, JobInput& input, const Run& run, ArchiveSession& session) {
  const bool verbose = !o.isSet("quiet");
  const LogHeader& header = input.header();
  Calibrator calibrator(header.site, run.settings);
  double firstT = 0.0, lastT = 0.0;
  std::size_t count = 0;
  input.stream([&](const ImuSample& s) {
    if (count++ == 0) firstT = s.t_s;
    lastT = s.t_s;
    calibrator.push(to_increments(header, s));  // a log of raw pulses is calibrated in rad and m/s
  });
  if (!input.simulated() && verbose)
    std::printf("read %zu samples at %.0f Hz from %s\n", count, header.rate_hz, qPrintable(o.value("log")));
  if (calibrator.samples().size() < Calibrator::kMinSamples)
    throw session.fail(kBadInput, input.name() + ": " + std::to_string(calibrator.samples().size()) +
                                      " usable samples, at least " + std::to_string(Calibrator::kMinSamples) +
                                      " needed to calibrate");
  const bool terminal = isatty(fileno(stderr)) != 0;
  std::optional<ProgressLine> progressLine;
  if (o.isSet("progress") || (verbose && terminal)) progressLine.emplace(terminal);
  Calibrated c{calibrator.run(progressLine ? &*progressLine : nullptr),
               count == 0 ? 0.0 : lastT - firstT + 1.0 / header.rate_hz};
  progressLine.reset();
  for (const std::string& w : c.result.warnings) std::fprintf(stderr, "rinscal: warning: %s\n", w.c_str());
  if (!c.result.ok) throw session.fail(kInternalError, "calibration failed: " + c.result.error);
  return c;
}

void printCalibration(const Run& run, const CalibrationResult& result, const std::optional<ImuErrors>& truth,
                      const AcceptanceResult& acceptance, const ArchiveSession& session) {
  print_passes(
      run.settings.scheme == Scheme::Backtracking ? "backtracking calibration" : "traditional calibration",
      result);
  if (session.previous)
    std::printf("compared with the active parameter set of unit %s (session %lld)\n",
                qPrintable(run.unitSerial), static_cast<long long>(session.previousSession.value_or(0)));
  print_noise(result.noise);
  print_temperature(result.temperature);
  print_table(result, truth, acceptance);
  print_acceptance(acceptance, run.limits.name);
}

// --json, --acceptance, --compensation and --history.
void writeResultFiles(const Options& o, const CalibrationResult& result, const std::string& acceptanceJson) {
  const ParameterSet estimate{result.estimate, result.sigma};
  if (o.isSet("json")) write_text(add_noise_report(params_to_json(estimate), result.noise), o.text("json"));
  if (o.isSet("acceptance")) write_text(acceptanceJson, o.text("acceptance"));
  if (o.isSet("compensation")) save_compensation(result.estimate, o.text("compensation"));
  if (o.isSet("history")) write_history(result, o.text("history"));
}

// The estimate, a simulation's truth, the history and the verdict; an
// accepted estimate becomes the unit's active set (db::archiveRun's rule).
void archiveResult(ArchiveSession& session, const Options& o, const JobInput& input, const Run& run,
                   const CalibrationResult& result, const AcceptanceResult& acceptance,
                   const std::optional<ImuErrors>& truth, const std::string& acceptanceJson) {
  db::ArchivedRun archived;
  archived.estimate = {result.estimate, result.sigma};
  if (input.simulated()) archived.truth = truth;
  archived.history = &result.history;
  archived.temperature = result.temperature;
  archived.limitsJson = QString::fromStdString(run.limits.text);
  archived.acceptanceJson = QString::fromStdString(acceptanceJson);
  archived.passed = acceptance.passed;
  archived.state = db::SessionState::Complete;
  if (!db::archiveRun(session.archive, *session.id, archived))
    throw Failure{kInternalError, "archive: " + str(session.archive.lastError())};
  if (!o.isSet("quiet"))
    std::printf("archived as session %lld in %s%s\n", static_cast<long long>(*session.id),
                qPrintable(session.archive.path()),
                acceptance.passed ? ", now the active parameter set of the unit" : "");
}

void writeCalibrationReport(const Options& o, const JobInput& input, const Run& run, const Calibrated& c,
                            const AcceptanceResult& acceptance, const ArchiveSession& session) {
  report::CalibrationReportData rd;
  rd.unitSerial = run.unitSerial;
  rd.operatorName = run.operatorName;
  rd.notes = o.value("notes");
  rd.site = input.header().site;
  if (o.isSet("log")) {
    rd.logName = QFileInfo(o.value("log")).fileName();
    rd.logSha256 = db::sha256Of(o.value("log"));
  } else {
    rd.logName = o.isSet("save-log")
                     ? QFileInfo(o.value("save-log")).fileName() + QStringLiteral(" (simulated)")
                     : QStringLiteral("simulated session, not recorded");
    if (o.isSet("save-log")) rd.logSha256 = db::sha256Of(o.value("save-log"));
  }
  rd.durationS = c.durationS;
  rd.rateHz = input.header().rate_hz;
  rd.path = run.path;
  rd.scheme = run.settings.scheme;
  rd.rounds = run.settings.rounds;
  rd.result = &c.result;
  rd.acceptance = acceptance;
  rd.limitsName = QString::fromStdString(run.limits.name);
  rd.previousSession = session.previousSession;
  rd.sessionId = session.id;
  rd.stand = run.station;
  rd.limitsSha256 = db::sha256OfText(QString::fromStdString(run.limits.text));
  rd.settingsSha256 = db::sha256OfText(QString::fromStdString(settings_file_json(run.settings)));
  write_report(rd, o, !o.isSet("quiet"));
}

}  // namespace

int runCalibration(const Options& o) {
  if (o.isSet("simulate") == o.isSet("log"))
    throw Failure{kBadInput, "give exactly one input: --simulate or --log FILE"};
  const bool verbose = !o.isSet("quiet");
  std::optional<RotationPath> userPath;
  if (o.isSet("path")) userPath = load_path(o.text("path"));
  Run run;
  run.settings = calibration_settings(o);
  JobInput input(o, {default_scenario, userPath, false}, run.settings);
  run.path = input.simulated() ? input.scenario()->path : userPath.value_or(table2_path());
  std::optional<ImuErrors> truth;
  if (const Scenario* sc = input.scenario()) {
    truth = sc->truth;
    if (o.isSet("save-truth")) save_params({sc->truth, std::nullopt}, o.text("save-truth"));
    if (verbose)
      std::printf("simulated %zu samples at %.0f Hz (%.0f s), unit %s\n", input.simulatedSamples(),
                  sc->rate_hz, sc->duration_s, sc->unit_serial.c_str());
  }
  if (o.isSet("truth")) truth = load_params(o.text("truth")).value;
  if (o.isSet("unit")) input.setUnitSerial(o.text("unit"));
  if (o.isSet("scheme")) run.settings.scheme = scheme_named(o.value("scheme"));
  if (o.isSet("rounds")) run.settings.rounds = static_cast<int>(o.number("rounds", 1.0));
  run.limits = limits_option(o);
  run.station = station_option(o);
  run.startedUtc = QDateTime::currentDateTimeUtc();
  run.unitSerial = input.unitSerial();
  run.operatorName = operator_name(o);
  check_report_folder(o);  // before the long computation, as a bad --db fails
  ArchiveSession session;
  if (o.isSet("db")) openSession(session, o, input, run);

  const Calibrated c = calibrate(o, input, run, session);
  AcceptanceResult acceptance = judge_calibration(
      run.limits.limits, c.result, ChangeReference{session.previous, session.previousTemperatureC, {}, NAN});
  if (run.station)
    judge_certificate(acceptance, run.limits.limits, *run.station,
                      str(run.startedUtc.date().toString(Qt::ISODate)));
  const std::string acceptanceJson = acceptance_to_json(acceptance, run.limits.name, c.result.noise);

  if (verbose) printCalibration(run, c.result, truth, acceptance, session);
  writeResultFiles(o, c.result, acceptanceJson);
  if (session.id) archiveResult(session, o, input, run, c.result, acceptance, truth, acceptanceJson);
  if (o.isSet("report")) writeCalibrationReport(o, input, run, c, acceptance, session);
  return acceptance.passed ? kAccepted : kRejected;
}

}  // namespace rinscal::app
