#pragma once
// The input of a job, read once: a recorded --log or a --simulate session,
// its header known before the job starts and its samples streamed once.
// A --log is read as it declares itself (native log, IMU CSV), or through
// --import-profile, with --gimbal-log for the angles: one reader (core's
// LogReader) for all, so every --log job reads the same formats. A
// simulation is streamed like a log, sample by sample.

#include <cstdio>
#include <memory>
#include <optional>

#include <QString>

#include "input/sample_copy.h"
#include "options.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/io/store/sample_store.h"
#include "rinscal/simulation/simulator.h"

namespace rinscal::app {

// Failure (exit 2) for --gimbal-log without --import-profile; the reader's
// LogError or ImportProfileError (exit 2) for a file or profile at fault.
std::unique_ptr<LogReader> openLog(const Options& options);

// Every sample of reader into take, block by block, then the reader's
// warnings on stderr.
template <class Take>
void streamLog(LogReader& reader, Take&& take) {
  std::vector<ImuSample> block;
  while (reader.next(block))
    for (const ImuSample& s : block) take(s);
  for (const std::string& w : reader.warnings()) std::fprintf(stderr, "rinscal: warning: %s\n", w.c_str());
}

// The whole --log into `samples` (empty), in rad and m/s (to_increments);
// its header in *header, the reader's warnings on stderr.
void readLogSamples(const Options& options, LogHeader* header, SampleStore& samples);

// What a job simulates for --simulate, before the command line's overrides.
struct SimulationDefaults {
  Scenario (*scenario)();  // without --scenario
  // Flown instead of the scenario's path (a calibration's --path).
  std::optional<RotationPath> path;
  // A --duration shorter than the path: true keeps the steps that fit (a
  // verification's modulation); false leaves the path whole, which the
  // gimbal check then refuses (a calibration's path is what it calibrates).
  bool cutPathToDuration = false;
};

class JobInput {
 public:
  // --log FILE (openLog), or --simulate: --scenario or the job's default,
  // with --rate, --duration and --seed; Failure (exit 2) for a path the
  // gimbal cannot turn within the session. The simulated unit declares its
  // grade, as a real unit does: settings take its sensor noise unless
  // --noise defaults.
  JobInput(const Options& o, const SimulationDefaults& simulation, CalibrationSettings& settings);

  bool simulated() const { return scenario_.has_value(); }
  // The simulated scenario (its truth, path and sensors); nullptr for a log.
  const Scenario* scenario() const { return scenario_ ? &*scenario_ : nullptr; }
  std::size_t simulatedSamples() const { return simulator_ ? simulator_->sample_count() : 0; }
  // The log's header, or the scenario's (simulated_header).
  const LogHeader& header() const { return header_; }
  // --unit: the serial the run and its copy (--save-log) carry instead.
  void setUnitSerial(const std::string& serial) { header_.unit_serial = serial; }
  // The unit as the archive and the reports name it: "unknown" for a header without a serial.
  QString unitSerial() const;
  // The input as messages name it: the --log file, or "the simulated session".
  const std::string& name() const { return name_; }
  // The log an archive session records: the --log file, else the
  // --save-log copy (absolute paths); empty for a simulation not saved.
  QString archivedLogPath() const;

  // Every sample into take, once, as recorded (to_increments() converts a
  // log of pulses); --save-log and --save-gimbal-log copy them as they pass.
  template <class Take>
  void stream(Take&& take);

 private:
  const Options& options_;
  std::optional<Scenario> scenario_;
  std::optional<Simulator> simulator_;
  std::unique_ptr<LogReader> reader_;
  LogHeader header_;
  std::string name_;
};

template <class Take>
void JobInput::stream(Take&& take) {
  std::optional<SampleCopy> copy;
  if (options_.isSet("save-log") || options_.isSet("save-gimbal-log")) copy.emplace(options_, header_);
  const auto pass = [&](const ImuSample& s) {
    take(s);
    if (copy) copy->append(s);
  };
  if (simulator_) {
    ImuSample s;
    while (simulator_->next(s)) pass(s);
  } else {
    streamLog(*reader_, pass);
  }
  if (copy) copy->close();
}

}  // namespace rinscal::app
