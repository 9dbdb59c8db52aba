#pragma once
// The calibration panel (a dock): the source of the data (the open log, a
// simulated session edited as a form over rinscal::Scenario, or a session on
// the unit connected in the Device dock, which that session sets up: the
// panel's settings then give way to a note saying so), the calibration settings (scheme, rounds, measurement
// rate, a-priori sigmas with their defaults), the sensor noise the run will use (gyro ARW and accelerometer
// VRW with where they come from: the data, the unit, the settings or the defaults, resolve_noise() of
// calibrator.h; an edit makes them settings, "Automatic" returns to the data), the unit and operator, the
// acceptance limits (LimitsChooser), Run / Cancel and the progress of a run (phase, round k of N, percent,
// ETA). It only edits values and shows progress; CalibrationWorkbench runs the job.

#include <QWidget>
#include <array>
#include <memory>
#include <vector>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/calibration/calibrator.h"
#include "rinscal/db/archive.h"
#include "rinscal/simulation/simulator.h"

class QButtonGroup;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace rinscal::ui {

// Sensor grades offered for a simulated session: the default scenario's noise scaled.
struct SensorGradeChoice {
  const char* name;
  double noise_scale;  // of default_scenario().sensors
};
const std::array<SensorGradeChoice, 3>& sensorGradeChoices();

// "Reverse pass, round 1 of 2 · 42 % · ETA 0:12": the progress bar's text.
QString progressText(const CalibrationProgress& progress, double etaS);

class DialogProvider;
class LimitsChooser;

class CalibrationPanel : public QWidget {
  Q_OBJECT

 public:
  // `dialogs` answers the limits chooser's file dialog and messages.
  explicit CalibrationPanel(DialogProvider* dialogs, QWidget* parent = nullptr);

  db::SessionSource source() const;
  void setSource(db::SessionSource source);
  // The scenario of the form (default_scenario() edited; path and duration set by the caller).
  Scenario scenario() const;
  // Only the fields the form shows are taken from `s`.
  void setScenario(const Scenario& s);
  // The form's settings; the noise is the edited one (origin Settings) once edited.
  CalibrationSettings settings() const;
  void setSettings(const CalibrationSettings& s);
  // settings() as a run from the chosen source takes them: a simulated unit
  // declares its noise (match_sensor_noise), as a real one does.
  CalibrationSettings runSettings() const;
  // The noise a run would use now: resolve_noise() over runSettings() and,
  // for the open log, its identification (none yet: as without dwells).
  NoiseReport plannedNoise() const;
  // What the open log's static dwells show (NoiseAnalysis); null: not known
  // (analysing says whether it is being computed).
  void setNoiseIdentification(std::shared_ptr<const NoiseIdentification> id, bool analysing = false);
  QString unitSerial() const;
  QString operatorName() const;
  QString notes() const;
  void setUnitSerial(const QString& serial);
  void setOperatorName(const QString& name);
  // What the "open log" source offers (empty: no log open).
  void setLogDescription(const QString& text, const QString& unitSerial);
  // What the "connected device" source offers: the unit identified in the
  // Device dock, ready for a session (empty: none).
  void setDeviceDescription(const QString& text);

  // The limits the next run is judged against.
  LimitsChooser* limitsChooser() const { return limits_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }

 public Q_SLOTS:
  void resetFilterDefaults();
  // The noise back to automatic: the unit's or the data's, else the defaults.
  void resetNoise();
  void setRunning(bool running);
  void showStage(const QString& text);
  void showProgress(const rinscal::CalibrationProgress& progress, double elapsedS, double etaS);
  void showFinished(const QString& text, bool good);

 Q_SIGNALS:
  void runRequested();
  void cancelRequested();

 private:
  void updateEnabled();
  void updateNoise();  // the noise fields and their origins after any change

  QButtonGroup* sourceGroup_ = nullptr;
  QRadioButton* logSource_ = nullptr;
  QRadioButton* simSource_ = nullptr;
  QRadioButton* deviceSource_ = nullptr;
  QLabel* logLabel_ = nullptr;
  QLabel* deviceLabel_ = nullptr;
  QLabel* deviceNote_ = nullptr;
  // What a run from the log or a simulation takes from the panel, and a device session does not.
  std::vector<QWidget*> runSettingsBoxes_;
  QGroupBox* scenarioBox_ = nullptr;
  QDoubleSpinBox* latitude_ = nullptr;
  QDoubleSpinBox* longitude_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QDoubleSpinBox* heading_ = nullptr;
  QComboBox* grade_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QDoubleSpinBox* rate_ = nullptr;
  QComboBox* scheme_ = nullptr;
  QSpinBox* rounds_ = nullptr;
  QDoubleSpinBox* measurementRate_ = nullptr;
  // The model beyond the paper's 39 states (settings "model").
  QComboBox* accelDelay_ = nullptr;
  QComboBox* biasDrift_ = nullptr;            // from the data, estimated, off
  QComboBox* biasTemperature_ = nullptr;      // the six coefficient states: off, estimated
  QDoubleSpinBox* gyroBiasDrift_ = nullptr;   // deg/h/sqrt(h)
  QDoubleSpinBox* accelBiasDrift_ = nullptr;  // ug/sqrt(h)
  std::array<QDoubleSpinBox*, kNumParamGroups> priors_{};
  QDoubleSpinBox* arw_ = nullptr;  // deg/sqrt(h)
  QDoubleSpinBox* vrw_ = nullptr;  // ug/sqrt(Hz)
  QLabel* arwOrigin_ = nullptr;
  QLabel* vrwOrigin_ = nullptr;
  QLabel* noiseNote_ = nullptr;
  QPushButton* noiseAutomatic_ = nullptr;
  std::shared_ptr<const NoiseIdentification> noiseId_;
  bool noiseAnalysing_ = false;
  bool noiseEdited_ = false;  // the fields hold the user's noise (origin Settings)
  QLineEdit* unit_ = nullptr;
  QLineEdit* operator_ = nullptr;
  QLineEdit* notes_ = nullptr;
  LimitsChooser* limits_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stage_ = nullptr;
  bool running_ = false;
  bool haveLog_ = false;
  bool haveDevice_ = false;
  CalibrationSettings base_;  // fields the form does not show
  Scenario baseScenario_;
};

}  // namespace rinscal::ui
