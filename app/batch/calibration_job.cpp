// rinscal --batch (--log FILE | --simulate [--scenario FILE]) ...: one
// calibration, its verdict against the acceptance limits, its outputs and its
// archive session. A log is streamed block by block into the calibrator's
// sample store, so the file is never held beside its samples.

#include <unistd.h>

#include <QApplication>
#include <QFileInfo>
#include <cstdio>
#include <memory>
#include <optional>

#include "batch.h"
#include "jobs.h"
#include "log_input.h"
#include "output.h"
#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/session_support.h"
#include "rinscal/io/document/compensation_file.h"
#include "rinscal/io/document/noise_file.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/document/settings_file.h"
#include "rinscal/io/log/gimbal_log.h"
#include "rinscal/io/log/imr.h"
#include "rinscal/io/log/imu_csv.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/report/report.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"

namespace rinscal::app {
namespace {

Scheme scheme_named(const QString& name) {
  if (name == QLatin1String("backtracking")) return Scheme::Backtracking;
  if (name == QLatin1String("traditional")) return Scheme::Traditional;
  throw Failure{kBadInput, "--scheme: expected backtracking or traditional, got \"" + str(name) + "\""};
}

}  // namespace

int runCalibration(const Options& o) {
  if (o.isSet("simulate") == o.isSet("log"))
    throw Failure{kBadInput, "give exactly one input: --simulate or --log FILE"};
  const bool verbose = !o.isSet("quiet");
  const bool simulated = o.isSet("simulate");
  std::optional<RotationPath> userPath;
  if (o.isSet("path")) userPath = load_path(o.text("path"));
  RotationPath sessionPath = userPath ? *userPath : table2_path();
  CalibrationSettings settings = calibration_settings(o);
  std::optional<ImuErrors> truthValues;

  // The input: its header now, its samples once the calibrator exists.
  // A simulation is streamed like a log, sample by sample into the calibrator.
  std::optional<Simulator> simulator;
  std::unique_ptr<LogReader> reader;
  LogHeader header;
  if (simulated) {
    Scenario sc = o.isSet("scenario") ? load_scenario(o.text("scenario")) : default_scenario();
    if (userPath) sc.path = *userPath;
    sessionPath = sc.path;
    if (o.isSet("rate")) sc.rate_hz = o.number("rate", 50.0);
    if (o.isSet("duration")) sc.duration_s = o.number("duration", 1.0);
    if (o.isSet("seed")) sc.seeds = seeds_from_base(static_cast<std::uint64_t>(o.number("seed", 0.0)));
    for (const PathProblem& p : validate(sc.path, default_gimbal_limits(), sc.duration_s))
      throw Failure{kBadInput, "rotation path: " + p.message};
    simulator.emplace(sc);
    header = simulated_header(sc);
    truthValues = sc.truth;
    // The simulated unit declares its grade, as a real unit does; --noise defaults keeps the defaults.
    if (o.value("noise") != QLatin1String("defaults")) match_sensor_noise(settings, sc.sensors);
    if (o.isSet("save-truth")) save_params({sc.truth, std::nullopt}, o.text("save-truth"));
    if (verbose)
      std::printf("simulated %zu samples at %.0f Hz (%.0f s), unit %s\n", simulator->sample_count(),
                  sc.rate_hz, sc.duration_s, sc.unit_serial.c_str());
  } else {
    reader = openLog(o);
    header = reader->header();
  }
  if (o.isSet("truth")) truthValues = load_params(o.text("truth")).value;
  if (o.isSet("unit")) header.unit_serial = o.text("unit");

  if (o.isSet("scheme")) settings.scheme = scheme_named(o.value("scheme"));
  if (o.isSet("rounds")) settings.rounds = static_cast<int>(o.number("rounds", 1.0));
  const LimitsOption limits = limits_option(o);
  const QString unitSerial =
      QString::fromStdString(header.unit_serial.empty() ? "unknown" : header.unit_serial);
  const QString operatorText = o.isSet("operator") ? o.value("operator") : db::loginName();
  check_report_folder(o);  // before the long computation, as a bad --db fails
  // The archive is opened before the long computation, so a bad --db fails fast.
  db::Archive archive;
  std::optional<qint64> sessionId, previousSession;
  std::optional<ImuErrors> previous;
  if (o.isSet("db")) {
    open_archive(archive, o, o.value("db"));
    // The unit's active set before this run: what the change is measured against.
    if (const auto active = archive.activeParameterSet(unitSerial)) {
      previous = active->parameters().value;
      previousSession = active->sessionId;
    }
    db::NewSession ns;
    ns.unitSerial = unitSerial;
    ns.operatorName = operatorText;
    ns.notes = o.value("notes");
    ns.source = simulated ? db::SessionSource::Simulation : db::SessionSource::Log;
    ns.logPath = o.isSet("log")        ? QFileInfo(o.value("log")).absoluteFilePath()
                 : o.isSet("save-log") ? QFileInfo(o.value("save-log")).absoluteFilePath()
                                       : QString();
    ns.rotationPathJson = QString::fromStdString(path_to_json(sessionPath));
    ns.settingsJson = QString::fromStdString(settings_file_json(settings));
    ns.softwareVersion = db::softwareVersion();
    sessionId = archive.createSession(ns);
    if (!sessionId) throw Failure{kBadInput, str(archive.lastError())};
  }
  const auto failSession = [&](int code, const std::string& why) {
    if (sessionId) archive.finishSession(*sessionId, db::SessionState::Failed, QString::fromStdString(why));
    return Failure{code, why};
  };

  Calibrator calibrator(header.site, settings);
  std::optional<SampleCopy> copy;
  if (o.isSet("save-log") || o.isSet("save-gimbal-log")) copy.emplace(o, header);
  double firstT = 0.0, lastT = 0.0;
  std::size_t count = 0;
  const auto take = [&](const ImuSample& s) {
    if (count++ == 0) firstT = s.t_s;
    lastT = s.t_s;
    calibrator.push(to_increments(header, s));  // a log of raw pulses is calibrated in rad and m/s
    if (copy) copy->append(s);
  };
  stream_input(simulator ? &*simulator : nullptr, reader.get(), take);
  if (!simulated && verbose)
    std::printf("read %zu samples at %.0f Hz from %s\n", count, header.rate_hz, qPrintable(o.value("log")));
  if (copy) copy->close();
  if (calibrator.samples().size() < Calibrator::kMinSamples)
    throw failSession(kBadInput, (simulated ? std::string("the simulated session") : o.text("log")) + ": " +
                                     std::to_string(calibrator.samples().size()) +
                                     " usable samples, at least " + std::to_string(Calibrator::kMinSamples) +
                                     " needed to calibrate");
  const double durationS = count == 0 ? 0.0 : lastT - firstT + 1.0 / header.rate_hz;

  const bool terminal = isatty(fileno(stderr)) != 0;
  std::optional<ProgressLine> progressLine;
  if (o.isSet("progress") || (verbose && terminal)) progressLine.emplace(terminal);
  const CalibrationResult result = calibrator.run(progressLine ? &*progressLine : nullptr);
  progressLine.reset();
  for (const std::string& w : result.warnings) std::fprintf(stderr, "rinscal: warning: %s\n", w.c_str());
  if (!result.ok) throw failSession(kInternalError, "calibration failed: " + result.error);
  const ParameterSet estimate{result.estimate, result.sigma};
  const AcceptanceResult acceptance = judge_calibration(limits.limits, result, previous);
  const std::string acceptanceJson = acceptance_to_json(acceptance, limits.name, result.noise);
  if (verbose) {
    print_passes(
        settings.scheme == Scheme::Backtracking ? "backtracking calibration" : "traditional calibration",
        result);
    if (previous)
      std::printf("compared with the active parameter set of unit %s (session %lld)\n",
                  qPrintable(unitSerial), static_cast<long long>(previousSession.value_or(0)));
    print_noise(result.noise);
    print_table(result, truthValues, acceptance);
    print_acceptance(acceptance, limits.name);
  }
  if (o.isSet("json")) write_text(add_noise_report(params_to_json(estimate), result.noise), o.text("json"));
  if (o.isSet("acceptance")) write_text(acceptanceJson, o.text("acceptance"));
  if (o.isSet("compensation")) save_compensation(result.estimate, o.text("compensation"));
  if (o.isSet("history")) write_history(result, o.text("history"));
  if (sessionId) {
    // An accepted estimate becomes the unit's active set (db::archiveRun's rule).
    db::ArchivedRun run;
    run.estimate = estimate;
    if (simulated) run.truth = truthValues;
    run.history = &result.history;
    run.limitsJson = QString::fromStdString(limits.text);
    run.acceptanceJson = QString::fromStdString(acceptanceJson);
    run.passed = acceptance.passed;
    run.state = db::SessionState::Complete;
    if (!db::archiveRun(archive, *sessionId, run))
      throw Failure{kInternalError, "archive: " + str(archive.lastError())};
    if (verbose)
      std::printf("archived as session %lld in %s%s\n", static_cast<long long>(*sessionId),
                  qPrintable(archive.path()),
                  acceptance.passed ? ", now the active parameter set of the unit" : "");
  }
  if (o.isSet("report")) {
    report::ReportData rd;
    rd.unitSerial = unitSerial;
    rd.operatorName = operatorText;
    rd.notes = o.value("notes");
    rd.site = header.site;
    if (o.isSet("log")) {
      rd.logName = QFileInfo(o.value("log")).fileName();
      rd.logSha256 = db::sha256Of(o.value("log"));
    } else {
      rd.logName = o.isSet("save-log")
                       ? QFileInfo(o.value("save-log")).fileName() + QStringLiteral(" (simulated)")
                       : QStringLiteral("simulated session, not recorded");
      if (o.isSet("save-log")) rd.logSha256 = db::sha256Of(o.value("save-log"));
    }
    rd.durationS = durationS;
    rd.rateHz = header.rate_hz;
    rd.path = sessionPath;
    rd.scheme = settings.scheme;
    rd.rounds = settings.rounds;
    rd.result = &result;
    rd.acceptance = acceptance;
    rd.limitsName = QString::fromStdString(limits.name);
    rd.previousSession = previousSession;
    rd.sessionId = sessionId;
    write_report(rd, o, verbose);
  }
  return acceptance.passed ? kAccepted : kRejected;
}

}  // namespace rinscal::app
