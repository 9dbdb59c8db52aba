#pragma once
// A unit's history in the archive browser: for the unit chosen, one
// parameter's estimates with their 1-sigma over the sessions (report's
// UnitHistoryPlot), and every parameter's repeatability, the scatter of the
// accepted sessions against their sigma, with the outlier sessions named.

#include <QWidget>
#include <optional>

#include "rinscal/db/unit_history.h"

class QComboBox;
class QLabel;
class QTableWidget;
class QVBoxLayout;

namespace rinscal::report {
class UnitHistoryPlot;
}

namespace rinscal::ui {

class UnitHistoryView : public QWidget {
  Q_OBJECT

 public:
  explicit UnitHistoryView(QWidget* parent = nullptr);

  // Lists the archive's units; a closed or null archive shows nothing.
  void setArchive(const db::Archive* archive);
  QComboBox* unitCombo() const { return unit_; }
  QComboBox* parameterCombo() const { return parameter_; }
  QTableWidget* table() const { return table_; }
  QLabel* summary() const { return summary_; }
  report::UnitHistoryPlot* plot() const { return plot_; }
  const std::optional<db::ArchivedUnitHistory>& history() const { return history_; }

 public Q_SLOTS:
  // Reads the unit's sessions again; false (the reason in summary()) when the archive cannot.
  bool showUnit(const QString& serial);
  void showParameter(int parameter);

 private:
  void fillTable();

  const db::Archive* archive_ = nullptr;
  std::optional<db::ArchivedUnitHistory> history_;
  QComboBox* unit_ = nullptr;
  QComboBox* parameter_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QVBoxLayout* plotArea_ = nullptr;
  report::UnitHistoryPlot* plot_ = nullptr;
};

}  // namespace rinscal::ui
