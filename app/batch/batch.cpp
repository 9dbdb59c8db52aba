#include "batch.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "jobs.h"
#include "output.h"
#include "rinscal/db/archive.h"
#include "rinscal/report/language.h"
#include "rinscal/version.h"

namespace rinscal::app {
namespace {

const char* const kExitCodes =
    "Exit codes:\n"
    "  0  accepted (or the requested job completed)\n"
    "  1  calibration completed but acceptance failed\n"
    "  2  bad usage or bad input (the message names the file, line or field)\n"
    "  3  internal error (filter divergence and the like)\n";

// The whole batch interface, one row an option: name, help, value name
// (empty for a flag). Jobs read them by name (options.h).
std::vector<QCommandLineOption> optionTable() {
  struct Row {
    const char* name;
    QString help;
    const char* value;
  };
  const std::vector<Row> rows = {
      {"batch", QStringLiteral("Run headless: no window, no display needed."), nullptr},
      // Inputs
      {"simulate",
       QStringLiteral("Input: a simulated session (the embedded default scenario, or --scenario)."), nullptr},
      {"scenario", QStringLiteral("Simulation scenario (rinscal-scenario/1 JSON)."), "FILE"},
      {"log",
       QStringLiteral("Input: a recorded log (native .rlog or IMU CSV; another layout or NovAtel IMR with"
                      " --import-profile)."),
       "FILE"},
      {"import-profile",
       QStringLiteral("Read --log through this import profile (rinscal-import/1 JSON): a unit's own text"
                      " columns and units, or the site of a NovAtel IMR log."),
       "FILE"},
      {"gimbal-log",
       QStringLiteral("The gimbal angles of --log from this separate log (layout: the profile's gimbal_log),"
                      " interpolated to the IMU time stamps; it must cover the IMU log on the same clock."),
       "FILE"},
      {"device",
       QStringLiteral("Input: a live RINS, tcp://HOST:PORT or serial:///dev/X?baud=N&parity=none;"
                      " runs a whole session (--path, --unit, --db, --limits, --json, --acceptance, --report,"
                      " --save-log; without it the recording goes to the archive's recordings folder)."),
       "URL"},
      {"path", QStringLiteral("Rotation path (rinscal-path/1 JSON); default Table 2."), "FILE"},
      // Simulation
      {"rate", QStringLiteral("Simulation: IMU rate (Hz, at least 50)."), "HZ"},
      {"seed", QStringLiteral("Simulation: base seed of the noise sources; --design-path: of the search."),
       "N"},
      {"duration", QStringLiteral("Simulation, --design-path: session length (s)."), "S"},
      {"save-log",
       QStringLiteral("Write the input samples: .csv as IMU CSV, .imr as NovAtel IMR (no angles: see"
                      " --save-gimbal-log), any other name as native log."),
       "FILE"},
      {"save-gimbal-log",
       QStringLiteral("Write the input's gimbal angles as a gimbal log (t_s,outer_deg,inner_deg)."), "FILE"},
      {"save-truth", QStringLiteral("Simulation: write the true parameters (rinscal-params/1)."), "FILE"},
      // Calibration
      {"scheme", QStringLiteral("backtracking (default) or traditional."), "NAME"},
      {"rounds", QStringLiteral("Backtracking rounds (default 3)."), "N"},
      {"settings",
       QStringLiteral("Calibration settings (rinscal-settings/1 JSON): sensor noise, a-priori sigmas,"
                      " measurement noise and rates."),
       "FILE"},
      {"noise",
       QStringLiteral("The filter's white noise: auto (default: --settings, else what the unit declares, else"
                      " identified from the data, else the defaults), settings, or defaults."),
       "auto|settings|defaults"},
      {"tc",
       QStringLiteral("Device: start the reverse pass when the data reach this time (s);"
                      " default the end of the path."),
       "S"},
      // Outputs
      {"json",
       QStringLiteral("Write the result as rinscal-params/1 with sigma; --unit-history: the control charts"
                      " (rinscal-unit-history/1)."),
       "FILE"},
      {"history", QStringLiteral("Write the convergence history as CSV."), "FILE"},
      {"truth", QStringLiteral("Score the result against this truth (rinscal-params/1)."), "FILE"},
      {"compensation",
       QStringLiteral("Write the compensation for the navigation computer (rinscal-compensation 1)."),
       "FILE"},
      {"report", QStringLiteral("Write the acceptance report as PDF (A4; no display needed)."), "FILE.pdf"},
      {"limits", QStringLiteral("Acceptance limits (rinscal-limits/1 JSON); default: the shipped defaults."),
       "FILE"},
      {"acceptance",
       QStringLiteral("Write the verdict, change and limit of every parameter (rinscal-acceptance/1)."),
       "FILE"},
      {"notes", QStringLiteral("Free text for the archive and the report."), "TEXT"},
      {"language",
       QStringLiteral("Language of the --report PDF: %1 (default en). Messages and --help stay English.")
           .arg(report::languages().join(QStringLiteral(", "))),
       "LANG"},
      {"progress",
       QStringLiteral("Show a progress line (phase, percent, ETA) on stderr; default on a terminal."),
       nullptr},
      {"quiet", QStringLiteral("Print only errors."), nullptr},
      // Archive
      {"db",
       QStringLiteral(
           "Archive the run in this SQLite file, or the shared archive"
           " postgresql://USER@HOST:PORT/DBNAME[?host=/socket/dir&sslmode=MODE] (the password from"
           " PGPASSWORD or ~/.pgpass, never the URL); default for --list-sessions, --unit-history, "
           "--fleet and --thermal-fit: %1.")
           .arg(db::Archive::defaultPath()),
       "FILE|URL"},
      {"station", QStringLiteral("The station the archive records new sessions by (default: the host name)."),
       "NAME"},
      {"station-file",
       QStringLiteral("The station's stand and its calibration certificate (rinscal-station/1 JSON): archived"
                      " with the session; a certificate not valid on the session's date is flagged, and"
                      " rejects when the limits say reject_overdue_certificate."),
       "FILE"},
      {"unit", QStringLiteral("Unit serial (default: from the log or scenario)."), "SERIAL"},
      {"operator", QStringLiteral("Operator name (default: login name)."), "NAME"},
      // Other jobs
      {"show-path", QStringLiteral("Print the rotation path with the attitude after each step, then exit."),
       nullptr},
      {"design-path",
       QStringLiteral(
           "Design a rotation path that meets the 1-sigma of --limits (default limits) at the noise of"
           " --settings, else of --log (identified from its static dwells), else the defaults: for"
           " --duration S, or as short as possible (--shortest,"
           " the default); --seed N; writes --save-path, prints its predicted sigma beside Table"
           " 2's, then exits (1 when the best path found misses a limit)."),
       nullptr},
      {"shortest", QStringLiteral("--design-path: the shortest session that meets the limits (default)."),
       nullptr},
      {"save-path", QStringLiteral("--design-path: write the designed path (rinscal-path/1 JSON)."),
       "OUT.json"},
      {"design-campaign",
       QStringLiteral("Plan a temperature campaign in a chamber: the plateaus --from C to --to C by --step C"
                      " (and back down with --up-and-down), the soak at each, the path (--path FILE, else as"
                      " --design-path designs it) and the chamber time; prints it, writes --save-campaign"
                      " (rinscal-campaign/1), then exits (1 when a designed path misses a limit)."),
       nullptr},
      {"from",
       QStringLiteral("--design-campaign: the first plateau (degC); --table-step: the table's first row."),
       "C"},
      {"to",
       QStringLiteral(
           "--design-campaign: the last plateau (degC; at least --from); --table-step: the last row."),
       "C"},
      {"step", QStringLiteral("--design-campaign: between plateaus (degC, positive)."), "C"},
      {"up-and-down",
       QStringLiteral("--design-campaign: after --to come back down through the same plateaus, so that"
                      " each is calibrated heating and cooling (the hysteresis)."),
       nullptr},
      {"soak-s",
       QStringLiteral("--design-campaign: the soak at every plateau (s); default: until the unit is within"
                      " 0.1 degC of the air, by its --time-constant-s."),
       "S"},
      {"time-constant-s",
       QStringLiteral(
           "--design-campaign: the unit's thermal time constant in the chamber (s, default 1200)."),
       "S"},
      {"chamber-rate-c-per-min",
       QStringLiteral("--design-campaign: the chamber's ramp rate (degC/min, default 1)."), "R"},
      {"save-campaign", QStringLiteral("--design-campaign: write the plan (rinscal-campaign/1 JSON)."),
       "OUT.json"},
      {"list-sessions", QStringLiteral("Print the archived sessions (of --unit, if given), then exit."),
       nullptr},
      {"db-push",
       QStringLiteral(
           "Copy the finished sessions of this station archive into the --db archive, each once"
           " (by its uid; running it again copies nothing, and finishes a push cut off), then exit."),
       "FILE|URL"},
      {"unit-history",
       QStringLiteral("Print every parameter of this unit over its archived sessions, its repeatability"
                      " and its control charts' violations (--db; --csv writes the table, --json the"
                      " charts, --report the PDF), then exit."),
       "SERIAL"},
      {"fleet",
       QStringLiteral("Print each parameter over the units of --db, each unit by its latest accepted session:"
                      " the median, the robust sd and the units that stand out (beyond 3.5 robust sd);"
                      " --model M for one model's units, --json writes rinscal-fleet/1; then exit."),
       nullptr},
      {"model", QStringLiteral("--fleet: only the units of this model (as the archive's units record it)."),
       "M"},
      {"thermal-fit",
       QStringLiteral("Fit the --unit's thermal model over its accepted sessions in --db (each parameter a"
                      " polynomial in temperature, weighted by each session's sigma), print it, write"
                      " --save-thermal and the thermal report (--report), then exit."),
       nullptr},
      {"order",
       QStringLiteral("--thermal-fit: the polynomial's order, auto (default: 2 only where significant),"
                      " 1 or 2."),
       "auto|1|2"},
      {"reference-c", QStringLiteral("--thermal-fit: the reference temperature T_ref (degC, default 20)."),
       "C"},
      {"save-thermal", QStringLiteral("--thermal-fit: write the model (rinscal-thermal/1 JSON)."),
       "OUT.json"},
      {"export-csv", QStringLiteral("Convert the --log file to IMU CSV, then exit."), "FILE"},
      {"allan",
       QStringLiteral("Identify the --log file's noise from its static dwells (Allan deviation); with --json"
                      " (rinscal-noise/1) and --csv (the curves)."),
       nullptr},
      {"csv",
       QStringLiteral("--allan: write the Allan deviation curves as CSV; --verify: the error series (1 s);"
                      " --unit-history: each session's parameters."),
       "FILE"},
      {"verify",
       QStringLiteral(
           "Verify a parameter set by free inertial navigation of --log (or --simulate: default the"
           " 4-hour verification scenario), with the parameters and uncompensated; the drift limit"
           " of --limits decides (--json rinscal-verify/1, --csv, --report)."),
       nullptr},
      {"params", QStringLiteral("--verify: the parameter set to navigate with (rinscal-params/1)."), "FILE"},
      {"thermal",
       QStringLiteral("A thermal model (rinscal-thermal/1): --verify navigates with its parameters at each"
                      " sample's temperature; alone, --at-temperature C states them, --compensation OUT"
                      " writes the model for the navigation computer (rinscal-compensation 2)."),
       "FILE"},
      {"at-temperature",
       QStringLiteral("--thermal: the parameters and their sigma at this temperature (degC), printed;"
                      " --json writes them (rinscal-params/1), --compensation their compensation."),
       "C"},
      {"table-step",
       QStringLiteral("--thermal --compensation: a table a step apart (degC) over the model's range (or"
                      " --from C --to C) instead of the coefficients."),
       "C"},
      {"session",
       QStringLiteral("--verify: navigate with the estimate of this archived session (--db); the verification"
                      " is archived with it. --audit: the session to trace."),
       "N"},
      {"audit",
       QStringLiteral("Print the traceability chain of --session N in --db: unit, operator, station, stand,"
                      " certificate (valid on the session's date?), software, log (does the file still"
                      " match?), limits and settings SHA-256, parameter sets and verdict, then exit."),
       nullptr},
  };
  std::vector<QCommandLineOption> options;
  for (const Row& r : rows)
    options.emplace_back(QString::fromLatin1(r.name), r.help,
                         r.value ? QString::fromLatin1(r.value) : QString());
  return options;
}

// The jobs other than the calibration, each started by its option.
struct Job {
  const char* option;
  int (*run)(const Options&);
};
const Job kJobs[] = {
    {"show-path", runShowPath},
    {"list-sessions", runListSessions},
    {"audit", runAudit},
    {"device", runDeviceJob},
    {"export-csv", runExportCsv},
    {"allan", runAllan},
    {"verify", runVerify},
    {"thermal", runThermal},
    {"db-push", runDbPush},
    {"unit-history", runUnitHistory},
    {"fleet", runFleet},
    {"design-path", runDesignPath},
    {"design-campaign", runDesignCampaign},
    {"thermal-fit", runThermalFit},
};

}  // namespace

double Options::number(const char* name, double lo) const {
  bool ok = false;
  const double v = value(name).toDouble(&ok);
  if (!ok || !std::isfinite(v) || v < lo)
    throw Failure{kBadInput, std::string("--") + name + ": expected a number >= " + std::to_string(lo) +
                                 ", got \"" + text(name) + "\""};
  return v;
}

double Options::number(const char* name) const {
  bool ok = false;
  const double v = value(name).toDouble(&ok);
  if (!ok || !std::isfinite(v))
    throw Failure{kBadInput, std::string("--") + name + ": expected a number, got \"" + text(name) + "\""};
  return v;
}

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

int runHeadless(QCoreApplication& app, const QString& libraryVersions) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral(
          "RINScal: self-calibration of the IMU inside a dual-axis RINS.\n"
          "Without --batch it opens the workstation window.\n\n"
          "Calibration:  rinscal --batch (--log FILE | --simulate [--scenario FILE]) [--path FILE]\n"
          "                [--import-profile PROFILE.json [--gimbal-log FILE]]\n"
          "                [--scheme NAME] [--rounds N] [--unit SERIAL] [--operator NAME]\n"
          "                [--limits FILE] [--truth FILE] [--db FILE] [--station-file FILE] [--json FILE]\n"
          "                [--acceptance FILE] [--report FILE.pdf] [--compensation FILE]\n"
          "                [--history FILE.csv] [--language LANG] [--progress] [--quiet]\n"
          "Device:       rinscal --batch --device URL [--path FILE] [--tc S] [--save-log FILE]\n"
          "                [--db FILE] [--limits FILE] [--json FILE] [--acceptance FILE] [--report "
          "FILE.pdf]\n"
          "Noise:        rinscal --batch --allan --log FILE [--json OUT.json] [--csv OUT.csv]\n"
          "Verification: rinscal --batch --verify (--log FILE | --simulate [--scenario FILE])\n"
          "                (--params P.json | --thermal T.json | --db ARCHIVE --session N) [--limits FILE]\n"
          "                [--json OUT.json] [--csv OUT.csv] [--report OUT.pdf]\n"
          "Import:       every --log job reads other layouts with --import-profile PROFILE.json\n"
          "                [--gimbal-log FILE]; e.g. --log unit.txt --import-profile lab.json --export-csv "
          "OUT.csv\n"
          "Archive:      rinscal --batch --db-push STATION.sqlite --db postgresql://USER@HOST:PORT/DBNAME\n"
          "              rinscal --batch --unit-history SERIAL [--db FILE|URL] [--csv OUT.csv] [--json "
          "OUT.json]\n"
          "                [--report OUT.pdf]\n"
          "              rinscal --batch --fleet [--db FILE|URL] [--model M] [--json OUT.json]\n"
          "Audit:        rinscal --batch --audit --db FILE|URL --session N\n"
          "Thermal fit:  rinscal --batch --thermal-fit --unit SERIAL [--db FILE|URL] [--order auto|1|2]\n"
          "                [--reference-c C] [--save-thermal OUT.json] [--report OUT.pdf]\n"
          "Path design:  rinscal --batch --design-path [--duration S | --shortest] [--limits FILE]\n"
          "                [--settings FILE] [--log FILE] [--seed N] --save-path OUT.json\n"
          "Thermal:      rinscal --batch --thermal T.json --at-temperature C [--json P.json] [--compensation "
          "OUT]\n"
          "              rinscal --batch --thermal T.json --compensation OUT [--table-step C [--from C --to "
          "C]]\n"
          "Campaign:     rinscal --batch --design-campaign --from C --to C --step C [--up-and-down]\n"
          "                [--soak-s S] [--time-constant-s S] [--chamber-rate-c-per-min R]\n"
          "                [--path FILE] [--save-campaign OUT.json]\n"
          "Other jobs:   --show-path, --list-sessions, --export-csv FILE, --version\n\n") +
      QString::fromLatin1(kExitCodes));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version({QStringLiteral("v"), QStringLiteral("version")},
                                   QStringLiteral("Print the version, git revision and library versions."));
  parser.addOption(version);
  for (const QCommandLineOption& o : optionTable()) parser.addOption(o);

  if (!parser.parse(app.arguments())) {
    std::fprintf(stderr, "rinscal: %s\n", qPrintable(parser.errorText()));
    return kBadInput;
  }
  if (parser.isSet(help)) {
    std::fputs(qPrintable(parser.helpText()), stdout);
    return kAccepted;
  }
  if (parser.isSet(version)) {
    std::printf("rinscal %s\nrevision %s\n%s\n", kVersion, kGitRevision, qPrintable(libraryVersions));
    return kAccepted;
  }
  const Options options(parser);
  if (!options.isSet("batch")) {
    std::fputs("rinscal: headless jobs need --batch; see rinscal --help\n", stderr);
    return kBadInput;
  }
  try {
    for (const char* input : {"import-profile", "gimbal-log"})
      if (options.isSet(input) && !options.isSet("log"))
        throw Failure{kBadInput, std::string("--") + input + " goes with --log FILE"};
    report_language(options);  // an unknown language fails now, not after the computation
    for (const Job& job : kJobs)
      if (options.isSet(job.option)) return job.run(options);
    return runCalibration(options);
  } catch (const Failure& f) {
    std::fprintf(stderr, "rinscal: %s\n", f.message.c_str());
    return f.code;
  } catch (const std::exception& e) {  // file and format errors name their file, line or field
    std::fprintf(stderr, "rinscal: %s\n", e.what());
    return kBadInput;
  }
}

}  // namespace rinscal::app
