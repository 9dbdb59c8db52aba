#include "batch.h"

#include "device_job.h"  // --device (device session)

#include <unistd.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "rinscal/acceptance.h"
#include "rinscal/calibrator.h"
#include "rinscal/compensation_file.h"
#include "rinscal/db/archive.h"
#include "rinscal/imu_csv.h"
#include "rinscal/native_log.h"
#include "rinscal/params_json.h"
#include "rinscal/scenario.h"
#include "rinscal/simulated_session.h"
#include "rinscal/ui/main_window.h"
#include "rinscal/ui/report.h"
#include "rinscal/ui/session_support.h"
#include "rinscal/units.h"
#include "rinscal/version.h"

namespace rinscal::app {
namespace {

const char* const kExitCodes =
    "Exit codes:\n"
    "  0  accepted (or the requested job completed)\n"
    "  1  calibration completed but acceptance failed\n"
    "  2  bad usage or bad input (the message names the file, line or field)\n"
    "  3  internal error (filter divergence and the like)\n";

// A failure that ends the run with an exit code and a message on stderr.
struct Failure {
  int code;
  std::string message;
};

std::string str(const QString& s) { return s.toStdString(); }

void print_path(const RotationPath& path) {
  const auto letters = attitude_letters_per_step(path);
  std::printf("Rotation path: %s (ends at %.0f s)\n", path.name.c_str(), path.end_s);
  std::printf("%4s %9s %6s %9s %10s %12s %10s %9s\n", "step", "start_s", "axis", "angle_deg", "rate_deg_s",
              "accel_deg_s2", "duration_s", "attitude");
  std::printf("%4d %9.1f %6s %9s %10s %12s %10s %9s\n", 0, 0.0, "-", "-", "-", "-", "-", letters[0].c_str());
  for (std::size_t i = 0; i < path.steps.size(); ++i) {
    const RotationStep& s = path.steps[i];
    std::printf("%4zu %9.1f %6s %+9.1f %10.1f %12.1f %10.2f %9s\n", i + 1, s.start_s,
                s.axis == GimbalAxis::Inner ? "inner" : "outer", s.angle_deg, s.rate_deg_s, s.accel_deg_s2,
                step_duration_s(s), letters[i + 1].c_str());
  }
}

// Parameter table in user units; with a truth, its error and error/sigma too;
// with a previous active set, the change; and the acceptance verdict of each row.
void print_table(const CalibrationResult& r, const std::optional<ImuErrors>& truth,
                 const AcceptanceResult& acceptance) {
  const CalibVector est = r.estimate.to_vector(), sig = r.sigma.to_vector();
  const CalibVector tru = truth ? truth->to_vector() : CalibVector::Zero();
  const char* change = acceptance.has_previous ? "change" : "";
  if (truth)
    std::printf("%-24s %12s %10s %12s %10s %7s  %-6s %10s  %s\n", "parameter", "estimate", "1-sigma", "truth",
                "error", "err/sig", "unit", change, "verdict");
  else
    std::printf("%-24s %12s %10s  %-6s %10s  %s\n", "parameter", "estimate", "1-sigma", "unit", change,
                "verdict");
  double sum_z2 = 0.0;
  int within3 = 0;
  for (int i = 0; i < kNumCalibParams; ++i) {
    const ParamUnit& u = calib_param_units()[i];
    const double k = u.si_per_unit;
    const ParamVerdict& v = acceptance.parameters[i];
    char delta[32] = "";
    if (v.change) std::snprintf(delta, sizeof delta, "%+10.5f", *v.change / k);
    const char* verdict = v.passed ? "PASS" : "FAIL";
    if (truth) {
      const double z = (est[i] - tru[i]) / sig[i];
      sum_z2 += z * z;
      within3 += std::abs(z) <= 3.0;
      std::printf("%-24s %12.5f %10.5f %12.5f %10.5f %7.2f  %-6s %10s  %s\n", calib_param_names()[i],
                  est[i] / k, sig[i] / k, tru[i] / k, (est[i] - tru[i]) / k, z, u.unit, delta, verdict);
    } else {
      std::printf("%-24s %12.5f %10.5f  %-6s %10s  %s\n", calib_param_names()[i], est[i] / k, sig[i] / k,
                  u.unit, delta, verdict);
    }
  }
  if (truth)
    std::printf("summary: %d of %d parameters within 3 sigma of the truth, RMS(error/sigma) = %.2f\n",
                within3, kNumCalibParams, std::sqrt(sum_z2 / kNumCalibParams));
}

void print_acceptance(const AcceptanceResult& a, const std::string& limits_name) {
  if (a.passed) {
    std::printf("acceptance: ACCEPTED against %s\n", limits_name.c_str());
    return;
  }
  std::printf("acceptance: REJECTED against %s, %d parameter(s) failed:\n", limits_name.c_str(),
              a.failed_count());
  for (int i = 0; i < kNumCalibParams; ++i)
    if (!a.parameters[i].passed)
      std::printf("  %-24s FAIL: %s\n", calib_param_names()[i], a.parameters[i].reason.c_str());
}

// The progress line on stderr (--progress; on by default on a terminal): phase,
// percent and ETA, at most four updates a second. On a terminal the line is
// rewritten in place; otherwise each update is a line of its own.
class ProgressLine : public CalibrationObserver {
 public:
  explicit ProgressLine(bool terminal) : terminal_(terminal) {}
  ~ProgressLine() override {
    if (terminal_ && printed_) std::fputc('\n', stderr);
  }
  void on_progress(const CalibrationProgress& p) override {
    using namespace std::chrono;
    const auto now = steady_clock::now();
    const bool last = p.fraction >= 1.0;
    if (printed_ && !last && now - last_ < milliseconds(250)) return;
    last_ = now;
    printed_ = true;
    const double elapsed_s = duration<double>(now - start_).count();
    const char* phase = p.phase == Phase::Alignment ? "alignment"
                        : p.phase == Phase::Reverse ? "reverse pass"
                                                    : "forward pass";
    const char* cr = terminal_ ? "\r" : "";
    const char* end = terminal_ ? "\x1b[K" : "\n";  // on a terminal: clear the rest of the line
    if (last) {
      const long s = std::lround(elapsed_s);
      std::fprintf(stderr, "%scalibrating: done, 100%%, in %ld:%02ld%s", cr, s / 60, s % 60, end);
    } else {
      char eta[32] = "ETA --:--";
      if (p.fraction > 0.01) {
        const long s = std::lround(elapsed_s * (1.0 - p.fraction) / p.fraction);
        std::snprintf(eta, sizeof eta, "ETA %ld:%02ld", s / 60, s % 60);
      }
      std::fprintf(stderr, "%scalibrating: %s, round %d/%d, %3.0f%%, %s, data t = %.0f s%s", cr, phase,
                   p.round, p.rounds, 100.0 * p.fraction, eta, p.data_time_s, end);
    }
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
};

std::string read_text(const std::string& filename) {
  std::ifstream in(filename, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const std::string& text, const std::string& filename) {
  std::ofstream out(filename, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text) || !out.flush()) throw Failure{kBadInput, filename + ": cannot write"};
}

void write_history(const CalibrationResult& r, const std::string& filename) {
  std::ofstream out(filename, std::ios::trunc);
  if (!out) throw Failure{kBadInput, filename + ": cannot write"};
  out << "# rinscal-history 1: estimates and 1-sigma in the units of each column name\nt_s,pass,direction";
  for (int i = 0; i < kNumCalibParams; ++i)
    out << ',' << calib_param_names()[i] << '_' << calib_param_units()[i].unit;
  for (int i = 0; i < kNumCalibParams; ++i)
    out << ",sigma." << calib_param_names()[i] << '_' << calib_param_units()[i].unit;
  out << '\n';
  char buf[64];
  for (const HistoryPoint& h : r.history) {
    out << h.t_s << ',' << h.pass << ',' << (h.direction == TimeDirection::Forward ? "forward" : "reverse");
    for (int part = 0; part < 2; ++part)
      for (int i = 0; i < kNumCalibParams; ++i) {
        const double v =
            (part == 0 ? h.estimate : h.sigma)[idx::CALIB + i] / calib_param_units()[i].si_per_unit;
        std::snprintf(buf, sizeof buf, ",%.9g", v);
        out << buf;
      }
    out << '\n';
  }
  if (!out.flush()) throw Failure{kBadInput, filename + ": write failed"};
}

void list_sessions(const QString& dbPath, const QString& unit) {
  db::Archive archive;
  const QString err = archive.open(dbPath);
  if (!err.isEmpty()) throw Failure{kBadInput, str(err)};
  db::SessionFilter filter;
  filter.unitSerial = unit;
  const QList<db::SessionRecord> list = archive.listSessions(filter);
  std::printf("%zu session(s) in %s\n", static_cast<std::size_t>(list.size()), qPrintable(dbPath));
  std::printf("%6s  %-16s %-20s %-16s %-10s %-9s %s\n", "id", "unit", "started (UTC)", "operator", "source",
              "state", "log");
  for (const db::SessionRecord& r : list)
    std::printf(
        "%6lld  %-16s %-20s %-16s %-10s %-9s %s\n", static_cast<long long>(r.id), qPrintable(r.unitSerial),
        qPrintable(r.startedUtc.toString(Qt::ISODate)), qPrintable(r.operatorName),
        qPrintable(db::toString(r.source)), qPrintable(db::toString(r.state)),
        qPrintable(r.endReason.isEmpty() ? r.logPath : r.logPath + QStringLiteral(" (") + r.endReason + ')'));
}

bool is_csv(const std::string& filename) {
  return QFileInfo(QString::fromStdString(filename)).suffix().toLower() == "csv";
}

}  // namespace

bool needsWidgets(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    if (a == QLatin1String("--report") || a.startsWith(QLatin1String("--report="))) return true;
  }
  return false;
}

bool isHeadless(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    for (const char* flag : {"--batch", "--help", "-h", "--help-all", "--version", "-v"})
      if (a == QLatin1String(flag)) return true;
  }
  return false;
}

int runHeadless(QCoreApplication& app) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral(
          "RINScal: self-calibration of the IMU inside a dual-axis RINS.\n"
          "Without --batch it opens the workstation window.\n\n"
          "Calibration:  rinscal --batch (--log FILE | --simulate [--scenario FILE]) [--path FILE]\n"
          "                [--scheme NAME] [--rounds N] [--unit SERIAL] [--operator NAME]\n"
          "                [--limits FILE] [--truth FILE] [--db FILE] [--json FILE]\n"
          "                [--acceptance FILE] [--report FILE.pdf] [--compensation FILE]\n"
          "                [--history FILE.csv] [--progress] [--quiet]\n"
          "Other jobs:   --show-path, --list-sessions, --export-csv FILE, --version\n\n") +
      QString::fromLatin1(kExitCodes));
  const QCommandLineOption help = parser.addHelpOption();
  auto option = [&](const QString& name, const QString& text, const QString& value = QString()) {
    QCommandLineOption o(name, text, value);
    parser.addOption(o);
    return o;
  };
  const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                   QStringLiteral("Print the version, git revision and library versions."));
  parser.addOption(version);
  const auto batch =
      option(QStringLiteral("batch"), QStringLiteral("Run headless: no window, no display needed."));
  const auto simulate =
      option(QStringLiteral("simulate"),
             QStringLiteral("Input: a simulated session (the embedded default scenario, or --scenario)."));
  const auto scenario =
      option(QStringLiteral("scenario"), QStringLiteral("Simulation scenario (rinscal-scenario/1 JSON)."),
             QStringLiteral("FILE"));
  const auto log =
      option(QStringLiteral("log"), QStringLiteral("Input: a recorded log (native .rlog or IMU CSV)."),
             QStringLiteral("FILE"));
  const auto path =
      option(QStringLiteral("path"), QStringLiteral("Rotation path (rinscal-path/1 JSON); default Table 2."),
             QStringLiteral("FILE"));
  const auto showPath =
      option(QStringLiteral("show-path"),
             QStringLiteral("Print the rotation path with the attitude after each step, then exit."));
  const auto rate = option(QStringLiteral("rate"), QStringLiteral("Simulation: IMU rate (Hz, at least 50)."),
                           QStringLiteral("HZ"));
  const auto seed =
      option(QStringLiteral("seed"), QStringLiteral("Simulation: base seed of the noise sources."),
             QStringLiteral("N"));
  const auto duration = option(QStringLiteral("duration"), QStringLiteral("Simulation: session length (s)."),
                               QStringLiteral("S"));
  const auto saveLog =
      option(QStringLiteral("save-log"),
             QStringLiteral("Write the input samples: .csv as IMU CSV, any other name as native log."),
             QStringLiteral("FILE"));
  const auto saveTruth = option(QStringLiteral("save-truth"),
                                QStringLiteral("Simulation: write the true parameters (rinscal-params/1)."),
                                QStringLiteral("FILE"));
  const auto scheme =
      option(QStringLiteral("scheme"), QStringLiteral("backtracking (default) or traditional."),
             QStringLiteral("NAME"));
  const auto rounds = option(QStringLiteral("rounds"), QStringLiteral("Backtracking rounds (default 1)."),
                             QStringLiteral("N"));
  const auto json =
      option(QStringLiteral("json"), QStringLiteral("Write the result as rinscal-params/1 with sigma."),
             QStringLiteral("FILE"));
  const auto history =
      option(QStringLiteral("history"), QStringLiteral("Write the convergence history as CSV."),
             QStringLiteral("FILE"));
  const auto truth = option(QStringLiteral("truth"),
                            QStringLiteral("Score the result against this truth (rinscal-params/1)."),
                            QStringLiteral("FILE"));
  const auto compensation =
      option(QStringLiteral("compensation"),
             QStringLiteral("Write the compensation for the navigation computer (rinscal-compensation 1)."),
             QStringLiteral("FILE"));
  const auto report = option(QStringLiteral("report"),
                             QStringLiteral("Write the acceptance report as PDF (A4; no display needed)."),
                             QStringLiteral("FILE.pdf"));
  const auto limits =
      option(QStringLiteral("limits"),
             QStringLiteral("Acceptance limits (rinscal-limits/1 JSON); default: the shipped defaults."),
             QStringLiteral("FILE"));
  const auto acceptanceFile =
      option(QStringLiteral("acceptance"),
             QStringLiteral("Write the verdict, change and limit of every parameter (rinscal-acceptance/1)."),
             QStringLiteral("FILE"));
  const auto notes =
      option(QStringLiteral("notes"), QStringLiteral("Free text for the archive and the report."),
             QStringLiteral("TEXT"));
  const auto progress =
      option(QStringLiteral("progress"),
             QStringLiteral("Show a progress line (phase, percent, ETA) on stderr; default on a terminal."));
  const auto quiet = option(QStringLiteral("quiet"), QStringLiteral("Print only errors."));
  const auto dbFile =
      option(QStringLiteral("db"),
             QStringLiteral("Archive the run in this SQLite file (default for --list-sessions: %1).")
                 .arg(db::Archive::defaultPath()),
             QStringLiteral("FILE"));
  const auto unit =
      option(QStringLiteral("unit"), QStringLiteral("Unit serial (default: from the log or scenario)."),
             QStringLiteral("SERIAL"));
  const auto operatorName =
      option(QStringLiteral("operator"), QStringLiteral("Operator name (default: login name)."),
             QStringLiteral("NAME"));
  const auto listSessions =
      option(QStringLiteral("list-sessions"),
             QStringLiteral("Print the archived sessions (of --unit, if given), then exit."));
  // --- device session (app/device_job.h): options ---
  const auto device =
      option(QStringLiteral("device"),
             QStringLiteral("Input: a live RINS, tcp://HOST:PORT or serial:///dev/X?baud=N&parity=none;"
                            " runs a whole session (--path, --unit, --db, --json, --save-log)."),
             QStringLiteral("URL"));
  const auto tc = option(QStringLiteral("tc"),
                         QStringLiteral("Device: start the reverse pass when the data reach this time (s);"
                                        " default the end of the path."),
                         QStringLiteral("S"));
  // --- device session: end of options ---
  const auto exportCsv =
      option(QStringLiteral("export-csv"), QStringLiteral("Convert the --log file to IMU CSV, then exit."),
             QStringLiteral("FILE"));

  if (!parser.parse(app.arguments())) {
    std::fprintf(stderr, "rinscal: %s\n", qPrintable(parser.errorText()));
    return kBadInput;
  }
  if (parser.isSet(help)) {
    std::fputs(qPrintable(parser.helpText()), stdout);
    return kAccepted;
  }
  if (parser.isSet(version)) {
    std::printf("rinscal %s\nrevision %s\n%s\n", kVersion, kGitRevision, qPrintable(ui::libraryVersions()));
    return kAccepted;
  }
  if (!parser.isSet(batch)) {
    std::fputs("rinscal: headless jobs need --batch; see rinscal --help\n", stderr);
    return kBadInput;
  }

  try {
    auto number = [&](const QCommandLineOption& o, double lo) {
      bool ok = false;
      const double v = parser.value(o).toDouble(&ok);
      if (!ok || !std::isfinite(v) || v < lo)
        throw Failure{kBadInput, "--" + str(o.names().constLast()) + ": expected a number >= " +
                                     std::to_string(lo) + ", got \"" + str(parser.value(o)) + "\""};
      return v;
    };
    std::optional<RotationPath> userPath;
    if (parser.isSet(path)) userPath = load_path(str(parser.value(path)));
    if (parser.isSet(showPath)) {
      print_path(userPath ? *userPath : table2_path());
      return kAccepted;
    }
    if (parser.isSet(listSessions)) {
      list_sessions(parser.isSet(dbFile) ? parser.value(dbFile) : db::Archive::defaultPath(),
                    parser.value(unit));
      return kAccepted;
    }
    // --- device session (app/device_job.h) ---
    if (parser.isSet(device)) {
      if (parser.isSet(simulate) || parser.isSet(log))
        throw Failure{kBadInput, "give exactly one input: --simulate, --log FILE or --device URL"};
      DeviceJob job;
      job.url = parser.value(device);
      job.pathFile = parser.value(path);
      job.unitSerial = parser.value(unit);
      job.dbFile = parser.value(dbFile);
      job.operatorName = parser.isSet(operatorName) ? parser.value(operatorName) : ui::loginName();
      job.jsonFile = parser.value(json);
      job.logFile = parser.value(saveLog);
      job.truthFile = parser.value(truth);
      job.historyFile = parser.value(history);
      job.verbose = !parser.isSet(quiet);
      if (parser.isSet(rounds)) job.calibration.rounds = static_cast<int>(number(rounds, 1.0));
      if (parser.isSet(tc)) job.tcS = number(tc, 0.0);
      // The table shows the verdicts against the limits; the exit code of a
      // device session is the session's (docs: README, device sessions).
      const AcceptanceLimits deviceLimits =
          parser.isSet(limits) ? load_limits(str(parser.value(limits))) : default_limits();
      const auto table = [&](const CalibrationResult& r, const std::optional<ImuErrors>& t) {
        print_table(r, t, evaluate_acceptance(deviceLimits, {r.estimate, r.sigma}, std::nullopt));
      };
      return runDeviceJob(job, table, write_history);
    }
    // --- device session: end ---
    if (parser.isSet(simulate) == parser.isSet(log))
      throw Failure{kBadInput, "give exactly one input: --simulate or --log FILE"};
    if (parser.isSet(exportCsv)) {
      if (!parser.isSet(log)) throw Failure{kBadInput, "--export-csv converts a --log FILE"};
      write_imu_csv(read_log(str(parser.value(log))), str(parser.value(exportCsv)));
      return kAccepted;
    }

    const bool verbose = !parser.isSet(quiet);
    ImuLog input;
    std::optional<ImuErrors> truthValues;
    CalibrationSettings settings;
    RotationPath sessionPath = userPath ? *userPath : table2_path();
    if (parser.isSet(simulate)) {
      Scenario sc = parser.isSet(scenario) ? load_scenario(str(parser.value(scenario))) : default_scenario();
      if (userPath) sc.path = *userPath;
      sessionPath = sc.path;
      if (parser.isSet(rate)) sc.rate_hz = number(rate, 50.0);
      if (parser.isSet(duration)) sc.duration_s = number(duration, 1.0);
      if (parser.isSet(seed)) sc.seeds = seeds_from_base(static_cast<std::uint64_t>(number(seed, 0.0)));
      for (const PathProblem& p : validate(sc.path, default_gimbal_limits(), sc.duration_s))
        throw Failure{kBadInput, "rotation path: " + p.message};
      input = simulate_log(sc);
      truthValues = sc.truth;
      match_sensor_noise(settings.filter, sc.sensors);
      if (parser.isSet(saveTruth)) save_params({sc.truth, std::nullopt}, str(parser.value(saveTruth)));
      if (verbose)
        std::printf("simulated %zu samples at %.0f Hz (%.0f s), unit %s\n", input.samples.size(), sc.rate_hz,
                    sc.duration_s, sc.unit_serial.c_str());
    } else {
      input = read_log(str(parser.value(log)));
      for (const std::string& w : input.warnings) std::fprintf(stderr, "rinscal: warning: %s\n", w.c_str());
      if (verbose)
        std::printf("read %zu samples at %.0f Hz from %s\n", input.samples.size(), input.header.rate_hz,
                    qPrintable(parser.value(log)));
    }
    if (parser.isSet(saveLog)) {
      const std::string out = str(parser.value(saveLog));
      if (is_csv(out))
        write_imu_csv(input, out);
      else
        write_native_log(input, out);
    }
    if (parser.isSet(truth)) truthValues = load_params(str(parser.value(truth))).value;
    if (parser.isSet(unit)) input.header.unit_serial = str(parser.value(unit));

    if (parser.isSet(scheme)) {
      const QString name = parser.value(scheme);
      if (name == QLatin1String("backtracking"))
        settings.scheme = Scheme::Backtracking;
      else if (name == QLatin1String("traditional"))
        settings.scheme = Scheme::Traditional;
      else
        throw Failure{kBadInput, "--scheme: expected backtracking or traditional, got \"" + str(name) + "\""};
    }
    if (parser.isSet(rounds)) settings.rounds = static_cast<int>(number(rounds, 1.0));
    const std::string limitsText =
        parser.isSet(limits) ? read_text(str(parser.value(limits))) : default_limits_json();
    const AcceptanceLimits acceptanceLimits =
        parser.isSet(limits) ? load_limits(str(parser.value(limits))) : default_limits();
    const std::string limitsName = !acceptanceLimits.name.empty() ? acceptanceLimits.name
                                   : parser.isSet(limits) ? str(QFileInfo(parser.value(limits)).fileName())
                                                          : std::string("the default limits");
    const QString unitSerial =
        QString::fromStdString(input.header.unit_serial.empty() ? "unknown" : input.header.unit_serial);
    const QString operatorText = parser.isSet(operatorName) ? parser.value(operatorName) : ui::loginName();
    // A report that could not be written fails before the long computation, as a bad --db does.
    if (parser.isSet(report)) {
      const QFileInfo dir(QFileInfo(parser.value(report)).absolutePath());
      if (!dir.isDir() || !dir.isWritable())
        throw Failure{kBadInput, str(parser.value(report)) + ": cannot write (no writable folder " +
                                     str(dir.filePath()) + ")"};
    }
    // The archive is opened before the long computation, so a bad --db fails fast.
    db::Archive archive;
    std::optional<qint64> sessionId, previousSession;
    std::optional<ImuErrors> previous;
    if (parser.isSet(dbFile)) {
      const QString err = archive.open(parser.value(dbFile));
      if (!err.isEmpty()) throw Failure{kBadInput, str(err)};
      archive.setActor(operatorText);
      // The unit's active set before this run: what the change is measured against.
      if (const auto active = archive.activeParameterSet(unitSerial)) {
        previous = active->parameters().value;
        previousSession = active->sessionId;
      }
      db::NewSession ns;
      ns.unitSerial = unitSerial;
      ns.operatorName = operatorText;
      ns.notes = parser.value(notes);
      ns.source = parser.isSet(simulate) ? db::SessionSource::Simulation : db::SessionSource::Log;
      ns.logPath = parser.isSet(log)       ? QFileInfo(parser.value(log)).absoluteFilePath()
                   : parser.isSet(saveLog) ? QFileInfo(parser.value(saveLog)).absoluteFilePath()
                                           : QString();
      ns.rotationPathJson = QString::fromStdString(path_to_json(sessionPath));
      ns.settingsJson = QString::fromStdString(settings_to_json(settings));
      ns.softwareVersion = ui::softwareVersion();
      sessionId = archive.createSession(ns);
      if (!sessionId) throw Failure{kBadInput, str(archive.lastError())};
    }
    const double rateHz = input.header.rate_hz;
    const double durationS =
        input.samples.empty() ? 0.0 : input.samples.back().t_s - input.samples.front().t_s + 1.0 / rateHz;
    const Site site = input.header.site;
    Calibrator calibrator(input.header.site, settings);
    for (const ImuSample& s : input.samples) calibrator.push(s);
    input.samples.clear();
    input.samples.shrink_to_fit();
    const bool terminal = isatty(fileno(stderr)) != 0;
    std::optional<ProgressLine> progressLine;
    if (parser.isSet(progress) || (verbose && terminal)) progressLine.emplace(terminal);
    const CalibrationResult result = calibrator.run(progressLine ? &*progressLine : nullptr);
    progressLine.reset();
    for (const std::string& w : result.warnings) std::fprintf(stderr, "rinscal: warning: %s\n", w.c_str());
    if (!result.ok) {
      const std::string why = "calibration failed: " + result.error;
      if (sessionId) archive.finishSession(*sessionId, db::SessionState::Failed, QString::fromStdString(why));
      throw Failure{kInternalError, why};
    }
    const ParameterSet estimate{result.estimate, result.sigma};
    const AcceptanceResult acceptance = evaluate_acceptance(acceptanceLimits, estimate, previous);
    const std::string acceptanceJson = acceptance_to_json(acceptance, limitsName);
    if (verbose) {
      std::printf("%s calibration, %zu passes:",
                  settings.scheme == Scheme::Backtracking ? "backtracking" : "traditional",
                  result.passes.size());
      for (const PassSummary& p : result.passes)
        std::printf(" %s NIS %.2f;", p.direction == TimeDirection::Forward ? "forward" : "reverse",
                    p.mean_nis);
      std::printf("\n");
      if (previous)
        std::printf("compared with the active parameter set of unit %s (session %lld)\n",
                    qPrintable(unitSerial), static_cast<long long>(previousSession.value_or(0)));
      print_table(result, truthValues, acceptance);
      print_acceptance(acceptance, limitsName);
    }
    if (parser.isSet(json)) save_params(estimate, str(parser.value(json)));
    if (parser.isSet(acceptanceFile)) write_text(acceptanceJson, str(parser.value(acceptanceFile)));
    if (parser.isSet(compensation)) save_compensation(result.estimate, str(parser.value(compensation)));
    if (parser.isSet(history)) write_history(result, str(parser.value(history)));
    if (sessionId) {
      // An accepted estimate becomes the unit's active set; a rejected one is kept, inactive.
      ui::ArchivedRun run;
      run.estimate = estimate;
      run.activate = acceptance.passed;
      if (parser.isSet(simulate)) run.truth = truthValues;
      run.history = &result.history;
      run.limitsJson = QString::fromStdString(limitsText);
      run.acceptanceJson = QString::fromStdString(acceptanceJson);
      run.passed = acceptance.passed;
      run.state = db::SessionState::Complete;
      if (!ui::archiveRun(archive, *sessionId, run))
        throw Failure{kInternalError, "archive: " + str(archive.lastError())};
      if (verbose)
        std::printf("archived as session %lld in %s%s\n", static_cast<long long>(*sessionId),
                    qPrintable(archive.path()),
                    acceptance.passed ? ", now the active parameter set of the unit" : "");
    }
    if (parser.isSet(report)) {
      if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
        throw Failure{kInternalError, "--report needs the widget application (start rinscal with --report)"};
      ui::ReportData rd;
      rd.unitSerial = unitSerial;
      rd.operatorName = operatorText;
      rd.notes = parser.value(notes);
      rd.softwareVersion = QStringLiteral("rinscal ") + ui::softwareVersion();
      rd.createdUtc = QDateTime::currentDateTimeUtc();
      rd.site = site;
      if (parser.isSet(log)) {
        rd.logName = QFileInfo(parser.value(log)).fileName();
        rd.logSha256 = ui::sha256Of(parser.value(log));
      } else {
        rd.logName = parser.isSet(saveLog)
                         ? QFileInfo(parser.value(saveLog)).fileName() + QStringLiteral(" (simulated)")
                         : QStringLiteral("simulated session, not recorded");
        if (parser.isSet(saveLog)) rd.logSha256 = ui::sha256Of(parser.value(saveLog));
      }
      rd.durationS = durationS;
      rd.rateHz = rateHz;
      rd.path = sessionPath;
      rd.scheme = ui::schemeDescription(settings);
      rd.result = &result;
      rd.acceptance = acceptance;
      rd.limitsName = QString::fromStdString(limitsName);
      rd.previousSession = previousSession;
      rd.sessionId = sessionId;
      const QString err = ui::writeReportPdf(rd, parser.value(report));
      if (!err.isEmpty()) throw Failure{kBadInput, str(err)};
      if (verbose) std::printf("report written to %s\n", qPrintable(parser.value(report)));
    }
    return acceptance.passed ? kAccepted : kRejected;
  } catch (const Failure& f) {
    std::fprintf(stderr, "rinscal: %s\n", f.message.c_str());
    return f.code;
  } catch (const std::exception& e) {  // file and format errors name their file, line or field
    std::fprintf(stderr, "rinscal: %s\n", e.what());
    return kBadInput;
  }
}

}  // namespace rinscal::app
