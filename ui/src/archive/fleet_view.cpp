#include "rinscal/ui/archive/fleet_view.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "rinscal/report/fleet_plot.h"

namespace rinscal::ui {
namespace {

// The failing ink of the results table.
const QColor kStandsOut(0xa3, 0x16, 0x16);

QString number(double v) { return QString::number(v, 'g', 6); }

}  // namespace

FleetView::FleetView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("fleetView"));
  model_ = new QComboBox(this);
  model_->setObjectName(QStringLiteral("fleetModelCombo"));
  auto* reload = new QPushButton(tr("Refresh"), this);
  reload->setObjectName(QStringLiteral("fleetRefreshButton"));
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("fleetSummary"));
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Model", "the model of RINS unit"), this));
  top->addWidget(model_, 1);
  top->addWidget(reload);

  table_ = new QTableWidget(kNumCalibParams, ColumnCount, this);
  table_->setObjectName(QStringLiteral("fleetTable"));
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Unit", "of measure"), tr("Median"), tr("Robust sd"),
                                     tr("Typical 1σ"), tr("Stand out (z)")});
  table_->setToolTip(
      tr("Each unit by its latest accepted session. A unit stands out where it lies more than %1 robust "
         "standard deviations from the median (the modified z-score of Iglewicz and Hoaglin); the robust "
         "sd is 1.4826 × the median absolute deviation, never less than the typical unit 1σ.")
          .arg(kFleetZ));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);

  auto* plotHolder = new QWidget(this);
  plotArea_ = new QVBoxLayout(plotHolder);
  plotArea_->setContentsMargins(0, 0, 0, 0);
  // The splitter lays out before the first plot exists: without a height of
  // its own the plot's pane would start closed.
  plotHolder->setMinimumHeight(220);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(plotHolder);
  split->addWidget(table_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(0, 0, 0, 0);
  v->addLayout(top);
  v->addWidget(summary_);
  v->addWidget(split, 1);

  connect(model_, QOverload<int>::of(&QComboBox::activated), this, [this] { showFleet(); });
  connect(reload, &QPushButton::clicked, this, &FleetView::showFleet);
  connect(table_, &QTableWidget::cellClicked, this, [this](int row, int) { showParameter(row); });
}

void FleetView::setArchive(const db::Archive* archive) {
  archive_ = archive && archive->isOpen() ? archive : nullptr;
  const QVariant current = model_->currentData();
  model_->clear();
  model_->addItem(tr("All models"));
  if (archive_)
    for (const QString& m : db::unitModels(archive_->units()))
      model_->addItem(m.isEmpty() ? tr("(none)", "a unit without a model") : m, m);
  const int keep = current.isValid() ? model_->findData(current) : 0;
  model_->setCurrentIndex(std::max(0, keep));
  stale_ = true;
  if (isVisible()) showFleet();
}

void FleetView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) showFleet();
}

bool FleetView::showFleet() {
  stale_ = false;
  fleet_.reset();
  bool ok = true;
  if (!archive_) {
    summary_->setText(tr("No archive open."));
  } else {
    const QVariant m = model_->currentData();
    const std::optional<QString> model = m.isValid() ? std::optional(m.toString()) : std::nullopt;
    QString why;
    fleet_ = db::loadFleet(*archive_, model, &why);
    ok = fleet_.has_value();
    if (!ok) {
      summary_->setText(tr("The fleet cannot be read: %1").arg(why));
    } else if (fleet_->units.isEmpty()) {
      summary_->setText(tr("No unit has an accepted session with a sigma."));
    } else {
      QStringList standOut;
      for (int i : fleet_->fleet.outlier_units()) {
        QStringList params;
        for (int p = 0; p < kNumCalibParams; ++p) {
          const std::vector<int>& o = fleet_->fleet.parameters[p].outliers;
          if (std::find(o.begin(), o.end(), i) != o.end())
            params << QString::fromLatin1(calib_param_names()[p]);
        }
        standOut << QStringLiteral("%1 (%2)").arg(fleet_->units[i].serial, params.join(QStringLiteral(", ")));
      }
      QString text = tr("%n unit(s), each by its latest accepted session.", nullptr,
                        static_cast<int>(fleet_->units.size()));
      text += QLatin1Char(' ') +
              (standOut.isEmpty() ? tr("No unit stands out.")
                                  : tr("%n unit(s) stand out: %1", nullptr, static_cast<int>(standOut.size()))
                                        .arg(standOut.join(QStringLiteral("; "))));
      if (!fleet_->uncounted.isEmpty()) {
        QStringList names;
        for (const db::UnitRecord& u : fleet_->uncounted) names << u.serial;
        text += QLatin1Char(' ') +
                tr("Not counted, no accepted session with a sigma: %1").arg(names.join(QStringLiteral(", ")));
      }
      summary_->setText(text);
    }
  }
  const int first = fillTable();
  showParameter(first >= 0 ? first : parameter_);
  return ok;
}

void FleetView::showParameter(int p) {
  delete plot_;
  plot_ = nullptr;
  if (p < 0 || p >= kNumCalibParams) return;
  parameter_ = p;
  if (!fleet_ || fleet_->units.isEmpty()) return;
  QStringList serials;
  for (const db::UnitRecord& u : fleet_->units) serials << u.serial;
  plot_ = new report::FleetPlot(fleet_->fleet, serials, p, this);
  plot_->setObjectName(QStringLiteral("fleetPlot"));
  plotArea_->addWidget(plot_);
  plot_->replot();
  // Again once the layout has given it its size: drawn before, the canvas
  // keeps the scale maps of its first size (as the unit history's plot).
  QTimer::singleShot(0, plot_, &QwtPlot::replot);
}

int FleetView::fillTable() {
  table_->clearContents();
  int first = -1;  // the first row where a unit stands out, scrolled to: the dock shows a few rows
  for (int p = 0; p < kNumCalibParams; ++p) {
    const auto set = [&](int column, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      if (column >= Median && column < StandOut) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(p, column, item);
      return item;
    };
    set(Parameter, QString::fromLatin1(calib_param_names()[p]));
    set(Unit, QString::fromLatin1(calib_param_units()[p].unit));
    if (!fleet_ || fleet_->units.isEmpty()) continue;
    const FleetParameter& r = fleet_->fleet.parameters[p];
    const double k = calib_param_units()[p].si_per_unit;
    set(Median, number(r.median / k));
    set(RobustSd, number(r.spread / k));
    set(TypicalSigma, number(r.typical_sigma / k));
    QStringList out;
    for (int i : r.outliers)
      out << QStringLiteral("%1 (%2)").arg(fleet_->units[i].serial,
                                           QString::asprintf("%+.1f", r.z[static_cast<std::size_t>(i)]));
    set(StandOut, out.join(QStringLiteral(", ")));
    if (out.isEmpty()) continue;
    for (int c = 0; c < ColumnCount; ++c) table_->item(p, c)->setForeground(kStandsOut);
    if (first < 0) first = p;
  }
  table_->resizeColumnsToContents();
  if (first >= 0) table_->scrollToItem(table_->item(first, Parameter), QAbstractItemView::PositionAtTop);
  return first;
}

}  // namespace rinscal::ui
