#pragma once
// Path > Design...: the path designer (core path_design.h) with its
// constraints, run on a worker thread with a progress bar and cancel; the
// designed path with its predicted 1-sigma per group against the limits.
// "Use path" accepts the dialog; the caller then takes result().

#include <QDialog>
#include <QTimer>
#include <atomic>
#include <mutex>
#include <optional>

#include "rinscal/calibration/path_design.h"
#include "rinscal/nav/earth.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTableWidget;
class QThread;

namespace rinscal::ui {

class DialogProvider;
class LimitsChooser;

class PathDesignDialog : public QDialog {
  Q_OBJECT

 public:
  PathDesignDialog(const Site& site, DialogProvider* dialogs, QWidget* parent = nullptr);
  ~PathDesignDialog() override;  // a running search is stopped and waited for

  // The constraints and search settings as the widgets say.
  DesignSettings settings() const;
  bool isRunning() const { return running_; }
  // The last design (after designFinished), if it was not cancelled.
  const std::optional<PathDesign>& result() const { return result_; }

 Q_SIGNALS:
  void designFinished();  // a search ended: designed, failed or cancelled

 public Q_SLOTS:
  void startDesign();
  void cancelDesign();

 protected:
  void reject() override;  // Close stops a running search first

 private:
  void finish(PathDesign design);
  void pollProgress();
  void updateEnabled();

  Site site_;
  QRadioButton* lengthMode_;
  QRadioButton* shortestMode_;
  QDoubleSpinBox* duration_;
  QDoubleSpinBox* minDwell_;
  QDoubleSpinBox* rate_;
  QSpinBox* seed_;
  QComboBox* effort_;
  LimitsChooser* limits_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* sigmaTable_;
  QPushButton* designButton_;
  QPushButton* cancelButton_;
  QPushButton* useButton_;

  bool running_ = false;
  QThread* worker_ = nullptr;
  std::atomic<bool> stop_{false};
  // The newest progress report of the worker, read by a 25 Hz timer.
  std::mutex progressMutex_;
  DesignProgress latest_;
  QTimer poll_;
  std::optional<PathDesign> result_;
};

}  // namespace rinscal::ui
