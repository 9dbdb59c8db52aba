#include "rinscal/ui/calibration/calibration_workbench.h"

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QThread>
#include <algorithm>

#include "rinscal/db/archive.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/convergence_view.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/calibration/log_loader.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/device/device_panel.h"
#include "rinscal/ui/noise/allan_view.h"
#include "rinscal/ui/noise/noise_analysis.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/verification/verification_run.h"
#include "rinscal/ui/verification/verification_view.h"
#include "rinscal/ui/window/main_window.h"
#include "rinscal/ui/window/station_dialog.h"

namespace rinscal::ui {
namespace {

// "Complete · accepted · session 12", "Cancelled · archived as aborted" (an
// abort without a reason: the operator's cancel), "Aborted: why", "Failed: why".
QString finishedText(db::SessionState state, bool accepted, const QString& why,
                     std::optional<qint64> sessionId) {
  QString text;
  switch (state) {
    case db::SessionState::Complete:
      text = accepted ? CalibrationWorkbench::tr("Complete \u00b7 accepted")
                      : CalibrationWorkbench::tr("Complete \u00b7 rejected");
      break;
    case db::SessionState::Aborted:
      text = why.isEmpty() ? CalibrationWorkbench::tr("Cancelled \u00b7 archived as aborted")
                           : CalibrationWorkbench::tr("Aborted: %1").arg(why);
      break;
    default:
      text = CalibrationWorkbench::tr("Failed: %1").arg(why);
      break;
  }
  if (sessionId) text += CalibrationWorkbench::tr(" \u00b7 session %1").arg(*sessionId);
  return text;
}

}  // namespace

CalibrationWorkbench::CalibrationWorkbench(MainWindow* window, const WindowParts& parts,
                                           const QString& archivePath)
    : QObject(window), window_(window), parts_(parts), archive_(std::make_unique<db::Archive>()) {
  setObjectName(QStringLiteral("calibrationWorkbench"));
  controller_ = new CalibrationController(this);
  panel_ = new CalibrationPanel(window->dialogs(), window);
  convergence_ = new ConvergenceView(window->dialogs(), window);
  results_ = new ResultsView(window->dialogs(), window);
  browser_ = new ArchiveBrowser(window->dialogs(), window);
  noise_ = new NoiseAnalysis(this);
  allan_ = new AllanView(window);
  verifier_ = new VerificationController(this);
  verification_ = new VerificationView(window->dialogs(), verifier_, window);
  createDocks();
  connectParts();
  const QString err = openArchive(archivePathSetting(archivePath));
  if (!err.isEmpty()) window_->statusBar()->showMessage(tr("Archive not available: %1").arg(err), 10000);
}

CalibrationWorkbench::~CalibrationWorkbench() = default;

QString CalibrationWorkbench::archivePathSetting(const QString& override) {
  if (!override.isEmpty()) return override;
  const QString env = qEnvironmentVariable("RINSCAL_ARCHIVE");
  if (!env.isEmpty()) return env;
  const QString setting = QSettings().value(QStringLiteral("archive/path")).toString();
  return setting.isEmpty() ? db::Archive::defaultPath() : setting;
}

QString CalibrationWorkbench::openArchive(const QString& path) {
  if (controller_->isRunning()) return tr("a calibration is running");
  // Its session id belongs to this archive.
  if (verifier_->isRunning()) return tr("a verification is running");
  archive_->close();
  const QString err = archive_->open(path);
  controller_->setArchive(err.isEmpty() ? archive_.get() : nullptr);
  results_->setArchive(err.isEmpty() ? archive_.get() : nullptr);
  browser_->setArchive(err.isEmpty() ? archive_.get() : nullptr);
  verifier_->setArchive(err.isEmpty() ? archive_.get() : nullptr);
  // Device sessions are archived beside the runs, under the same activation rule.
  window_->devicePanel()->setArchivePath(err.isEmpty() ? path : QString());
  return err;
}

QList<QDockWidget*> CalibrationWorkbench::docks() const {
  return {panelDock_, plotsDock_, resultsDock_, archiveDock_, noiseDock_, verificationDock_};
}

void CalibrationWorkbench::createDocks() {
  panelDock_ = newDock(window_, panel_, tr("Calibration"), "calibrationDock");
  plotsDock_ = newDock(window_, convergence_, tr("Convergence"), "convergenceDock");
  resultsDock_ = newDock(window_, results_, tr("Results"), "resultsDock");
  archiveDock_ = newDock(window_, browser_, tr("Archive"), "archiveDock");
  noiseDock_ = newDock(window_, allan_, tr("Noise"), "noiseDock");
  verificationDock_ = newDock(window_, verification_, tr("Verification"), "verificationDock");
  // As many tabs in each area as their labels fit whole at the first-start
  // size (1280 wide): what is set up and looked up (the calibration panel,
  // the archive, verification) with the path editor, the run watched (the
  // plots, results) with the gimbal view, the noise with the observability
  // and the device. Tabified straight away: added side by side first, their
  // minimum heights would add up and grow the window.
  QDockWidget* anchor = parts_.pathEditorDock;
  for (QDockWidget* d : {panelDock_, archiveDock_, verificationDock_}) {
    window_->tabifyDockWidget(anchor, d);
    anchor = d;
  }
  parts_.pathEditorDock->raise();
  anchor = parts_.gimbalDock;
  for (QDockWidget* d : {plotsDock_, resultsDock_}) {
    window_->tabifyDockWidget(anchor, d);
    anchor = d;
  }
  parts_.gimbalDock->raise();
  window_->tabifyDockWidget(parts_.observabilityDock, noiseDock_);
  parts_.observabilityDock->raise();

  parts_.startCalibration->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  parts_.startCalibration->setToolTip(
      tr("Run the calibration with the settings of the Calibration panel (Ctrl+R)"));
  cancelAction_ = new QAction(tr("&Cancel calibration"), window_);
  cancelAction_->setObjectName(QStringLiteral("actionCancelCalibration"));
  cancelAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
  cancelAction_->setEnabled(false);
  parts_.sessionMenu->addAction(cancelAction_);
  for (QDockWidget* d : docks()) parts_.viewMenu->insertAction(parts_.viewMenuAnchor, d->toggleViewAction());
  parts_.exportReport->setToolTip(tr("The acceptance report of the results shown"));
  connect(parts_.exportReport, &QAction::triggered, results_, &ResultsView::exportReport);
  // Available when the results' own report is: a complete run shown.
  auto followReport = [this] { parts_.exportReport->setEnabled(results_->reportAction()->isEnabled()); };
  followReport();
  connect(results_->reportAction(), &QAction::changed, parts_.exportReport, followReport);
}

void CalibrationWorkbench::connectParts() {
  connect(panel_, &CalibrationPanel::runRequested, this, &CalibrationWorkbench::run);
  connect(panel_, &CalibrationPanel::cancelRequested, this, &CalibrationWorkbench::cancel);
  connect(parts_.startCalibration, &QAction::triggered, this, &CalibrationWorkbench::run);
  connect(cancelAction_, &QAction::triggered, this, &CalibrationWorkbench::cancel);

  connect(controller_, &CalibrationController::started, this, [this] {
    setRunning(true);
    plotsDock_->raise();
  });
  connect(controller_, &CalibrationController::stageChanged, panel_, &CalibrationPanel::showStage);
  connect(controller_, &CalibrationController::progressChanged, panel_, &CalibrationPanel::showProgress);
  connect(controller_, &CalibrationController::historyReset, convergence_, &ConvergenceView::clear);
  connect(controller_, &CalibrationController::historyAppended, convergence_, &ConvergenceView::append);
  connect(controller_, &CalibrationController::finished, this, &CalibrationWorkbench::showOutcome);
  connect(controller_, &CalibrationController::archiveError, this,
          [this](const QString& message) { window_->dialogs()->error(window_, tr("Archive"), message); });
  connect(browser_, &ArchiveBrowser::sessionOpened, this, &CalibrationWorkbench::showArchived);
  connect(browser_, &ArchiveBrowser::archiveRequested, this, [this](const QString& location) {
    const QString previous = archive_->isOpen() ? archive_->path() : QString();
    const QString err = openArchive(location);
    if (err.isEmpty()) {
      QSettings().setValue(QStringLiteral("archive/path"), location);  // the next start opens it too
      window_->statusBar()->showMessage(tr("Archive: %1").arg(location), 5000);
      return;
    }
    window_->dialogs()->error(window_, tr("Archive"), err);
    if (!previous.isEmpty() && previous != location) openArchive(previous);
    browser_->refresh();
  });
  connect(results_, &ResultsView::activated, this, [this](qint64 id) {
    browser_->refresh();
    window_->statusBar()->showMessage(tr("Session %1 is now the unit's active parameter set").arg(id), 5000);
  });
  connect(window_->logLoader(), &LogLoader::loaded, this, [this] {
    verification_->setLog(window_->logLoader()->fileName(), window_->logLoader()->import());
    updateLogSource();
    analyseLogNoise();
  });
  connect(verifier_, &VerificationController::finished, this, [this](const VerificationOutcome& o) {
    if (o.verificationId) browser_->refresh();  // its Verified column
  });
  DevicePanel* device = window_->devicePanel();
  connect(device, &DevicePanel::sessionStateChanged, this, &CalibrationWorkbench::updateDeviceSource);
  connect(device, &DevicePanel::sessionFinished, this, &CalibrationWorkbench::showDeviceSession);
  connect(device, &DevicePanel::sessionProgress, this, [this](const device::DeviceSessionProgress& p) {
    if (!deviceRun_) return;
    // Done when the path is: the share of it the data have reached.
    CalibrationProgress c = p.calibration;
    c.fraction = p.endS > 0.0 ? std::clamp(p.dataTimeS / p.endS, 0.0, 1.0) : 0.0;
    c.data_time_s = p.dataTimeS;
    const double elapsed = deviceClock_.elapsed() / 1000.0;
    panel_->showProgress(c, elapsed, remainingS(c.fraction, elapsed));
  });
  connect(noise_, &NoiseAnalysis::finished, this, [this](std::shared_ptr<const NoiseIdentification> id) {
    allan_->setIdentification(QFileInfo(window_->logLoader()->fileName()).fileName(), id);
    panel_->setNoiseIdentification(std::move(id));
  });
}

void CalibrationWorkbench::analyseLogNoise() {
  const auto& log = window_->currentLog();
  if (log) {
    allan_->showAnalysing(QFileInfo(window_->logLoader()->fileName()).fileName());
    panel_->setNoiseIdentification(nullptr, true);
  }
  // The calibrator's own test of gimbal motion, so the panel shows what a run will find.
  noise_->analyse(log, panel_->settings().static_rate_threshold_rad_s);
}

void CalibrationWorkbench::updateLogSource() {
  const auto& log = window_->currentLog();
  if (!log) {
    panel_->setLogDescription(QString(), QString());
    return;
  }
  const double span = log->samples.empty() ? 0.0 : log->samples.back().t_s - log->samples.front().t_s;
  panel_->setLogDescription(tr("%1 (%2 Hz, %3 s)")
                                .arg(QFileInfo(window_->logLoader()->fileName()).fileName())
                                .arg(log->header.rate_hz, 0, 'g', 6)
                                .arg(span, 0, 'f', 0),
                            QString::fromStdString(log->header.unit_serial));
}

void CalibrationWorkbench::setRunning(bool running) {
  panel_->setRunning(running);
  parts_.startCalibration->setEnabled(!running);
  cancelAction_->setEnabled(running);
}

bool CalibrationWorkbench::run() {
  if (controller_->isRunning() || deviceRun_) return false;
  if (panel_->source() == db::SessionSource::Device) return startDeviceSession();
  CalibrationJob job;
  job.source = panel_->source();
  job.settings = panel_->runSettings();
  job.unitSerial = panel_->unitSerial().isEmpty() ? QStringLiteral("unknown") : panel_->unitSerial();
  job.operatorName = panel_->operatorName();
  job.notes = panel_->notes();
  job.path = window_->pathModel()->path();
  if (job.source == db::SessionSource::Simulation) {
    Scenario sc = panel_->scenario();
    sc.path = job.path;
    sc.duration_s = job.path.end_s;
    for (const PathProblem& p : validate(sc.path, default_gimbal_limits(), sc.duration_s)) {
      window_->dialogs()->error(window_, tr("Cannot simulate this path"), QString::fromStdString(p.message));
      return false;
    }
    sc.unit_serial = job.unitSerial.toStdString();
    job.scenario = sc;
  } else if (job.source == db::SessionSource::Log) {
    job.log = window_->currentLog();
    job.logPath = window_->logLoader()->fileName();
  }
  const ChosenLimits& limits = panel_->limitsChooser()->limits();
  controller_->setLimits(limits.limits, limits.json, limits.name);
  controller_->setStand(savedStation());
  QString error;
  if (!controller_->start(job, &error)) {
    window_->dialogs()->error(window_, tr("Cannot start the calibration"), error);
    return false;
  }
  convergence_->setTruth(job.scenario ? std::optional<ImuErrors>(job.scenario->truth) : std::nullopt);
  convergence_->setTemperature({}, nullptr);
  runLog_ = job.log;
  results_->clear();
  return true;
}

bool CalibrationWorkbench::startDeviceSession() {
  DevicePanel* device = window_->devicePanel();
  if (!device->session() || device->session()->state() != device::DeviceSession::State::Identified) {
    window_->dialogs()->error(window_, tr("Cannot start the calibration"),
                              tr("No unit is ready in the Device dock: connect to one first."));
    return false;
  }
  deviceRun_ = true;
  deviceClock_.start();
  setRunning(true);
  convergence_->clear();
  results_->clear();
  device->startSession();
  return true;
}

void CalibrationWorkbench::cancel() {
  if (deviceRun_)
    window_->devicePanel()->stopSession();
  else
    controller_->cancel();
}

void CalibrationWorkbench::showOutcome(const CalibrationOutcome& o) {
  setRunning(false);
  convergence_->refreshNow();
  const QString text =
      finishedText(o.state, o.acceptance.passed,
                   o.state == db::SessionState::Aborted ? QString() : QString::fromStdString(o.result->error),
                   o.sessionId);
  panel_->showFinished(text, o.state == db::SessionState::Complete);
  window_->statusBar()->showMessage(text, 8000);
  convergence_->setTemperature(o.result ? o.result->temperature : SessionTemperature{},
                               runLog_ ? &runLog_->samples : nullptr);
  runLog_.reset();
  if (o.state != db::SessionState::Failed) {
    results_->setOutcome(o);
    verification_->setResults(o);
    if (o.state == db::SessionState::Complete) resultsDock_->raise();
  }
  browser_->refresh();
}

void CalibrationWorkbench::showArchived(const CalibrationOutcome& o) {
  convergence_->setTruth(o.truth);
  convergence_->setHistory(o.result->history);
  // The archive keeps the summary, not the samples.
  convergence_->setTemperature(o.result->temperature, nullptr);
  results_->setOutcome(o);
  verification_->setResults(o);
  resultsDock_->raise();
}

void CalibrationWorkbench::showDeviceSession() {
  using State = device::DeviceSession::State;
  const device::DeviceSession& s = *window_->devicePanel()->session();
  // Read back from the archive as the browser would, when the session went into the one open here.
  const bool here =
      s.archiveSessionId() && archive_->isOpen() && archive_->path() == s.settings().archivePath;
  if (s.state() == State::Complete && here)
    if (const auto o = outcomeFromArchive(*archive_, *s.archiveSessionId())) showArchived(*o);
  if (here) browser_->refresh();
  if (deviceRun_) {
    deviceRun_ = false;
    setRunning(false);
    const db::SessionState state = s.state() == State::Complete  ? db::SessionState::Complete
                                   : s.state() == State::Aborted ? db::SessionState::Aborted
                                                                 : db::SessionState::Failed;
    const QString text = finishedText(state, s.acceptance().passed, s.endReason(), s.archiveSessionId());
    panel_->showFinished(text, state == db::SessionState::Complete);
    window_->statusBar()->showMessage(text, 8000);
  }
  updateDeviceSource();
}

void CalibrationWorkbench::updateDeviceSource() {
  if (deviceRun_) return;  // the panel's session keeps its source until it ends
  const device::DeviceSession* s = window_->devicePanel()->session();
  const bool ready = s && s->state() == device::DeviceSession::State::Identified && s->identity();
  panel_->setDeviceDescription(ready ? identityText(*s->identity()) : QString());
}

}  // namespace rinscal::ui
