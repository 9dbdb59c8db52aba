#include "rinscal/ui/window/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>

#include "rinscal/math/units.h"
#include "rinscal/report/language.h"
#include "rinscal/report/library_versions.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/log_loader.h"
#include "rinscal/ui/device/device_panel.h"
#include "rinscal/ui/gimbal/gimbal_view.h"
#include "rinscal/ui/gimbal/playback_controller.h"
#include "rinscal/ui/import/import_dialog.h"
#include "rinscal/ui/path/observability_panel.h"
#include "rinscal/ui/path/path_design_dialog.h"
#include "rinscal/ui/path/path_editor.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/recent_files.h"
#include "rinscal/ui/window/station_dialog.h"
#include "rinscal/version.h"

namespace rinscal::ui {

namespace {

constexpr int kLayoutVersion = 3;
constexpr int kMaxRecent = 8;
const char* kRecentKey = "recentFiles";
const char* kLanguageKey = "language";
const char* kPathFilter =
    QT_TRANSLATE_NOOP("rinscal::ui::MainWindow", "Rotation paths (*.json);;All files (*)");
const char* kLogFilter =
    QT_TRANSLATE_NOOP("rinscal::ui::MainWindow", "IMU logs (*.rlog *.csv);;All files (*)");

QIcon icon(const char* name) { return QIcon(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name))); }

QAction* action(QObject* parent, const char* objectName, const QString& text, const QKeySequence& key = {},
                const char* iconName = nullptr) {
  auto* a = new QAction(text, parent);
  a->setObjectName(QLatin1String(objectName));
  if (!key.isEmpty()) a->setShortcut(key);
  if (iconName) a->setIcon(icon(iconName));
  const QString plain = QString(text).remove(QLatin1Char('&')).remove(QStringLiteral("..."));
  a->setToolTip(key.isEmpty() ? plain
                              : QStringLiteral("%1 (%2)").arg(plain, key.toString(QKeySequence::NativeText)));
  return a;
}

// A path file is JSON (starts with '{'); logs are binary .rlog or CSV text.
bool looksLikePath(const QString& fileName) {
  QFile f(fileName);
  if (!f.open(QIODevice::ReadOnly)) return fileName.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive);
  const QByteArray head = f.read(64).trimmed();
  return head.startsWith('{');
}

}  // namespace

MainWindow::MainWindow(QWidget* parent, std::unique_ptr<DialogProvider> dialogs)
    : QMainWindow(parent), dialogs_(std::move(dialogs)) {
  if (!dialogs_) dialogs_ = std::make_unique<QtDialogProvider>();
  setObjectName(QStringLiteral("MainWindow"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/rinscal.svg")));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
  resize(1280, 800);

  model_ = new PathTableModel(this);
  loader_ = new LogLoader(this);
  createPanels();
  createActions();
  createMenus();
  createStatusBar();
  connectPanels();
  calibration_ = new CalibrationWorkbench(
      this, {editorDock_, gimbalDock_, observabilityDock_, startCalibrationAction_, exportReportAction_,
             sessionMenu_, viewMenu_, toolbar_->toggleViewAction()});
  defaultState_ = saveState(kLayoutVersion);
  sizeDocksOnShow_ = !restoreLayout();
  rebuildRecentMenu();
  updateTitle();
  updateSource();
  // Initial pose and analysis of the default path (Table 2).
  gimbal_->controller()->setPath(model_->path());
  observability_->setPath(model_->path());
}

MainWindow::~MainWindow() = default;

QDockWidget* newDock(QMainWindow* window, QWidget* content, const QString& title, const char* objectName) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(QLatin1String(objectName));
  d->setWidget(content);
  d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                 QDockWidget::DockWidgetClosable);
  return d;
}

void MainWindow::createPanels() {
  editor_ = new PathEditor(model_, this);
  observability_ = new ObservabilityPanel(this);
  observability_->runner()->setSite(default_scenario().site);
  gimbal_ = new GimbalPanel(this);
  device_ = new DevicePanel(dialogs_.get(), this);

  editorDock_ = newDock(this, editor_, tr("Rotation path"), "pathEditorDock");
  observabilityDock_ = newDock(this, observability_, tr("Observability"), "observabilityDock");
  gimbalDock_ = newDock(this, gimbal_, tr("Gimbal view"), "gimbalDock");
  deviceDock_ = newDock(this, device_, tr("Device"), "deviceDock");
  // No central widget: every panel is a dock, so any layout can be made and saved.
  setCentralWidget(nullptr);
  addDockWidget(Qt::LeftDockWidgetArea, editorDock_);
  addDockWidget(Qt::RightDockWidgetArea, gimbalDock_);
  splitDockWidget(gimbalDock_, observabilityDock_, Qt::Horizontal);
  tabifyDockWidget(observabilityDock_, deviceDock_);
  observabilityDock_->raise();
}

void MainWindow::createActions() {
  newSessionAction_ =
      action(this, "actionNewSession", tr("&New session"), QKeySequence(Qt::CTRL | Qt::Key_N), "new");
  openLogAction_ =
      action(this, "actionOpenLog", tr("Open &log..."), QKeySequence(Qt::CTRL | Qt::Key_O), "open-log");
  importLogAction_ =
      action(this, "actionImportLog", tr("&Import log..."), QKeySequence(Qt::CTRL | Qt::Key_I));
  importLogAction_->setToolTip(tr("Open a log in a unit's own layout through an import profile (Ctrl+I)"));
  openPathAction_ = action(this, "actionOpenPath", tr("Open &path..."),
                           QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), "open-path");
  savePathAction_ =
      action(this, "actionSavePath", tr("&Save path"), QKeySequence(Qt::CTRL | Qt::Key_S), "save");
  savePathAsAction_ = action(this, "actionSavePathAs", tr("Save path &as..."),
                             QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  table2Action_ = action(this, "actionNewFromTable2", tr("New path from &Table 2"),
                         QKeySequence(Qt::CTRL | Qt::Key_T), "table2");
  exportReportAction_ = action(this, "actionExportReport", tr("&Export report..."),
                               QKeySequence(Qt::CTRL | Qt::Key_E), "report");
  quitAction_ = action(this, "actionQuit", tr("&Quit"), QKeySequence(Qt::CTRL | Qt::Key_Q));
  // Spelled out (not QKeySequence::Undo): some platform themes (offscreen among them) map standard keys to
  // nothing.
  undoAction_ = model_->undoStack()->createUndoAction(this, tr("&Undo"));
  undoAction_->setObjectName(QStringLiteral("actionUndo"));
  undoAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  undoAction_->setIcon(icon("undo"));
  redoAction_ = model_->undoStack()->createRedoAction(this, tr("&Redo"));
  redoAction_->setObjectName(QStringLiteral("actionRedo"));
  redoAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
  redoAction_->setIcon(icon("redo"));
  playAction_ = action(this, "actionPlayPause", tr("&Play / pause path"), QKeySequence(Qt::Key_F5), "play");
  resetLayoutAction_ = action(this, "actionResetLayout", tr("&Reset layout"));

  connect(newSessionAction_, &QAction::triggered, this, &MainWindow::newSession);
  connect(openLogAction_, &QAction::triggered, this, &MainWindow::promptOpenLog);
  connect(importLogAction_, &QAction::triggered, this, &MainWindow::promptImportLog);
  connect(openPathAction_, &QAction::triggered, this, &MainWindow::promptOpenPath);
  connect(savePathAction_, &QAction::triggered, this, &MainWindow::savePath);
  connect(savePathAsAction_, &QAction::triggered, this, &MainWindow::savePathAs);
  connect(table2Action_, &QAction::triggered, this, &MainWindow::newPathFromTable2);
  connect(quitAction_, &QAction::triggered, this, &QWidget::close);
  connect(playAction_, &QAction::triggered, gimbal_->controller(), &PlaybackController::togglePlay);
  connect(resetLayoutAction_, &QAction::triggered, this,
          [this] { restoreState(defaultState_, kLayoutVersion); });

  toolbar_ = addToolBar(tr("Main toolbar"));
  toolbar_->setObjectName(QStringLiteral("mainToolBar"));
  toolbar_->setIconSize(QSize(22, 22));
  toolbar_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar_->addAction(newSessionAction_);
  toolbar_->addAction(openLogAction_);
  toolbar_->addAction(openPathAction_);
  toolbar_->addAction(savePathAction_);
  toolbar_->addSeparator();
  toolbar_->addAction(undoAction_);
  toolbar_->addAction(redoAction_);
  toolbar_->addSeparator();
  toolbar_->addAction(table2Action_);
  toolbar_->addAction(playAction_);
  for (QAction* a : {undoAction_, redoAction_, table2Action_})
    if (QWidget* w = toolbar_->widgetForAction(a))
      static_cast<QToolButton*>(w)->setToolButtonStyle(Qt::ToolButtonIconOnly);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName(QStringLiteral("menuFile"));
  file->addAction(newSessionAction_);
  file->addAction(openLogAction_);
  file->addAction(importLogAction_);
  file->addAction(openPathAction_);
  file->addAction(savePathAction_);
  file->addAction(savePathAsAction_);
  recentMenu_ = file->addMenu(tr("&Recent files"));
  recentMenu_->setObjectName(QStringLiteral("menuRecent"));
  file->addSeparator();
  file->addAction(exportReportAction_);
  file->addSeparator();
  file->addAction(quitAction_);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName(QStringLiteral("menuEdit"));
  edit->addAction(undoAction_);
  edit->addAction(redoAction_);
  edit->addSeparator();
  for (QAction* a : editor_->stepActions()) edit->addAction(a);

  QMenu* pathMenu = menuBar()->addMenu(tr("&Path"));
  pathMenu->setObjectName(QStringLiteral("menuPath"));
  QAction* design = pathMenu->addAction(tr("&Design..."));
  design->setObjectName(QStringLiteral("actionDesignPath"));
  design->setToolTip(tr("Search for a shorter path that still meets the acceptance limits"));
  connect(design, &QAction::triggered, this, &MainWindow::designPath);

  sessionMenu_ = menuBar()->addMenu(tr("&Session"));
  sessionMenu_->setObjectName(QStringLiteral("menuSession"));
  sessionMenu_->addAction(table2Action_);
  sessionMenu_->addAction(playAction_);
  startCalibrationAction_ = sessionMenu_->addAction(icon("calibrate"), tr("&Start calibration"));
  startCalibrationAction_->setObjectName(QStringLiteral("actionStartCalibration"));
  QAction* station = sessionMenu_->addAction(tr("S&tation settings..."));
  station->setObjectName(QStringLiteral("actionStationSettings"));
  station->setToolTip(tr("The gimbal or turntable of this station and its calibration certificate"));
  connect(station, &QAction::triggered, this, &MainWindow::editStation);

  QMenu* device = menuBar()->addMenu(tr("&Device"));
  device->setObjectName(QStringLiteral("menuDevice"));
  QAction* connectDevice = device->addAction(tr("&Connect to RINS..."));
  connectDevice->setObjectName(QStringLiteral("actionConnectDevice"));
  connectDevice->setToolTip(tr("Show the device panel: connect over TCP or a serial line, start a session"));
  connect(connectDevice, &QAction::triggered, this, [this] {
    deviceDock_->show();
    deviceDock_->raise();
    device_->endpointEdit()->setFocus();
  });

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  viewMenu_->setObjectName(QStringLiteral("menuView"));
  for (QDockWidget* d : {editorDock_, gimbalDock_, observabilityDock_, deviceDock_})
    viewMenu_->addAction(d->toggleViewAction());
  viewMenu_->addAction(toolbar_->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(resetLayoutAction_);
  QMenu* language = viewMenu_->addMenu(tr("&Language"));
  language->setObjectName(QStringLiteral("menuLanguage"));
  auto* languages = new QActionGroup(language);
  const QString current = windowLanguage();
  for (const QString& l : report::languages()) {
    QAction* a = language->addAction(report::languageName(l));
    a->setObjectName(QStringLiteral("actionLanguage_") + l);
    a->setCheckable(true);
    a->setChecked(l == current);
    languages->addAction(a);
    connect(a, &QAction::triggered, this, [this, l] { chooseLanguage(l); });
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->setObjectName(QStringLiteral("menuHelp"));
  QAction* shortcuts = help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts);
  shortcuts->setObjectName(QStringLiteral("actionShortcuts"));
  shortcuts->setShortcut(QKeySequence(Qt::Key_F1));
  QAction* about = help->addAction(tr("&About RINScal"), this, &MainWindow::showAbout);
  about->setObjectName(QStringLiteral("actionAbout"));
}

void MainWindow::createStatusBar() {
  sourceLabel_ = new QLabel(this);
  sourceLabel_->setObjectName(QStringLiteral("sourceLabel"));
  unitLabel_ = new QLabel(this);
  unitLabel_->setObjectName(QStringLiteral("unitLabel"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("loadProgress"));
  progress_->setRange(0, 0);  // busy: read_log() reports no progress (log_loader.h)
  progress_->setMaximumWidth(160);
  progress_->setMaximumHeight(16);
  progress_->hide();
  cancelLoad_ = new QToolButton(this);
  cancelLoad_->setObjectName(QStringLiteral("cancelLoadButton"));
  cancelLoad_->setText(tr("Cancel"));
  cancelLoad_->setToolTip(tr("Stop waiting for this log (Esc)"));
  cancelLoad_->setShortcut(QKeySequence(Qt::Key_Escape));
  cancelLoad_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancelLoad_);
  statusBar()->addPermanentWidget(sourceLabel_);
  statusBar()->addPermanentWidget(unitLabel_);
  connect(cancelLoad_, &QToolButton::clicked, loader_, &LogLoader::cancel);
  statusBar()->showMessage(tr("Ready"), 3000);
}

void MainWindow::connectPanels() {
  // Live sessions: the path being edited is the one a session runs; the
  // gimbal view follows the encoders while a session records.
  device_->setPath(model_->path());
  connect(model_, &PathTableModel::pathChanged, device_, [this] { device_->setPath(model_->path()); });
  connect(device_, &DevicePanel::sessionStarted, gimbal_->controller(), &PlaybackController::pause);
  connect(device_, &DevicePanel::gimbalAngles, gimbal_->view(), &GimbalView::setGimbalAngles);
  connect(model_, &PathTableModel::pathChanged, this, [this] {
    gimbal_->controller()->setPath(model_->path());
    observability_->setPath(model_->path());
    updateTitle();
  });
  connect(model_->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  // Table and view in step: a step selected in the table shows the attitude
  // after it; playback selects the step it is in.
  connect(editor_, &PathEditor::stepSelected, gimbal_->controller(), &PlaybackController::seekToStep);
  connect(gimbal_->controller(), &PlaybackController::stepChanged, editor_, &PathEditor::selectStep);
  connect(gimbal_->controller(), &PlaybackController::playingChanged, this,
          [this](bool playing) { playAction_->setIcon(icon(playing ? "pause" : "play")); });

  connect(loader_, &LogLoader::started, this, [this](const QString& f) {
    progress_->show();
    cancelLoad_->show();
    statusBar()->showMessage(tr("Reading %1...").arg(QFileInfo(f).fileName()));
  });
  auto done = [this] {
    progress_->hide();
    cancelLoad_->hide();
  };
  connect(
      loader_, &LogLoader::loaded, this, [this, done](const QString& f, std::shared_ptr<const ImuLog> log) {
        done();
        log_ = std::move(log);
        logFile_ = f;
        addRecentFile(f);
        updateSource();
        observability_->runner()->setSite(log_->header.site);
        observability_->setPath(model_->path());
        statusBar()->showMessage(tr("Read %1: %n sample(s)", nullptr, static_cast<int>(log_->samples.size()))
                                     .arg(QFileInfo(f).fileName()),
                                 5000);
      });
  connect(loader_, &LogLoader::failed, this, [this, done](const QString&, const QString& message) {
    done();
    statusBar()->clearMessage();
    dialogs_->error(this, tr("Cannot open log"), message);
  });
  connect(loader_, &LogLoader::cancelled, this, [this, done](const QString& f) {
    done();
    statusBar()->showMessage(tr("Reading %1 cancelled").arg(QFileInfo(f).fileName()), 5000);
  });
}

void MainWindow::updateTitle() {
  const QString name =
      pathFile_.isEmpty() ? QString::fromStdString(model_->path().name) : QFileInfo(pathFile_).fileName();
  setWindowTitle(tr("%1[*] — RINScal").arg(name.isEmpty() ? tr("untitled path") : name));
  setWindowModified(!model_->undoStack()->isClean());
}

void MainWindow::updateSource() {
  if (!log_) {
    sourceLabel_->setText(tr("Source: none (path preview)"));
    unitLabel_->setText(tr("Unit: —"));
    return;
  }
  const auto& h = log_->header;
  const double span = log_->samples.empty() ? 0.0 : log_->samples.back().t_s - log_->samples.front().t_s;
  sourceLabel_->setText(tr("Source: %1 (%2 Hz, %3 s)")
                            .arg(QFileInfo(logFile_).fileName())
                            .arg(h.rate_hz, 0, 'g', 6)
                            .arg(span, 0, 'f', 1));
  sourceLabel_->setToolTip(logFile_);
  unitLabel_->setText(
      tr("Unit: %1").arg(h.unit_serial.empty() ? tr("unknown") : QString::fromStdString(h.unit_serial)));
}

bool MainWindow::confirmDiscardPath() {
  if (model_->undoStack()->isClean()) return true;
  return dialogs_->question(this, tr("Unsaved rotation path"),
                            tr("The rotation path has unsaved changes. Discard them?")) == QMessageBox::Yes;
}

void MainWindow::newSession() {
  if (!confirmDiscardPath()) return;
  loader_->cancel();
  log_.reset();
  logFile_.clear();
  pathFile_.clear();
  model_->resetPath(table2_path());
  observability_->runner()->setSite(default_scenario().site);
  observability_->setPath(model_->path());
  gimbal_->controller()->pause();
  gimbal_->controller()->seek(0.0);
  updateSource();
  updateTitle();
}

void MainWindow::newPathFromTable2() {
  if (!confirmDiscardPath()) return;
  pathFile_.clear();
  model_->resetPath(table2_path());
  updateTitle();
}

void MainWindow::promptOpenLog() {
  const QString f = dialogs_->openFileName(this, tr("Open IMU log"), QString(), tr(kLogFilter));
  if (!f.isEmpty()) openLogFile(f);
}

void MainWindow::promptImportLog() {
  const QString f = dialogs_->openFileName(this, tr("Import log"), QString(), tr("All files (*)"));
  if (!f.isEmpty()) importLogFile(f);
}

void MainWindow::promptOpenPath() {
  if (!confirmDiscardPath()) return;
  const QString f = dialogs_->openFileName(this, tr("Open rotation path"), QString(), tr(kPathFilter));
  if (!f.isEmpty()) openPathFile(f);
}

QString windowLanguage() {
  const QString chosen = QSettings().value(QLatin1String(kLanguageKey)).toString();
  return report::languages().contains(chosen) ? chosen : report::languageFor(QLocale::system());
}

// The translators are installed before the first widget is built (app/gui),
// so the new language takes at the next start.
void MainWindow::chooseLanguage(const QString& language) {
  if (language == windowLanguage()) return;
  QSettings().setValue(QLatin1String(kLanguageKey), language);
  dialogs_->information(this, tr("Language"),
                        tr("RINScal speaks %1 from its next start.").arg(report::languageName(language)));
}

void MainWindow::openFile(const QString& fileName) {
  if (looksLikePath(fileName)) {
    if (confirmDiscardPath()) openPathFile(fileName);
    return;
  }
  LogKind kind = LogKind::Native;  // one that cannot be read: the loader says why
  try {
    kind = detect_log_kind(QFile::encodeName(fileName).toStdString());
  } catch (const LogError&) {
    // kind stays Native: the loader's message names the file and why
  }
  if (kind == LogKind::Native || kind == LogKind::ImuCsv)
    openLogFile(fileName);
  else
    importLogFile(fileName);
}

void MainWindow::openPathFile(const QString& fileName) {
  try {
    const RotationPath p = load_path(QFile::encodeName(fileName).toStdString());
    pathFile_ = fileName;
    model_->resetPath(p);
    addRecentFile(fileName);
    updateTitle();
    statusBar()->showMessage(tr("Opened path %1").arg(QFileInfo(fileName).fileName()), 5000);
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot open rotation path"), QString::fromStdString(e.what()));
  }
}

void MainWindow::openLogFile(const QString& fileName) { loader_->load(fileName); }

ImportDialog* MainWindow::importLogFile(const QString& fileName) {
  auto* d = new ImportDialog(fileName, dialogs_.get(), this);
  d->setAttribute(Qt::WA_DeleteOnClose);
  // On OK the log is read as a native one is, through the same loader, with the dialog's import.
  connect(d, &QDialog::accepted, this, [this, d] {
    if (d->logImport()) loader_->load(d->logFile(), *d->logImport());
  });
  d->open();
  return d;
}

bool MainWindow::savePath() {
  if (pathFile_.isEmpty()) return savePathAs();
  try {
    save_path(model_->path(), QFile::encodeName(pathFile_).toStdString());
  } catch (const std::exception& e) {
    dialogs_->error(this, tr("Cannot save rotation path"), QString::fromStdString(e.what()));
    return false;
  }
  model_->undoStack()->setClean();
  addRecentFile(pathFile_);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(pathFile_).fileName()), 5000);
  return true;
}

bool MainWindow::savePathAs() {
  QString f = dialogs_->saveFileName(this, tr("Save rotation path"), pathFile_, tr(kPathFilter));
  if (f.isEmpty()) return false;
  if (QFileInfo(f).suffix().isEmpty()) f += QStringLiteral(".json");
  pathFile_ = f;
  return savePath();
}

QStringList MainWindow::recentFiles() const { return ui::recentFiles(QLatin1String(kRecentKey)); }

void MainWindow::addRecentFile(const QString& fileName) {
  ui::addRecentFile(QLatin1String(kRecentKey), fileName, kMaxRecent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  fillRecentMenu(recentMenu_, recentFiles(), [this](const QString& f) { openFile(f); });
}

void MainWindow::saveLayout() const {
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState(kLayoutVersion));
}

bool MainWindow::restoreLayout() {
  QSettings s;
  const QByteArray geometry = s.value(QStringLiteral("window/geometry")).toByteArray();
  const QByteArray state = s.value(QStringLiteral("window/state")).toByteArray();
  bool ok = true;
  if (!geometry.isEmpty()) ok &= restoreGeometry(geometry);
  if (!state.isEmpty()) ok &= restoreState(state, kLayoutVersion);
  return ok && !state.isEmpty();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscardPath()) {
    event->ignore();
    return;
  }
  gimbal_->controller()->pause();
  saveLayout();
  event->accept();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // Dock sizes only take once the window has its size; a restored layout keeps its own.
  if (!sizeDocksOnShow_) return;
  sizeDocksOnShow_ = false;
  const int w = width();
  resizeDocks({editorDock_, gimbalDock_, observabilityDock_}, {w * 45 / 100, w * 30 / 100, w * 25 / 100},
              Qt::Horizontal);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() && mime->urls().first().isLocalFile())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (!mime->hasUrls() || mime->urls().isEmpty() || !mime->urls().first().isLocalFile()) return;
  event->acceptProposedAction();
  openFile(mime->urls().first().toLocalFile());
}

void MainWindow::showShortcuts() {
  QString rows;
  const QList<QAction*> all = findChildren<QAction*>();
  for (QAction* a : all) {
    if (a->shortcut().isEmpty() || a->text().isEmpty()) continue;
    rows += QStringLiteral("<tr><td><b>%1</b></td><td>&nbsp;&nbsp;%2</td></tr>")
                .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                     QString(a->text()).remove(QLatin1Char('&')).toHtmlEscaped());
  }
  dialogs_->information(this, tr("Keyboard shortcuts"), QStringLiteral("<table>%1</table>").arg(rows));
}

void MainWindow::showAbout() {
  dialogs_->information(this, tr("About RINScal"),
                        tr("<h3>RINScal %1</h3><p>Self-calibration workstation for dual-axis "
                           "rotational inertial navigation systems.</p><p>Revision %2</p><pre>%3</pre>")
                            .arg(QString::fromLatin1(kVersion), QString::fromLatin1(kGitRevision),
                                 report::libraryVersions().toHtmlEscaped()));
}

StationDialog* MainWindow::editStation() {
  auto* dialog = new StationDialog(savedStation(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [dialog] { saveStation(dialog->station()); });
  dialog->open();
  return dialog;
}

void MainWindow::designPath() {
  // Window-modal, not blocking: the search runs on the dialog's worker
  // thread while the window keeps drawing; the result is one undoable edit.
  auto* dialog = new PathDesignDialog(default_scenario().site, dialogs_.get(), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] {
    if (dialog->result()) model_->setPath(dialog->result()->path, tr("Design path"));
  });
  dialog->open();
}

}  // namespace rinscal::ui
