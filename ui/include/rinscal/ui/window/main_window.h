#pragma once

#include <QMainWindow>
#include <QStringList>
#include <memory>

#include "rinscal/io/log/imu_log.h"
#include "rinscal/ui/window/dialog_provider.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QToolBar;
class QToolButton;

namespace rinscal::ui {

class DevicePanel;
class ImportDialog;
class StationDialog;
class CalibrationWorkbench;
class GimbalPanel;
class LogLoader;
class ObservabilityPanel;
class PathEditor;
class PathTableModel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Dialogs go through `dialogs` (QtDialogProvider when null).
  explicit MainWindow(QWidget* parent = nullptr, std::unique_ptr<DialogProvider> dialogs = nullptr);
  ~MainWindow() override;

  DialogProvider* dialogs() { return dialogs_.get(); }
  PathTableModel* pathModel() { return model_; }
  PathEditor* pathEditor() { return editor_; }
  ObservabilityPanel* observabilityPanel() { return observability_; }
  GimbalPanel* gimbalPanel() { return gimbal_; }
  DevicePanel* devicePanel() { return device_; }
  LogLoader* logLoader() { return loader_; }
  CalibrationWorkbench* calibration() { return calibration_; }
  const std::shared_ptr<const ImuLog>& currentLog() const { return log_; }
  const QString& pathFile() const { return pathFile_; }
  QStringList recentFiles() const;

  // Layout and geometry in QSettings (saved on close, restored on construction).
  void saveLayout() const;
  bool restoreLayout();

 public Q_SLOTS:
  // A path (rinscal-path/1 JSON) or a log, told apart by content: a native
  // log or IMU CSV opens, any other log (text, NovAtel IMR) opens the import
  // dialog. Dropped files and the recent files come here.
  void openFile(const QString& fileName);
  void openPathFile(const QString& fileName);
  void openLogFile(const QString& fileName);
  // The import dialog for the file (window-modal, deleted on close); on OK
  // the log is read through its profile.
  ImportDialog* importLogFile(const QString& fileName);
  void newSession();
  void newPathFromTable2();
  // Path > Design...: the path designer dialog; its path replaces the edited one as one undoable edit.
  void designPath();
  // Session > Station settings...: the station dialog (window-modal, deleted
  // on close); on OK its record is saved for the next sessions (savedStation()).
  StationDialog* editStation();
  bool savePath();
  bool savePathAs();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void createPanels();
  void createActions();
  void createMenus();
  void createStatusBar();
  void connectPanels();
  void addRecentFile(const QString& fileName);
  void rebuildRecentMenu();
  bool confirmDiscardPath();
  void updateTitle();
  void updateSource();
  void showAbout();
  void showShortcuts();
  void promptOpenLog();
  void promptImportLog();
  void promptOpenPath();
  void chooseLanguage(const QString& language);

  std::unique_ptr<DialogProvider> dialogs_;
  PathTableModel* model_ = nullptr;
  PathEditor* editor_ = nullptr;
  ObservabilityPanel* observability_ = nullptr;
  GimbalPanel* gimbal_ = nullptr;
  DevicePanel* device_ = nullptr;
  LogLoader* loader_ = nullptr;
  CalibrationWorkbench* calibration_ = nullptr;  // calibration docks (calibration_workbench.h)
  QDockWidget* editorDock_ = nullptr;
  QDockWidget* observabilityDock_ = nullptr;
  QDockWidget* gimbalDock_ = nullptr;
  QDockWidget* deviceDock_ = nullptr;
  QToolBar* toolbar_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* sessionMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QLabel* sourceLabel_ = nullptr;
  QLabel* unitLabel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancelLoad_ = nullptr;
  QByteArray defaultState_;
  bool sizeDocksOnShow_ = true;  // false when a saved layout was restored

  QAction* newSessionAction_ = nullptr;
  QAction* openLogAction_ = nullptr;
  QAction* importLogAction_ = nullptr;
  QAction* openPathAction_ = nullptr;
  QAction* savePathAction_ = nullptr;
  QAction* savePathAsAction_ = nullptr;
  QAction* table2Action_ = nullptr;
  QAction* exportReportAction_ = nullptr;
  QAction* startCalibrationAction_ = nullptr;
  QAction* quitAction_ = nullptr;
  QAction* undoAction_ = nullptr;
  QAction* redoAction_ = nullptr;
  QAction* playAction_ = nullptr;
  QAction* resetLayoutAction_ = nullptr;

  QString pathFile_;
  QString logFile_;
  std::shared_ptr<const ImuLog> log_;
};

// A movable, floatable, closable dock of `window` holding `content`; its
// object name keys the saved layout.
QDockWidget* newDock(QMainWindow* window, QWidget* content, const QString& title, const char* objectName);

// The language the window speaks (report/language.h): the one chosen under
// View > Language (QSettings "language"), else the system locale's.
QString windowLanguage();

// Must run before QApplication is constructed: sets the OpenGL format VTK
// needs and registers the resources compiled into this static library.
void prepareApplication();

}  // namespace rinscal::ui
