#pragma once
// A calibration run off the GUI thread (docs/design.md §9.7, after PulseView's
// session object): CalibrationController starts a worker thread that pushes
// the samples and runs Calibrator::run() with a std::atomic<bool> stop flag,
// and never waits for the GUI. What it reports (stage, progress, batches of
// history points, the result) goes through a mailbox under a std::mutex,
// with a queued signal that carries nothing, rather than in the queued
// signals themselves: Qt's locks are invisible to ThreadSanitizer
// (worker_thread.h). The controller archives the session (recording, then
// complete, aborted or failed) and hands the outcome to the views.

#include <QDateTime>
#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QThread>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/db/archive.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/io/log/imu_log.h"
#include "rinscal/report/calibration_report.h"
#include "rinscal/simulation/simulator.h"

namespace rinscal::ui {

// What a run works on, handed to the worker by value.
struct CalibrationJob {
  db::SessionSource source = db::SessionSource::Simulation;
  std::shared_ptr<const ImuLog> log;  // the open log (source Log)
  QString logPath;
  std::optional<Scenario> scenario;  // simulated in the worker (source Simulation)
  RotationPath path;                 // for the archive and the report
  CalibrationSettings settings;
  QString unitSerial, operatorName, notes;
};

// A finished, aborted or archived run as the results view, the plots and the
// report see it.
struct CalibrationOutcome {
  std::shared_ptr<const CalibrationResult> result;  // estimate, sigma, passes and history
  db::SessionState state = db::SessionState::Complete;
  std::optional<qint64> sessionId;
  db::SessionSource source = db::SessionSource::Simulation;
  QString unitSerial, operatorName, notes, logName, logSha256;
  QDateTime startedUtc;
  Site site;
  double durationS = 0.0, rateHz = 0.0;
  RotationPath path;
  Scheme scheme = Scheme::Backtracking;
  int rounds = 1;  // of backtracking
  std::optional<ImuErrors> truth;
  std::optional<ImuErrors> previous;  // the unit's active set the run is compared with
  std::optional<qint64> previousSession;
  // result->noise (values and origins) and result->consistency are known:
  // always for a run, for an archived session when its acceptance recorded them.
  bool noiseKnown = false;
  bool hasAcceptance = false;  // false for aborted and failed runs
  AcceptanceResult acceptance;
  QString limitsName, limitsJson;
  // Traceability: the station (host) that recorded it, its stand when one was
  // recorded (acceptance.certificate judges it), the build, and the SHA-256 of
  // the limits and the settings; empty when not known.
  QString station;
  std::optional<StationRecord> stand;
  QString softwareBuild, limitsSha256, settingsSha256;
};

// The report of an outcome (its result must be set and outlive the report::CalibrationReportData).
report::CalibrationReportData reportData(const CalibrationOutcome& outcome);

// A session from the archive, with its stored history (no recomputation): the
// estimate set, the truth when stored, the acceptance evaluated again with the
// stored limits against the previous values recorded with it. Empty with
// `error` set when the session has no estimate.
std::optional<CalibrationOutcome> outcomeFromArchive(const db::Archive& archive, qint64 sessionId,
                                                     QString* error = nullptr);

// The time a job that is `fraction` done after `elapsedS` still needs at that
// pace (s); -1 while too early to say.
double remainingS(double fraction, double elapsedS);

class CalibrationController : public QObject {
  Q_OBJECT

 public:
  explicit CalibrationController(QObject* parent = nullptr);
  ~CalibrationController() override;  // stops a run and waits for the thread

  // The archive sessions are written to (not owned, GUI thread); null: none.
  void setArchive(db::Archive* archive) { archive_ = archive; }
  db::Archive* archive() const { return archive_; }
  // Acceptance limits the next runs are checked against (default: the shipped
  // ones): `json` is the text the archive keeps, `name` what the verdict says.
  void setLimits(const AcceptanceLimits& limits, const QString& json, const QString& name);
  // The stand the next runs are recorded on (the station settings); empty: none.
  void setStand(const std::optional<StationRecord>& stand) { stand_ = stand; }

  // False (and `error`) when a run is in progress or the job has no data.
  bool start(const CalibrationJob& job, QString* error = nullptr);
  // Sets the stop flag; the worker returns within a few samples.
  void cancel();
  bool isRunning() const { return running_; }
  // True from start() until the worker thread has returned.
  bool isWorkerRunning() const { return thread_ && thread_->isRunning(); }
  // At most one mailbox notice per this interval (ms), besides phase changes.
  static constexpr int kNotifyIntervalMs = 20;
  const std::optional<CalibrationOutcome>& lastOutcome() const { return outcome_; }
  // Milliseconds from cancel() to the worker's finished signal, after a cancelled run.
  double lastCancelLatencyMs() const { return cancelLatencyMs_; }

 Q_SIGNALS:
  void started();
  void stageChanged(const QString& text);
  // elapsed and ETA in s (ETA < 0: unknown yet).
  void progressChanged(const rinscal::CalibrationProgress& progress, double elapsedS, double etaS);
  void historyReset();
  void historyAppended(const std::vector<rinscal::HistoryPoint>& points);
  void workerFinished();  // the worker's result arrived (before archiving)
  void finished(const rinscal::ui::CalibrationOutcome& outcome);
  void archiveError(const QString& message);
  // Internal: the worker has put something in the mailbox (queued).
  void mailboxFilled();

 private:
  struct Mailbox {
    std::optional<QString> stage;
    std::optional<CalibrationProgress> progress;  // the newest
    std::vector<HistoryPoint> points;             // since the last drain
    bool notified = false;                        // a mailboxFilled() is on its way
    std::chrono::steady_clock::time_point lastNotify;
  };
  class Observer;
  using WorkerResult = std::pair<std::shared_ptr<const CalibrationResult>, std::shared_ptr<const ImuLog>>;
  WorkerResult work(const CalibrationJob& job);  // in the worker thread
  // Worker thread: changes the mailbox, notifies when due (or urgent).
  void post(const std::function<void(Mailbox&)>& change, bool urgent);
  void drainMailbox();

  void onWorkerFinished(const std::shared_ptr<const CalibrationResult>& result,
                        const std::shared_ptr<const ImuLog>& log);

  std::atomic<bool> stop_{false};
  QPointer<QThread> thread_;
  std::mutex mailboxMutex_;
  Mailbox mailbox_;
  db::Archive* archive_ = nullptr;
  AcceptanceLimits limits_;
  QString limitsJson_, limitsName_;
  std::optional<StationRecord> stand_;
  bool running_ = false;
  CalibrationJob job_;
  std::optional<qint64> sessionId_, previousSession_;
  double previousTemperatureC_ = NAN;  // the mean of the session the previous set came from
  std::optional<ImuErrors> previous_;
  QDateTime startedUtc_;
  QElapsedTimer clock_, cancelClock_;
  bool cancelRequested_ = false;
  double cancelLatencyMs_ = -1.0;
  std::optional<CalibrationOutcome> outcome_;
};

}  // namespace rinscal::ui

Q_DECLARE_METATYPE(rinscal::CalibrationProgress)
Q_DECLARE_METATYPE(std::vector<rinscal::HistoryPoint>)
Q_DECLARE_METATYPE(rinscal::ui::CalibrationOutcome)
