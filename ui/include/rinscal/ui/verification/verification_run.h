#pragma once
// A verification by free navigation (core Verifier) run on a worker thread
// (worker_thread.h): the log streamed from its file block by block, so a
// 4-hour log needs no more memory than a short one; cancel stops it within a
// block. A verification of an archived session's estimate is archived with
// that session (db::Archive::storeVerification), as the batch --verify does.

#include <QObject>
#include <QPointer>
#include <QString>
#include <atomic>
#include <memory>
#include <optional>

#include "rinscal/io/log/imu_log.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/verification/verifier.h"

class QThread;

namespace rinscal::db {
class Archive;
}

namespace rinscal::ui {

struct VerificationJob {
  QString logFile;
  std::optional<LogImport> import;  // a log read through an import profile
  ImuErrors parameters;
  std::optional<ImuErrors> sigma;   // of the parameters, when known: the consistency is judged
  QString parametersName;           // "session 3", "cal.json"
  std::optional<qint64> sessionId;  // the archive session whose estimate these are
  ChosenLimits limits;              // their drift limit judges the result
  VerificationSettings settings;
};

struct VerificationOutcome {
  VerificationJob job;
  // Null when the log could not be read or navigated (error), or on cancel.
  std::shared_ptr<const Verification> verification;
  QString error;
  bool cancelled = false;
  LogHeader header;
  DriftVerdict verdict;
  QString json;                          // rinscal-verify/1
  std::optional<qint64> verificationId;  // its archive row, when archived
};

class VerificationController : public QObject {
  Q_OBJECT

 public:
  explicit VerificationController(QObject* parent = nullptr);
  ~VerificationController() override;  // stops a run and waits for the thread

  // Not owned, GUI thread; null: verifications are not archived.
  void setArchive(db::Archive* archive) { archive_ = archive; }
  bool isRunning() const { return running_; }
  // Log time navigated so far in the running verification (s from its first sample).
  double navigatedS() const { return navigated_s_.load(); }
  const std::optional<VerificationOutcome>& lastOutcome() const { return outcome_; }

 public Q_SLOTS:
  // False when one is running.
  bool start(const rinscal::ui::VerificationJob& job);
  void cancel() { stop_ = true; }

 Q_SIGNALS:
  void started();
  void finished(const rinscal::ui::VerificationOutcome& outcome);
  void archiveError(const QString& message);

 private:
  VerificationOutcome work(const VerificationJob& job);  // in the worker thread
  void onWorkerFinished(VerificationOutcome outcome);

  std::atomic<bool> stop_{false};
  std::atomic<double> navigated_s_{0.0};
  QPointer<QThread> thread_;
  db::Archive* archive_ = nullptr;
  bool running_ = false;
  std::optional<VerificationOutcome> outcome_;
};

}  // namespace rinscal::ui

Q_DECLARE_METATYPE(rinscal::ui::VerificationOutcome)
