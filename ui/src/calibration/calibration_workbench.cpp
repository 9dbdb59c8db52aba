#include "rinscal/ui/calibration/calibration_workbench.h"

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QThread>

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

namespace rinscal::ui {

CalibrationWorkbench::CalibrationWorkbench(MainWindow* window, const QString& archivePath)
    : QObject(window), window_(window), archive_(std::make_unique<db::Archive>()) {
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
  noiseDock_ = newDock(window_, allan_, tr("Noise (Allan deviation)"), "noiseDock");
  verificationDock_ = newDock(window_, verification_, tr("Verification"), "verificationDock");
  // Beside the panels of the window: the calibration panel with the path
  // editor, the plots, results and archive with the gimbal view.
  auto* editor = window_->findChild<QDockWidget*>(QStringLiteral("pathEditorDock"));
  auto* gimbal = window_->findChild<QDockWidget*>(QStringLiteral("gimbalDock"));
  // Tabified straight away: added side by side first, their minimum heights
  // would add up and grow the window.
  if (editor) {
    window_->tabifyDockWidget(editor, panelDock_);
    editor->raise();
  } else {
    window_->addDockWidget(Qt::LeftDockWidgetArea, panelDock_);
  }
  QDockWidget* anchor = gimbal;
  for (QDockWidget* d : {plotsDock_, resultsDock_, archiveDock_, noiseDock_, verificationDock_}) {
    if (anchor)
      window_->tabifyDockWidget(anchor, d);
    else
      window_->addDockWidget(Qt::RightDockWidgetArea, d);
    anchor = d;
  }
  if (gimbal) gimbal->raise();

  runAction_ = window_->findChild<QAction*>(QStringLiteral("actionStartCalibration"));
  if (!runAction_) runAction_ = new QAction(tr("&Start calibration"), window_);
  runAction_->setEnabled(true);
  runAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  runAction_->setToolTip(tr("Run the calibration with the settings of the Calibration panel (Ctrl+R)"));
  cancelAction_ = new QAction(tr("&Cancel calibration"), window_);
  cancelAction_->setObjectName(QStringLiteral("actionCancelCalibration"));
  cancelAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
  cancelAction_->setEnabled(false);
  if (auto* session = window_->findChild<QMenu*>(QStringLiteral("menuSession")))
    session->addAction(cancelAction_);
  if (auto* view = window_->findChild<QMenu*>(QStringLiteral("menuView"))) {
    QAction* before = view->actions().value(3);  // after the three panels of the window
    for (QDockWidget* d : docks()) view->insertAction(before, d->toggleViewAction());
  }
  if (auto* report = window_->findChild<QAction*>(QStringLiteral("actionExportReport"))) {
    report->setToolTip(tr("The acceptance report of the results shown"));
    connect(report, &QAction::triggered, results_, &ResultsView::exportReport);
  }
}

void CalibrationWorkbench::connectParts() {
  connect(panel_, &CalibrationPanel::runRequested, this, &CalibrationWorkbench::run);
  connect(panel_, &CalibrationPanel::cancelRequested, this, &CalibrationWorkbench::cancel);
  connect(runAction_, &QAction::triggered, this, &CalibrationWorkbench::run);
  connect(cancelAction_, &QAction::triggered, this, &CalibrationWorkbench::cancel);

  connect(controller_, &CalibrationController::started, this, [this] {
    panel_->setRunning(true);
    runAction_->setEnabled(false);
    cancelAction_->setEnabled(true);
    plotsDock_->raise();
  });
  connect(controller_, &CalibrationController::stageChanged, panel_, &CalibrationPanel::showStage);
  connect(controller_, &CalibrationController::progressChanged, panel_, &CalibrationPanel::showProgress);
  connect(controller_, &CalibrationController::historyReset, convergence_, &ConvergenceView::clear);
  connect(controller_, &CalibrationController::historyAppended, convergence_, &ConvergenceView::append);
  connect(controller_, &CalibrationController::finished, this, &CalibrationWorkbench::showOutcome);
  connect(controller_, &CalibrationController::archiveError, this,
          [this](const QString& message) { window_->dialogs()->error(window_, tr("Archive"), message); });
  connect(browser_, &ArchiveBrowser::sessionOpened, this, [this](const CalibrationOutcome& o) {
    convergence_->setTruth(o.truth);
    convergence_->setHistory(o.result->history);
    results_->setOutcome(o);
    verification_->setResults(o);
    resultsDock_->raise();
  });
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

bool CalibrationWorkbench::run() {
  if (controller_->isRunning()) return false;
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
  QString error;
  if (!controller_->start(job, &error)) {
    window_->dialogs()->error(window_, tr("Cannot start the calibration"), error);
    return false;
  }
  convergence_->setTruth(job.scenario ? std::optional<ImuErrors>(job.scenario->truth) : std::nullopt);
  results_->clear();
  return true;
}

void CalibrationWorkbench::cancel() { controller_->cancel(); }

void CalibrationWorkbench::showOutcome(const CalibrationOutcome& o) {
  panel_->setRunning(false);
  runAction_->setEnabled(true);
  cancelAction_->setEnabled(false);
  convergence_->refreshNow();
  QString text;
  switch (o.state) {
    case db::SessionState::Complete:
      text = o.acceptance.passed ? tr("Complete \u00b7 accepted") : tr("Complete \u00b7 rejected");
      break;
    case db::SessionState::Aborted:
      text = tr("Cancelled \u00b7 archived as aborted");
      break;
    default:
      text = tr("Failed: %1").arg(QString::fromStdString(o.result->error));
      break;
  }
  if (o.sessionId) text += tr(" \u00b7 session %1").arg(*o.sessionId);
  panel_->showFinished(text, o.state == db::SessionState::Complete);
  window_->statusBar()->showMessage(text, 8000);
  if (o.state != db::SessionState::Failed) {
    results_->setOutcome(o);
    verification_->setResults(o);
    if (o.state == db::SessionState::Complete) resultsDock_->raise();
  }
  browser_->refresh();
}

}  // namespace rinscal::ui
