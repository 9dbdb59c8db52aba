#pragma once
// The archive's units as a production lot (db's loadFleet): per parameter
// the median over the units, the robust sd and the units that stand out,
// each unit by its latest accepted session; of every model or one. Above
// the table, the parameter chosen (a row clicked; at first the first where a
// unit stands out) over the units (report's FleetPlot).

#include <QWidget>
#include <optional>

#include "rinscal/db/fleet.h"

class QComboBox;
class QLabel;
class QTableWidget;
class QVBoxLayout;

namespace rinscal::report {
class FleetPlot;
}

namespace rinscal::ui {

class FleetView : public QWidget {
  Q_OBJECT

 public:
  enum Column { Parameter, Unit, Median, RobustSd, TypicalSigma, StandOut, ColumnCount };
  explicit FleetView(QWidget* parent = nullptr);

  // Lists the archive's models; a closed or null archive shows nothing. The
  // fleet is read when the view is shown (or showFleet is called), not here:
  // it reads the whole session list of an archive whose units are not all
  // accepted.
  void setArchive(const db::Archive* archive);
  // "All models", then each model of the archive's units.
  QComboBox* modelCombo() const { return model_; }
  QTableWidget* table() const { return table_; }
  QLabel* summary() const { return summary_; }
  const std::optional<db::ArchivedFleet>& fleet() const { return fleet_; }
  // The parameter plotted (state order), and its plot; null without a fleet.
  int parameter() const { return parameter_; }
  report::FleetPlot* plot() const { return plot_; }

 public Q_SLOTS:
  // Reads the fleet of the model chosen again; false (the reason in
  // summary()) when the archive cannot.
  bool showFleet();
  void showParameter(int parameter);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  // Fills the table; the first row where a unit stands out, else -1.
  int fillTable();

  const db::Archive* archive_ = nullptr;
  std::optional<db::ArchivedFleet> fleet_;
  bool stale_ = false;  // the archive changed since the fleet shown was read
  QComboBox* model_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QVBoxLayout* plotArea_ = nullptr;
  report::FleetPlot* plot_ = nullptr;
  int parameter_ = 0;
};

}  // namespace rinscal::ui
