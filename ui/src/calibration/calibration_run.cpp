#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/io/document/settings_file.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <chrono>

#include "rinscal/db/archive_run.h"
#include "rinscal/db/calibration_history.h"
#include "rinscal/db/provenance.h"
#include "rinscal/db/sha256.h"
#include "rinscal/math/units.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/ui/common/worker_thread.h"

namespace rinscal::ui {
namespace {

std::shared_ptr<CalibrationResult> cancelledResult() {
  auto r = std::make_shared<CalibrationResult>();
  r->cancelled = true;
  return r;
}

}  // namespace

// core's observer into the controller's mailbox; the GUI thread is told at
// most once per kNotifyIntervalMs (and at each phase change), so its event
// queue holds a few dozen events a second whatever the data rate.
class CalibrationController::Observer : public CalibrationObserver {
 public:
  explicit Observer(CalibrationController* controller) : controller_(controller) {}
  void on_progress(const CalibrationProgress& p) override {
    const bool phaseChanged = p.phase != last_.phase || p.round != last_.round;
    last_ = p;
    controller_->post([&](CalibrationController::Mailbox& m) { m.progress = p; },
                      phaseChanged || p.fraction >= 1.0);
  }
  void on_history(const HistoryPoint& h) override {
    controller_->post([&](CalibrationController::Mailbox& m) { m.points.push_back(h); }, false);
  }

 private:
  CalibrationController* controller_;
  CalibrationProgress last_;
};

report::CalibrationReportData reportData(const CalibrationOutcome& o) {
  report::CalibrationReportData rd;
  rd.unitSerial = o.unitSerial;
  rd.operatorName = o.operatorName;
  rd.notes = o.notes;
  rd.softwareVersion = QStringLiteral("rinscal ") + db::softwareVersion();
  rd.createdUtc = QDateTime::currentDateTimeUtc();
  rd.site = o.site;
  rd.logName = o.logName;
  rd.logSha256 = o.logSha256;
  rd.durationS = o.durationS;
  rd.rateHz = o.rateHz;
  rd.path = o.path;
  rd.scheme = o.scheme;
  rd.rounds = o.rounds;
  rd.result = o.result.get();
  rd.acceptance = o.acceptance;
  rd.limitsName = o.limitsName;
  rd.previousSession = o.previousSession;
  rd.sessionId = o.sessionId;
  rd.station = o.station;
  rd.stand = o.stand;
  rd.softwareBuild = o.softwareBuild;
  rd.limitsSha256 = o.limitsSha256;
  rd.settingsSha256 = o.settingsSha256;
  return rd;
}

std::optional<CalibrationOutcome> outcomeFromArchive(const db::Archive& archive, qint64 sessionId,
                                                     QString* error) {
  auto fail = [&](const QString& message) -> std::optional<CalibrationOutcome> {
    if (error) *error = message;
    return std::nullopt;
  };
  const auto session = archive.session(sessionId);
  if (!session) return fail(QStringLiteral("session %1 is not in the archive").arg(sessionId));
  CalibrationOutcome o;
  o.sessionId = sessionId;
  o.state = session->state;
  o.source = session->source;
  o.unitSerial = session->unitSerial;
  o.operatorName = session->operatorName;
  o.notes = session->notes;
  o.startedUtc = session->startedUtc;
  o.logName = session->logPath.isEmpty() ? QStringLiteral("simulated session, not recorded")
                                         : QFileInfo(session->logPath).fileName();
  o.logSha256 = session->logSha256;
  o.station = session->station;
  o.softwareBuild = session->softwareBuild;
  o.limitsSha256 = session->limitsSha256;
  o.settingsSha256 = session->settingsSha256;
  try {
    if (!session->stationJson.isEmpty()) o.stand = station_from_json(session->stationJson.toStdString());
  } catch (const StationError&) {
    // A damaged station record: the session is shown without its stand.
  }
  try {
    if (!session->rotationPathJson.isEmpty())
      o.path = path_from_json(session->rotationPathJson.toStdString());
  } catch (const std::exception&) {
    // The path is shown, not needed: a damaged one leaves the report without it.
  }
  const QJsonObject settings = QJsonDocument::fromJson(session->settingsJson.toUtf8()).object();
  const QString scheme = settings.value(QStringLiteral("scheme")).toString();
  o.scheme = scheme == QLatin1String("traditional") ? Scheme::Traditional : Scheme::Backtracking;
  o.rounds = settings.value(QStringLiteral("rounds")).toInt(1);

  auto result = std::make_shared<CalibrationResult>();
  bool haveEstimate = false;
  try {
    for (const db::ParameterSetRecord& p : archive.parameterSets(sessionId)) {
      if (p.kind == db::ParameterKind::Estimate && !haveEstimate) {
        const ParameterSet set = p.parameters();
        result->estimate = set.value;
        result->sigma = set.sigma.value_or(ImuErrors{});
        result->filter_sigma = result->sigma;
        haveEstimate = true;
      } else if (p.kind == db::ParameterKind::Truth) {
        o.truth = p.parameters().value;
      }
    }
  } catch (const std::exception& e) {
    return fail(QStringLiteral("session %1: %2").arg(sessionId).arg(QString::fromStdString(e.what())));
  }
  if (!haveEstimate) return fail(QStringLiteral("session %1 has no estimate").arg(sessionId));
  if (const auto h = archive.loadHistory(sessionId)) result->history = db::historyPoints(*h);
  result->temperature = session->temperature;
  result->ok = session->state == db::SessionState::Complete;
  result->cancelled = session->state == db::SessionState::Aborted;
  if (!result->history.empty()) {
    o.durationS = 0.0;
    for (const HistoryPoint& h : result->history) o.durationS = std::max(o.durationS, h.t_s);
  }

  const QList<db::AcceptanceRecord> acceptance = archive.acceptanceResults(sessionId);
  AcceptanceLimits limits = default_limits();
  if (!acceptance.isEmpty()) {
    const db::AcceptanceRecord& a = acceptance.constLast();
    o.limitsJson = a.limitsJson;
    try {
      limits = limits_from_json(a.limitsJson.toStdString());
    } catch (const std::exception&) {
      // Stored limits that no longer parse: the defaults, and the stored verdict below.
    }
    o.hasAcceptance = true;
    try {
      const StoredAcceptance stored = acceptance_from_json(a.perParameterJson.toStdString());
      o.limitsName = QString::fromStdString(stored.limits_name);
      o.previous = stored.previous;
      if (stored.noise) {
        result->noise = stored.noise->report;
        result->consistency = stored.noise->consistency;
        o.noiseKnown = true;
      }
      if (stored.model_check) result->model_check = *stored.model_check;
    } catch (const std::exception&) {
      // A record that no longer parses: judged again without what it recorded.
    }
  }
  // A verdict the data's noise contradicted stays rejected when the session is opened again.
  o.acceptance = judge_calibration(limits, *result, o.previous);
  if (o.stand)
    judge_certificate(o.acceptance, limits, *o.stand,
                      session->startedUtc.date().toString(Qt::ISODate).toStdString());
  if (o.limitsName.isEmpty()) o.limitsName = QString::fromStdString(limits_name(limits));
  o.result = std::move(result);
  return o;
}

// The worker: simulate (or take the open log), push, run. It touches no Qt
// object and hands everything over through the mailbox (worker_thread.h).
CalibrationController::WorkerResult CalibrationController::work(const CalibrationJob& job) {
  auto stopped = [this] { return stop_.load(std::memory_order_relaxed); };
  std::shared_ptr<const ImuLog> log = job.log;
  if (job.scenario) {
    post([](Mailbox& m) { m.stage = tr("Simulating the session"); }, true);
    log = std::make_shared<const ImuLog>(simulate_log(*job.scenario, &stop_));
  }
  if (!log || stopped()) return {cancelledResult(), log};
  const int n = static_cast<int>(log->samples.size());
  post([n](Mailbox& m) { m.stage = tr("Preparing %n sample(s)", nullptr, n); }, true);
  Calibrator calibrator(log->header.site, job.settings);
  for (std::size_t i = 0; i < log->samples.size(); ++i) {
    if (i % 65536 == 0 && stopped()) return {cancelledResult(), log};
    calibrator.push(to_increments(log->header, log->samples[i]));  // a log of raw pulses in rad and m/s
  }
  Observer observer(this);
  return {std::make_shared<CalibrationResult>(calibrator.run(&observer, &stop_)), log};
}

void CalibrationController::post(const std::function<void(Mailbox&)>& change, bool urgent) {
  bool notify = false;
  {
    const std::lock_guard<std::mutex> lock(mailboxMutex_);
    change(mailbox_);
    const auto now = std::chrono::steady_clock::now();
    if (!mailbox_.notified &&
        (urgent || now - mailbox_.lastNotify >= std::chrono::milliseconds(kNotifyIntervalMs))) {
      mailbox_.notified = true;
      mailbox_.lastNotify = now;
      notify = true;
    }
  }
  if (notify) Q_EMIT mailboxFilled();
}

void CalibrationController::drainMailbox() {
  Mailbox m;  // takes what is there, leaving the mailbox empty
  {
    const std::lock_guard<std::mutex> lock(mailboxMutex_);
    m.stage.swap(mailbox_.stage);
    m.progress.swap(mailbox_.progress);
    m.points.swap(mailbox_.points);
    mailbox_.notified = false;
  }
  if (!running_) return;  // a notice from the last run, drained after it ended
  if (m.stage) Q_EMIT stageChanged(*m.stage);
  if (!m.points.empty()) Q_EMIT historyAppended(m.points);
  if (m.progress) {
    const CalibrationProgress& p = *m.progress;
    const double elapsed = clock_.elapsed() / 1000.0;
    Q_EMIT progressChanged(p, elapsed, remainingS(p.fraction, elapsed));
  }
}

double remainingS(double fraction, double elapsedS) {
  return fraction > 0.02 ? elapsedS * (1.0 - fraction) / fraction : -1.0;
}

CalibrationController::CalibrationController(QObject* parent)
    : QObject(parent),
      limits_(default_limits()),
      limitsJson_(QString::fromStdString(default_limits_json())),
      limitsName_(QString::fromStdString(limits_name(limits_))) {
  qRegisterMetaType<CalibrationProgress>();
  qRegisterMetaType<std::vector<HistoryPoint>>();
  qRegisterMetaType<CalibrationOutcome>();
  // Queued: the worker posts it from its thread.
  connect(this, &CalibrationController::mailboxFilled, this, &CalibrationController::drainMailbox,
          Qt::QueuedConnection);
}

CalibrationController::~CalibrationController() {
  stop_.store(true);
  delete thread_.data();  // waits for the worker, which uses the mailbox
}

void CalibrationController::setLimits(const AcceptanceLimits& limits, const QString& json,
                                      const QString& name) {
  limits_ = limits;
  limitsJson_ = json;
  limitsName_ = name;
}

bool CalibrationController::start(const CalibrationJob& job, QString* error) {
  auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (running_) return fail(tr("A calibration is already running."));
  if (!job.scenario && (!job.log || job.log->samples.empty()))
    return fail(tr("There is no data to calibrate: open a log or choose a simulated session."));
  job_ = job;
  stop_.store(false);
  cancelRequested_ = false;
  cancelLatencyMs_ = -1.0;
  sessionId_.reset();
  previous_.reset();
  previousSession_.reset();
  previousTemperatureC_ = NAN;
  startedUtc_ = QDateTime::currentDateTimeUtc();
  if (archive_ && archive_->isOpen()) {
    archive_->setActor(job.operatorName);
    try {
      if (const auto active = archive_->activeParameterSet(job.unitSerial)) {
        previous_ = active->parameters().value;
        previousSession_ = active->sessionId;
        if (const auto from = archive_->session(active->sessionId))
          previousTemperatureC_ = from->temperature.mean_c;
      }
    } catch (const std::exception&) {
      // A damaged active set: compared with nothing.
    }
    db::NewSession ns;
    ns.unitSerial = job.unitSerial;
    ns.operatorName = job.operatorName;
    ns.notes = job.notes;
    ns.source = job.source;
    ns.logPath = job.logPath.isEmpty() ? QString() : QFileInfo(job.logPath).absoluteFilePath();
    ns.rotationPathJson = QString::fromStdString(path_to_json(job.path));
    ns.settingsJson = QString::fromStdString(settings_file_json(job.settings));
    ns.softwareVersion = db::softwareVersion();
    ns.softwareBuild = db::softwareBuild();
    ns.limitsJson = limitsJson_;
    if (stand_) ns.stationJson = QString::fromStdString(station_to_json(*stand_));
    ns.startedUtc = startedUtc_;
    sessionId_ = archive_->createSession(ns);
    if (!sessionId_) Q_EMIT archiveError(archive_->lastError());
  }

  running_ = true;
  clock_.start();
  Q_EMIT historyReset();
  thread_ = startWorker<WorkerResult>(
      this, [this, job] { return work(job); },
      [this](WorkerResult r) {
        drainMailbox();  // what the worker posted last
        onWorkerFinished(r.first, r.second);
      });
  Q_EMIT started();
  return true;
}

void CalibrationController::cancel() {
  if (!running_ || cancelRequested_) return;
  cancelRequested_ = true;
  cancelClock_.start();
  stop_.store(true);
}

void CalibrationController::onWorkerFinished(const std::shared_ptr<const CalibrationResult>& result,
                                             const std::shared_ptr<const ImuLog>& log) {
  if (cancelRequested_) cancelLatencyMs_ = cancelClock_.nsecsElapsed() / 1e6;
  Q_EMIT workerFinished();

  CalibrationOutcome o;
  o.result = result;
  o.state = result->ok          ? db::SessionState::Complete
            : result->cancelled ? db::SessionState::Aborted
                                : db::SessionState::Failed;
  o.sessionId = sessionId_;
  o.source = job_.source;
  o.unitSerial = job_.unitSerial;
  o.operatorName = job_.operatorName;
  o.notes = job_.notes;
  o.startedUtc = startedUtc_;
  o.path = job_.path;
  o.scheme = job_.settings.scheme;
  o.rounds = job_.settings.rounds;
  if (job_.scenario) o.truth = job_.scenario->truth;
  o.previous = previous_;
  o.previousSession = previousSession_;
  if (log) {
    o.site = log->header.site;
    o.rateHz = log->header.rate_hz;
    o.durationS = log->samples.empty()
                      ? 0.0
                      : log->samples.back().t_s - log->samples.front().t_s + 1.0 / std::max(1.0, o.rateHz);
  }
  if (!job_.logPath.isEmpty()) {
    o.logName = QFileInfo(job_.logPath).fileName();
    o.logSha256 = db::sha256Of(job_.logPath);
  } else {
    o.logName = QStringLiteral("simulated session, not recorded");
  }
  o.limitsName = limitsName_;
  o.limitsJson = limitsJson_;
  o.stand = stand_;
  o.softwareBuild = db::softwareBuild();
  o.limitsSha256 = limitsJson_.isEmpty() ? QString() : db::sha256OfText(limitsJson_);
  o.settingsSha256 = db::sha256OfText(QString::fromStdString(settings_file_json(job_.settings)));
  if (archive_ && archive_->isOpen()) o.station = archive_->station();
  const bool haveEstimate = result->ok || (result->cancelled && !result->history.empty());
  if (haveEstimate) {
    o.acceptance =
        judge_calibration(limits_, *result, ChangeReference{previous_, previousTemperatureC_, {}, NAN});
    if (stand_)
      judge_certificate(o.acceptance, limits_, *stand_,
                        startedUtc_.date().toString(Qt::ISODate).toStdString());
    o.hasAcceptance = result->ok;
    o.noiseKnown = true;
  }
  if (archive_ && archive_->isOpen() && sessionId_) {
    const QString endReason = result->ok          ? QString()
                              : result->cancelled ? tr("cancelled by the operator")
                                                  : QString::fromStdString(result->error);
    bool ok = true;
    if (haveEstimate) {
      db::ArchivedRun run;
      run.estimate = {result->estimate, result->sigma};
      run.truth = o.truth;
      run.history = &result->history;
      run.temperature = result->temperature;
      if (result->ok) {
        run.limitsJson = limitsJson_;
        run.acceptanceJson = QString::fromStdString(
            acceptance_to_json(o.acceptance, o.limitsName.toStdString(), result->noise));
        run.passed = o.acceptance.passed;
      }
      run.state = o.state;
      run.endReason = endReason;
      ok = db::archiveRun(*archive_, *sessionId_, run);
    } else {
      ok = archive_->finishSession(*sessionId_, o.state, endReason);
    }
    if (!ok) Q_EMIT archiveError(archive_->lastError());
  }
  running_ = false;
  outcome_ = o;
  Q_EMIT finished(o);
}

}  // namespace rinscal::ui
