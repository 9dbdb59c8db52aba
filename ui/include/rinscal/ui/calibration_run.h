#pragma once
// A calibration run off the GUI thread (STYLE.md principle 7, after PulseView's
// session object): CalibrationController owns a QThread with a
// CalibrationWorker in it. The worker adapts core's CalibrationObserver to
// queued signals carrying value snapshots (progress, batches of history
// points), polls a std::atomic<bool> stop flag through Calibrator::run(), and
// never waits for the GUI. The controller archives the session (recording,
// then complete, aborted or failed) and hands the outcome to the views.

#include <QDateTime>
#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QPointer>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "rinscal/acceptance.h"
#include "rinscal/calibrator.h"
#include "rinscal/db/archive.h"
#include "rinscal/imu_log.h"
#include "rinscal/path.h"
#include "rinscal/simulator.h"
#include "rinscal/ui/report.h"

class QThread;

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
  QString scheme;  // schemeDescription()
  std::optional<ImuErrors> truth;
  std::optional<ImuErrors> previous;  // the unit's active set the run is compared with
  std::optional<qint64> previousSession;
  bool hasAcceptance = false;  // false for aborted and failed runs
  AcceptanceResult acceptance;
  QString limitsName, limitsJson;
};

// The report of an outcome (its result must be set and outlive the ReportData).
ReportData reportData(const CalibrationOutcome& outcome);

// A session from the archive, with its stored history (no recomputation): the
// estimate set, the truth when stored, the acceptance evaluated again with the
// stored limits against the previous values recorded with it. Empty with
// `error` set when the session has no estimate.
std::optional<CalibrationOutcome> outcomeFromArchive(const db::Archive& archive, qint64 sessionId,
                                                     QString* error = nullptr);

// Lives in the worker thread; one run per object.
class CalibrationWorker : public QObject {
  Q_OBJECT

 public:
  explicit CalibrationWorker(const std::atomic<bool>* stop, QObject* parent = nullptr);
  // Batching interval of progress and history signals (ms).
  static constexpr int kEmitIntervalMs = 20;

 public Q_SLOTS:
  void run(const rinscal::ui::CalibrationJob& job);

 Q_SIGNALS:
  void stage(const QString& text);  // "Simulating the session", "Preparing the samples"
  void progress(const rinscal::CalibrationProgress& progress);
  void historyAppended(const std::vector<rinscal::HistoryPoint>& points);
  // Also for a cancelled or failed run; `log` is what was calibrated (for its header).
  void finished(const std::shared_ptr<const rinscal::CalibrationResult>& result,
                const std::shared_ptr<const rinscal::ImuLog>& log);

 private:
  const std::atomic<bool>* stop_;
};

class CalibrationController : public QObject {
  Q_OBJECT

 public:
  explicit CalibrationController(QObject* parent = nullptr);
  ~CalibrationController() override;  // stops a run and waits for the thread

  // The archive sessions are written to (not owned, GUI thread); null: none.
  void setArchive(db::Archive* archive) { archive_ = archive; }
  db::Archive* archive() const { return archive_; }
  // Acceptance limits the results are checked against (default: the shipped ones).
  void setLimits(const AcceptanceLimits& limits, const QString& json);

  // False (and `error`) when a run is in progress or the job has no data.
  bool start(const CalibrationJob& job, QString* error = nullptr);
  // Sets the stop flag; the worker returns within a few samples.
  void cancel();
  bool isRunning() const { return running_; }
  QThread* workerThread() const { return thread_; }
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

 private:
  void onWorkerFinished(const std::shared_ptr<const CalibrationResult>& result,
                        const std::shared_ptr<const ImuLog>& log);

  std::atomic<bool> stop_{false};
  QThread* thread_ = nullptr;
  QPointer<CalibrationWorker> worker_;
  db::Archive* archive_ = nullptr;
  AcceptanceLimits limits_;
  QString limitsJson_;
  bool running_ = false;
  CalibrationJob job_;
  std::optional<qint64> sessionId_, previousSession_;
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
Q_DECLARE_METATYPE(std::shared_ptr<const rinscal::CalibrationResult>)
Q_DECLARE_METATYPE(rinscal::ui::CalibrationOutcome)
