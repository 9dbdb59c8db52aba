#pragma once
// A unit's history in the archive browser: for the unit chosen, one
// parameter's estimates with their 1-sigma over the sessions (report's
// UnitHistoryPlot, with its control chart: limits and the points that broke
// a rule), and every parameter's repeatability, the scatter of the accepted
// sessions against their sigma, with the outlier sessions and the sessions
// its chart flagged named.
// Against temperature instead of the date, the unit's thermal campaign: the
// estimates at each session's temperature, heating and cooling apart, with
// the fitted model and its band (report's ThermalPlot), and its thermal
// report.

#include <QWidget>
#include <optional>

#include "rinscal/db/thermal_campaign.h"
#include "rinscal/db/unit_history.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;
class QVBoxLayout;

namespace rinscal::report {
class ThermalPlot;
class UnitHistoryPlot;
}  // namespace rinscal::report

namespace rinscal::ui {

class DialogProvider;

class UnitHistoryView : public QWidget {
  Q_OBJECT

 public:
  // The dialogs ask where the thermal report goes.
  explicit UnitHistoryView(DialogProvider* dialogs, QWidget* parent = nullptr);

  // Lists the archive's units; a closed or null archive shows nothing. The
  // history of the unit chosen is read when the view is shown (or a unit
  // asked for, showUnit), not here: a unit's thousands of sessions would
  // hold up opening the archive browser, whose first tab is another.
  void setArchive(const db::Archive* archive);
  QComboBox* unitCombo() const { return unit_; }
  QComboBox* parameterCombo() const { return parameter_; }
  QTableWidget* table() const { return table_; }
  // "Date" (index 0) or "Temperature" (1): what the plot is against.
  QComboBox* axisCombo() const { return axis_; }
  QLabel* summary() const { return summary_; }
  // Against the date: the control chart of the parameter shown, its limits
  // and the sessions it flagged, or why it has no limits.
  QLabel* chartSummary() const { return chartSummary_; }
  // Against temperature: the model of the parameter shown, or why there is none.
  QLabel* thermalSummary() const { return thermalSummary_; }
  QPushButton* thermalReportButton() const { return thermalReport_; }
  // The temperature at which the summary states the model's value and sigma.
  QDoubleSpinBox* atTemperature() const { return atTemperature_; }
  // The one shown; the other is null.
  report::UnitHistoryPlot* plot() const { return plot_; }
  report::ThermalPlot* thermalPlot() const { return thermalPlot_; }
  const std::optional<db::ArchivedUnitHistory>& history() const { return history_; }
  const std::optional<db::ThermalCampaign>& campaign() const { return campaign_; }
  // The thermal report of the unit shown; an empty string, else why not.
  QString exportThermalReport(const QString& fileName) const;

 public Q_SLOTS:
  // Reads the unit's sessions again; false (the reason in summary()) when the archive cannot.
  bool showUnit(const QString& serial);
  void showParameter(int parameter);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void fillTable();
  void describeThermal(int parameter);
  void describeChart(int parameter);

  DialogProvider* dialogs_;
  const db::Archive* archive_ = nullptr;
  std::optional<db::ArchivedUnitHistory> history_;
  std::optional<db::ThermalCampaign> campaign_;
  QString serial_;
  bool stale_ = false;  // the archive changed since the unit shown was read
  QComboBox* unit_ = nullptr;
  QComboBox* parameter_ = nullptr;
  QComboBox* axis_ = nullptr;
  QLabel* summary_ = nullptr;
  QLabel* thermalSummary_ = nullptr;
  QLabel* chartSummary_ = nullptr;
  QPushButton* thermalReport_ = nullptr;
  QDoubleSpinBox* atTemperature_ = nullptr;
  QTableWidget* table_ = nullptr;
  QVBoxLayout* plotArea_ = nullptr;
  report::UnitHistoryPlot* plot_ = nullptr;
  report::ThermalPlot* thermalPlot_ = nullptr;
};

}  // namespace rinscal::ui
