#include "rinscal/ui/verification/verification_run.h"

#include <QFile>
#include <QFileInfo>

#include "rinscal/db/archive.h"
#include "rinscal/ui/common/worker_thread.h"

namespace rinscal::ui {

VerificationController::VerificationController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<VerificationOutcome>("rinscal::ui::VerificationOutcome");
}

VerificationController::~VerificationController() {
  stop_ = true;
  delete thread_.data();  // waits for the worker, which uses the atomics
}

bool VerificationController::start(const VerificationJob& job) {
  if (running_) return false;
  running_ = true;
  stop_ = false;
  navigated_s_ = 0.0;
  Q_EMIT started();
  thread_ = startWorker<VerificationOutcome>(
      this, [this, job] { return work(job); },
      [this](VerificationOutcome o) { onWorkerFinished(std::move(o)); });
  return true;
}

VerificationOutcome VerificationController::work(const VerificationJob& job) {
  VerificationOutcome o;
  o.job = job;
  try {
    const std::string name = QFile::encodeName(job.logFile).toStdString();
    std::unique_ptr<LogReader> reader =
        job.import ? std::make_unique<LogReader>(name, *job.import) : std::make_unique<LogReader>(name);
    o.header = reader->header();
    Verifier verifier(o.header, job.parameters, job.settings,
                      job.sigma ? std::optional(diagonal_covariance(*job.sigma)) : std::nullopt);
    std::vector<ImuSample> block;
    while (reader->next(block)) {
      if (stop_) {
        o.cancelled = true;
        return o;
      }
      for (const ImuSample& s : block) verifier.push(s);
      navigated_s_ = verifier.span_s();
    }
    auto v = std::make_shared<Verification>(verifier.finish());
    const VerificationResult* failed = !v->compensated.ok     ? &v->compensated
                                       : !v->uncompensated.ok ? &v->uncompensated
                                                              : nullptr;
    if (failed) {
      o.error =
          QStringLiteral("%1: cannot verify: %2").arg(job.logFile, QString::fromStdString(failed->error));
      return o;
    }
    o.verdict = evaluate_drift(job.limits.limits, v->compensated.summary.drift_m_s);
    o.json = QString::fromStdString(verification_to_json(*v, job.parametersName.toStdString(), o.verdict));
    o.verification = std::move(v);
  } catch (const std::exception& e) {
    o.error = QString::fromStdString(e.what());
  }
  return o;
}

void VerificationController::onWorkerFinished(VerificationOutcome o) {
  running_ = false;
  if (o.verification && o.job.sessionId && archive_ && archive_->isOpen()) {
    o.verificationId = archive_->storeVerification(
        *o.job.sessionId, QFileInfo(o.job.logFile).absoluteFilePath(), o.verdict.passed, o.json);
    if (!o.verificationId) Q_EMIT archiveError(archive_->lastError());
  }
  outcome_ = o;
  Q_EMIT finished(o);
}

}  // namespace rinscal::ui
