#pragma once
// The results of a run or an archived session (a dock): a table in the shape
// of the paper's Table 4 (parameter, estimate, 1-sigma, the unit's active set,
// change, acceptance limit, verdict per row; truth and error when simulated)
// with the overall verdict, the noise the filter used with its origin and
// whether the sigma is consistent with the data, the session's temperature; copy as text or CSV, export JSON,
// the compensation file and the PDF report (report::writeCalibrationPdf, as the batch mode), and "Make active
// for this unit" (confirmed through the dialog wrapper, audited by the archive).

#include <QAbstractTableModel>
#include <QWidget>
#include <optional>

#include "rinscal/ui/calibration/calibration_run.h"

class QAction;
class QLabel;
class QPushButton;
class QTableView;

namespace rinscal::ui {

class DialogProvider;

// "Gyro bias x", "Accel. misalignment yz": a parameter (state order) for people.
QString parameterCaption(int i);

// A session's state and source as the window shows them, in its language;
// db::toString() gives the words the archive stores.
QString sessionStateText(db::SessionState state);
QString sessionSourceText(db::SessionSource source);

class ResultsTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  // The verdict before the limit, so it stays in view in a narrow dock.
  enum Column { Parameter, Unit, Estimate, Sigma, Active, Change, Verdict, Limit, Truth, Error, ColumnCount };
  explicit ResultsTableModel(QObject* parent = nullptr);

  void setOutcome(const std::optional<CalibrationOutcome>& outcome);
  const std::optional<CalibrationOutcome>& outcome() const { return outcome_; }
  // The parameter (index in state order) of a row.
  int parameterAt(int row) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  // The table as aligned plain text (with a header block) and as CSV.
  QString toText() const;
  QString toCsv() const;
  // A verdict's guard band (k > 0) and the rows it decided, for the verdict
  // line and the text copy: "Guard band 2σ on the change limits: it decided
  // gyro.bias.x".
  static QString guardBandText(const AcceptanceResult& a);
  // The stand's certificate on the session's date, for a verdict that judged one.
  static QString certificateText(const CertificateVerdict& c);

 private:
  QString cell(int row, int column) const;
  std::optional<CalibrationOutcome> outcome_;
  std::vector<int> order_;
};

class ResultsView : public QWidget {
  Q_OBJECT

 public:
  ResultsView(DialogProvider* dialogs, QWidget* parent = nullptr);

  void setArchive(db::Archive* archive) { archive_ = archive; }
  ResultsTableModel* model() const { return model_; }
  QTableView* table() const { return table_; }
  QLabel* verdictLabel() const { return verdict_; }
  QLabel* noiseLabel() const { return noise_; }
  QLabel* temperatureLabel() const { return temperature_; }
  // Export > PDF report..., enabled while a complete run is shown.
  QAction* reportAction() const { return report_; }

 public Q_SLOTS:
  void setOutcome(const rinscal::ui::CalibrationOutcome& outcome);
  void clear();
  void copyText();
  void copyCsv();
  bool exportJson();
  bool exportCompensation();
  bool exportReport();
  bool makeActive();

 Q_SIGNALS:
  void activated(qint64 sessionId);  // the estimate became the unit's active set

 private:
  QString askFile(const QString& caption, const QString& filter, const QString& suffix);
  void updateButtons();

  DialogProvider* dialogs_;
  db::Archive* archive_ = nullptr;
  ResultsTableModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* verdict_ = nullptr;
  QLabel* header_ = nullptr;
  QLabel* noise_ = nullptr;
  QLabel* temperature_ = nullptr;
  QPushButton* copy_ = nullptr;
  QPushButton* export_ = nullptr;
  QAction* copyText_ = nullptr;
  QAction* copyCsv_ = nullptr;
  QAction* json_ = nullptr;
  QAction* compensation_ = nullptr;
  QAction* report_ = nullptr;
  QPushButton* activate_ = nullptr;
};

}  // namespace rinscal::ui
