#include "input/job_input.h"

#include <QFileInfo>

#include "batch.h"
#include "rinscal/io/log/import_profile.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"

namespace rinscal::app {
namespace {

// The scenario with the command line's overrides, its path checked against the gimbal.
Scenario simulatedScenario(const Options& o, const SimulationDefaults& d) {
  Scenario sc = o.isSet("scenario") ? load_scenario(o.text("scenario")) : d.scenario();
  if (d.path) sc.path = *d.path;
  if (o.isSet("rate")) sc.rate_hz = o.number("rate", 50.0);
  if (o.isSet("duration")) {
    sc.duration_s = o.number("duration", 1.0);
    if (d.cutPathToDuration && sc.path.end_s > sc.duration_s) sc.path = truncated(sc.path, sc.duration_s);
  }
  if (o.isSet("seed")) sc.seeds = seeds_from_base(static_cast<std::uint64_t>(o.number("seed", 0.0)));
  for (const PathProblem& p : validate(sc.path, default_gimbal_limits(), sc.duration_s))
    throw Failure{kBadInput, "rotation path: " + p.message};
  return sc;
}

}  // namespace

std::unique_ptr<LogReader> openLog(const Options& o) {
  const std::string log = o.text("log");
  if (o.isSet("gimbal-log") && !o.isSet("import-profile"))
    throw Failure{
        kBadInput,
        "--gimbal-log FILE needs --import-profile PROFILE.json (its gimbal_log section is the layout)"};
  if (!o.isSet("import-profile")) return std::make_unique<LogReader>(log);
  LogImport import{load_import_profile(o.text("import-profile")), o.text("gimbal-log")};
  return std::make_unique<LogReader>(log, import);
}

void readLogSamples(const Options& o, LogHeader* header, SampleStore& samples) {
  const std::unique_ptr<LogReader> reader = openLog(o);
  *header = reader->header();
  streamLog(*reader, [&](const ImuSample& s) { samples.push(to_increments(*header, s)); });
}

JobInput::JobInput(const Options& o, const SimulationDefaults& simulation, CalibrationSettings& settings)
    : options_(o) {
  if (!o.isSet("simulate")) {
    reader_ = openLog(o);
    header_ = reader_->header();
    name_ = o.text("log");
    return;
  }
  scenario_ = simulatedScenario(o, simulation);
  simulator_.emplace(*scenario_);
  header_ = simulated_header(*scenario_);
  name_ = "the simulated session";
  if (o.value("noise") != QLatin1String("defaults")) match_sensor_noise(settings, scenario_->sensors);
}

QString JobInput::unitSerial() const {
  return QString::fromStdString(header_.unit_serial.empty() ? "unknown" : header_.unit_serial);
}

QString JobInput::archivedLogPath() const {
  if (options_.isSet("log")) return QFileInfo(options_.value("log")).absoluteFilePath();
  if (options_.isSet("save-log")) return QFileInfo(options_.value("save-log")).absoluteFilePath();
  return QString();
}

}  // namespace rinscal::app
