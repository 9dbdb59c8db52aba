#include "rinscal/ui/archive/unit_history_view.h"

#include <QComboBox>
#include <QDateTime>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "rinscal/report/unit_history_plot.h"

namespace rinscal::ui {
namespace {

QString day(double time_s) {
  return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(time_s * 1000.0), Qt::UTC)
      .toString(QStringLiteral("yyyy-MM-dd"));
}

}  // namespace

UnitHistoryView::UnitHistoryView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("unitHistoryView"));
  unit_ = new QComboBox(this);
  unit_->setObjectName(QStringLiteral("historyUnitCombo"));
  parameter_ = new QComboBox(this);
  parameter_->setObjectName(QStringLiteral("historyParameterCombo"));
  for (int p = 0; p < kNumCalibParams; ++p)
    parameter_->addItem(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(calib_param_names()[p]),
                                                      QString::fromLatin1(calib_param_units()[p].unit)));
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("historySummary"));
  summary_->setWordWrap(true);
  // One above the other: side by side they would widen the archive dock
  // past what the window's first-start size gives it.
  auto* top = new QFormLayout;
  top->addRow(tr("Unit", "the RINS unit whose history is shown"), unit_);
  top->addRow(tr("Parameter"), parameter_);

  table_ = new QTableWidget(kNumCalibParams, 8, this);
  table_->setObjectName(QStringLiteral("repeatabilityTable"));
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Unit", "of measure"), tr("Sessions"), tr("Mean"),
                                     tr("Std. dev."), tr("Mean 1σ"), tr("Std. dev. / 1σ"),
                                     tr("Outliers (session)")});
  table_->setToolTip(tr("Over the accepted sessions, outliers left out. An outlier lies more than %1 robust "
                        "standard deviations from the median. Std. dev. / 1σ near 1: the sigmas are honest "
                        "and the unit is stable between sessions.")
                         .arg(kOutlierZ));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);

  auto* plotHolder = new QWidget(this);
  plotArea_ = new QVBoxLayout(plotHolder);
  plotArea_->setContentsMargins(0, 0, 0, 0);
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

  connect(unit_, QOverload<int>::of(&QComboBox::activated), this,
          [this](int i) { showUnit(unit_->itemText(i)); });
  connect(parameter_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &UnitHistoryView::showParameter);
  connect(table_, &QTableWidget::cellClicked, this,
          [this](int row, int) { parameter_->setCurrentIndex(row); });
}

void UnitHistoryView::setArchive(const db::Archive* archive) {
  archive_ = archive && archive->isOpen() ? archive : nullptr;
  const QString current = unit_->currentText();
  unit_->clear();
  if (archive_)
    for (const db::UnitRecord& u : archive_->units()) unit_->addItem(u.serial);
  const int keep = unit_->findText(current);
  if (keep >= 0) unit_->setCurrentIndex(keep);
  if (unit_->count() > 0)
    showUnit(unit_->currentText());
  else
    showUnit({});
}

bool UnitHistoryView::showUnit(const QString& serial) {
  history_.reset();
  bool ok = true;
  if (!archive_ || serial.isEmpty()) {
    summary_->setText(archive_ ? tr("The archive holds no unit yet.") : tr("No archive open."));
  } else {
    QString why;
    history_ = db::loadUnitHistory(*archive_, serial, &why);
    ok = history_.has_value();
    if (!ok) {
      summary_->setText(tr("The history of %1 cannot be read: %2").arg(serial, why));
    } else {
      unit_->setCurrentIndex(unit_->findText(serial));
      const std::vector<UnitSession>& s = history_->history.sessions;
      int accepted = 0;
      for (const UnitSession& u : s) accepted += u.accepted;
      summary_->setText(
          s.empty() ? tr("%1 has no finished session with an estimate.").arg(serial)
                    : tr("%1: %n session(s), %2 accepted, %3 to %4", nullptr, static_cast<int>(s.size()))
                          .arg(serial)
                          .arg(accepted)
                          .arg(day(s.front().time_s), day(s.back().time_s)));
    }
  }
  fillTable();
  showParameter(parameter_->currentIndex());
  return ok;
}

void UnitHistoryView::showParameter(int p) {
  delete plot_;
  plot_ = nullptr;
  if (!history_ || history_->history.sessions.empty() || p < 0) return;
  plot_ = new report::UnitHistoryPlot(history_->history, p, this);
  plot_->setObjectName(QStringLiteral("unitHistoryPlot"));
  plotArea_->addWidget(plot_);
  plot_->replot();
  table_->selectRow(p);
}

void UnitHistoryView::fillTable() {
  table_->clearContents();
  if (!history_ || history_->history.sessions.empty()) return;
  const UnitHistory& h = history_->history;
  for (int p = 0; p < kNumCalibParams; ++p) {
    const Repeatability& r = h.parameters[p];
    const double k = calib_param_units()[p].si_per_unit;
    QStringList outliers;
    for (int i : r.outliers) outliers << QString::fromStdString(h.sessions[i].label);
    const QString cells[] = {QString::fromLatin1(calib_param_names()[p]),
                             QString::fromLatin1(calib_param_units()[p].unit),
                             QString::number(r.sessions),
                             QString::number(r.mean / k, 'g', 6),
                             QString::number(r.sd / k, 'g', 4),
                             QString::number(r.mean_sigma / k, 'g', 4),
                             QString::number(r.ratio, 'f', 2),
                             outliers.join(QStringLiteral(", "))};
    for (int c = 0; c < 8; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 2 && c <= 6) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (!r.outliers.empty()) item->setForeground(QColor(0xa3, 0x16, 0x16));
      table_->setItem(p, c, item);
    }
  }
  table_->resizeColumnsToContents();
}

}  // namespace rinscal::ui
