#pragma once
// The calibration docks of the main window and what connects them: the
// calibration panel, the live convergence plots, the results, the archive
// browser, the noise of the open log (Allan deviation) and the verification
// by free navigation; one CalibrationController, one NoiseAnalysis, one
// VerificationController and the session archive. A run from the panel's
// "connected device" source is the Device dock's session, started, followed
// and cancelled from here; the result of any device session archived in the
// open archive is shown as an archived one is. Installed into a MainWindow
// with a few lines there, so the window stays a frame.
//
// The archive file: the constructor's path when given, else $RINSCAL_ARCHIVE,
// else the setting "archive/path", else db::Archive::defaultPath().

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <memory>

class QAction;
class QDockWidget;
class QMenu;

namespace rinscal {
struct ImuLog;
}
namespace rinscal::db {
class Archive;
}

namespace rinscal::ui {

class AllanView;
class ArchiveBrowser;
class CalibrationController;
class CalibrationPanel;
class ConvergenceView;
class MainWindow;
class NoiseAnalysis;
class ResultsView;
class VerificationController;
class VerificationView;
struct CalibrationOutcome;

class CalibrationWorkbench : public QObject {
  Q_OBJECT

 public:
  // Where the window takes the workbench's docks and actions.
  struct WindowParts {
    QDockWidget* pathEditorDock;     // the calibration panel, archive and verification are tabbed with it
    QDockWidget* gimbalDock;         // the plots and results with it
    QDockWidget* observabilityDock;  // the noise with it
    QAction* startCalibration;       // Session > Start calibration: run()
    QAction* exportReport;           // File > Export report...: the report of the results shown
    QMenu* sessionMenu;              // takes Cancel calibration
    QMenu* viewMenu;                 // takes the docks' toggles, before viewMenuAnchor
    QAction* viewMenuAnchor;
  };

  CalibrationWorkbench(MainWindow* window, const WindowParts& parts, const QString& archivePath = QString());
  ~CalibrationWorkbench() override;

  // The archive path that applies (see above).
  static QString archivePathSetting(const QString& override = QString());
  // Closes the current archive and opens `path`; an empty string on success.
  QString openArchive(const QString& path);
  db::Archive* archive() const { return archive_.get(); }

  CalibrationPanel* panel() const { return panel_; }
  ConvergenceView* convergence() const { return convergence_; }
  ResultsView* results() const { return results_; }
  ArchiveBrowser* archiveBrowser() const { return browser_; }
  CalibrationController* controller() const { return controller_; }
  AllanView* allanView() const { return allan_; }
  NoiseAnalysis* noiseAnalysis() const { return noise_; }
  VerificationView* verificationView() const { return verification_; }
  VerificationController* verificationController() const { return verifier_; }
  // Panel, plots, results, archive, noise, verification.
  QList<QDockWidget*> docks() const;

 public Q_SLOTS:
  // Starts a run with the panel's settings, or the Device dock's session; false (with a message) when
  // it cannot.
  bool run();
  void cancel();

 private:
  void createDocks();
  void connectParts();
  void setRunning(bool running);
  bool startDeviceSession();
  void showOutcome(const CalibrationOutcome& outcome);
  // An archived session in the plots, the results and the verification's parameters.
  void showArchived(const CalibrationOutcome& outcome);
  void showDeviceSession();
  void updateDeviceSource();
  void updateLogSource();
  void analyseLogNoise();

  MainWindow* window_;
  WindowParts parts_;
  std::unique_ptr<db::Archive> archive_;
  CalibrationController* controller_ = nullptr;
  CalibrationPanel* panel_ = nullptr;
  ConvergenceView* convergence_ = nullptr;
  ResultsView* results_ = nullptr;
  ArchiveBrowser* browser_ = nullptr;
  NoiseAnalysis* noise_ = nullptr;
  AllanView* allan_ = nullptr;
  VerificationController* verifier_ = nullptr;
  VerificationView* verification_ = nullptr;
  QDockWidget* panelDock_ = nullptr;
  QDockWidget* plotsDock_ = nullptr;
  QDockWidget* resultsDock_ = nullptr;
  QDockWidget* archiveDock_ = nullptr;
  QDockWidget* noiseDock_ = nullptr;
  QDockWidget* verificationDock_ = nullptr;
  QAction* cancelAction_ = nullptr;
  bool deviceRun_ = false;  // the Device dock's session, started from the panel, runs
  // The log of the run (source Log), whose temperature the plots show with its outcome.
  std::shared_ptr<const ImuLog> runLog_;
  QElapsedTimer deviceClock_;
};

}  // namespace rinscal::ui
