#pragma once
// The device dock: connect to a RINS (tcp://host:port or a serial line),
// identify it, choose the acceptance limits, start a session on the current
// rotation path, and watch the link statistics, how far the online
// calibration trails real time, and the session's verdict. The
// session logic is device::DeviceSession's; this widget only shows it, and the text
// it shows comes from the pure functions below (tested without a display).

#include <QWidget>
#include <memory>

#include "rinscal/device/device_session.h"
#include "rinscal/gimbal/path.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QDoubleSpinBox;

namespace rinscal::ui {

// "SIM-0001 (RINS emulator), 1000 Hz": the unit as it identified itself.
QString identityText(const link::Identify& id);
QString linkStatsText(const device::LinkStats& s);
QString sessionText(const device::DeviceSessionProgress& p);
// "filter 12.3 s behind real time" during the forward pass, else what it does.
QString behindText(const device::DeviceSessionProgress& p);
// "ACCEPTED against <limits>; now the active parameter set of <unit>", or
// REJECTED with how many parameters failed, and whether the active set changed.
QString verdictText(const AcceptanceResult& acceptance, const QString& limitsName, bool archived,
                    bool madeActive, const QString& unitSerial);

class DialogProvider;
class LimitsChooser;

class DevicePanel : public QWidget {
  Q_OBJECT

 public:
  // `dialogs` answers the limits chooser's file dialog and messages.
  explicit DevicePanel(DialogProvider* dialogs, QWidget* parent = nullptr);
  ~DevicePanel() override;

  void setPath(const RotationPath& path) { path_ = path; }
  // The archive sessions are written to (the calibration docks'); empty: none.
  void setArchivePath(const QString& path) { archivePath_ = path; }
  LimitsChooser* limitsChooser() { return limits_; }
  device::DeviceSession* session() { return session_.get(); }
  QLineEdit* endpointEdit() { return endpoint_; }
  QLineEdit* logFileEdit() { return logFile_; }
  QPushButton* connectButton() { return connect_; }
  QPushButton* startButton() { return start_; }
  QPushButton* stopButton() { return stop_; }
  QLabel* identityLabel() { return identity_; }
  QLabel* linkLabel() { return link_; }
  QLabel* sessionLabel() { return sessionState_; }
  QLabel* behindLabel() { return behind_; }
  QLabel* verdictLabel() { return verdict_; }

 public Q_SLOTS:
  void connectDevice();
  void startSession();
  void stopSession();

 Q_SIGNALS:
  // Live encoder angles, for GimbalView::setGimbalAngles.
  void gimbalAngles(double t, double outerDeg, double innerDeg);
  void sessionStarted();
  void sessionStateChanged(rinscal::device::DeviceSessionProgress::State state);
  void sessionProgress(const rinscal::device::DeviceSessionProgress& progress);
  void sessionFinished(rinscal::device::DeviceSessionProgress::State state);
  void message(const QString& text);

 private:
  void showProgress(const device::DeviceSessionProgress& p);
  void updateButtons();

  RotationPath path_ = table2_path();
  QString archivePath_;
  std::unique_ptr<device::DeviceSession> session_;
  QLineEdit* endpoint_ = nullptr;
  QLineEdit* logFile_ = nullptr;
  QDoubleSpinBox* tc_ = nullptr;
  LimitsChooser* limits_ = nullptr;
  QPushButton* connect_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QLabel* identity_ = nullptr;
  QLabel* link_ = nullptr;
  QLabel* sessionState_ = nullptr;
  QLabel* behind_ = nullptr;
  QLabel* verdict_ = nullptr;
  QLabel* error_ = nullptr;
};

}  // namespace rinscal::ui
