#pragma once
// The verification of a calibration by free navigation (a dock). Inputs: the
// log (the window's open log by default, streamed again from its file), the
// parameters (the session shown in the Results dock, or a rinscal-params/1
// file) and the acceptance limits whose drift limit judges the result. Run
// navigates on a worker thread (VerificationController) while the dock shows
// how much of the log is done; then the radial position error and the
// heading error over time with the parameters against uncompensated
// (report::VerificationPlot, with the band of the calibration's uncertainty
// where the parameters have a sigma), the figures, the drift verdict and the
// consistency with the calibration. Report writes the verification page.

#include <QWidget>
#include <memory>
#include <optional>

#include "rinscal/ui/verification/verification_run.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTimer;
class QVBoxLayout;

namespace rinscal::report {
class VerificationPlot;
}

namespace rinscal::ui {

class DialogProvider;
class LimitsChooser;
struct CalibrationOutcome;

class VerificationView : public QWidget {
  Q_OBJECT

 public:
  VerificationView(DialogProvider* dialogs, VerificationController* controller, QWidget* parent = nullptr);
  QSize sizeHint() const override { return {900, 640}; }

  QLineEdit* logEdit() const { return log_; }
  QComboBox* parametersCombo() const { return params_; }
  LimitsChooser* limitsChooser() const { return limits_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* reportButton() const { return report_; }
  QLabel* statusLabel() const { return status_; }
  QLabel* verdictLabel() const { return verdict_; }
  QLabel* consistencyLabel() const { return consistency_; }
  QTableWidget* figures() const { return figures_; }
  // 0: radial position error, 1: heading error; null before a result.
  report::VerificationPlot* plot(int i) const { return plots_[static_cast<std::size_t>(i)]; }
  // The job Run would start; empty with `error` when something is missing.
  std::optional<VerificationJob> job(QString* error) const;

 public Q_SLOTS:
  // The log to navigate (the window calls it when it opens one).
  void setLog(const QString& fileName, const std::optional<rinscal::LogImport>& import);
  // The results shown: their estimate becomes the parameters offered first.
  void setResults(const rinscal::ui::CalibrationOutcome& outcome);
  // Reads a rinscal-params/1 file and selects it; false (with the message) when it cannot.
  bool chooseParametersFile(const QString& fileName);
  bool run();
  // Writes the verification page of the result shown; an empty string on success.
  QString exportReport(const QString& fileName);

 private:
  struct Parameters {
    ImuErrors values;
    std::optional<ImuErrors> sigma;
    QString name;
    std::optional<qint64> sessionId;
    QString unitSerial;
  };
  void rebuildParameters(int select);
  void onParametersActivated(int index);
  void showOutcome(const VerificationOutcome& outcome);
  void setRunning(bool running);

  DialogProvider* dialogs_;
  VerificationController* controller_;
  QLineEdit* log_ = nullptr;
  std::optional<LogImport> import_;  // of the log in log_, when it came through a profile
  QComboBox* params_ = nullptr;
  std::optional<Parameters> fromResults_, fromFile_;
  LimitsChooser* limits_ = nullptr;
  QPushButton *run_ = nullptr, *cancel_ = nullptr, *report_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel *status_ = nullptr, *verdict_ = nullptr, *consistency_ = nullptr;
  QTableWidget* figures_ = nullptr;
  QVBoxLayout* plotSlot_ = nullptr;
  std::array<report::VerificationPlot*, 2> plots_{};
  QTimer* poll_ = nullptr;
  std::optional<VerificationOutcome> shownOutcome_;  // what the plots view
};

}  // namespace rinscal::ui
