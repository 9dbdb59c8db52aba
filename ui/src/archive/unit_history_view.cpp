#include "rinscal/ui/archive/unit_history_view.h"

#include <qwt_legend.h>

#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "rinscal/db/provenance.h"
#include "rinscal/report/language.h"
#include "rinscal/report/thermal_plot.h"
#include "rinscal/report/thermal_report.h"
#include "rinscal/report/unit_history_plot.h"
#include "rinscal/ui/window/dialog_provider.h"

namespace rinscal::ui {
namespace {

QString day(double time_s) {
  return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(time_s * 1000.0), Qt::UTC)
      .toString(QStringLiteral("yyyy-MM-dd"));
}

}  // namespace

UnitHistoryView::UnitHistoryView(DialogProvider* dialogs, QWidget* parent)
    : QWidget(parent), dialogs_(dialogs) {
  setObjectName(QStringLiteral("unitHistoryView"));
  unit_ = new QComboBox(this);
  unit_->setObjectName(QStringLiteral("historyUnitCombo"));
  parameter_ = new QComboBox(this);
  parameter_->setObjectName(QStringLiteral("historyParameterCombo"));
  for (int p = 0; p < kNumCalibParams; ++p)
    parameter_->addItem(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(calib_param_names()[p]),
                                                      QString::fromLatin1(calib_param_units()[p].unit)));
  axis_ = new QComboBox(this);
  axis_->setObjectName(QStringLiteral("historyAxisCombo"));
  axis_->addItems({tr("Date", "plot the history against the session date"),
                   tr("Temperature", "plot the history against the session temperature")});
  axis_->setToolTip(
      tr("Against temperature: each accepted session at its mean temperature, heating and "
         "cooling apart, with the thermal model fitted over them and its 1σ band."));
  thermalReport_ = new QPushButton(tr("Thermal report…"), this);
  thermalReport_->setObjectName(QStringLiteral("thermalReportButton"));
  thermalReport_->setToolTip(
      tr("A PDF of the unit's thermal model: the campaign, the coefficients with "
         "their sigma, the outliers, the hysteresis and the main parameters' plots."));
  atTemperature_ = new QDoubleSpinBox(this);
  atTemperature_->setObjectName(QStringLiteral("thermalAtTemperature"));
  atTemperature_->setRange(kMinTemperatureC, kMaxTemperatureC);
  atTemperature_->setDecimals(1);
  atTemperature_->setValue(20.0);
  atTemperature_->setSuffix(QStringLiteral(" °C"));
  atTemperature_->setToolTip(tr("The model's value of the parameter, with its 1σ, at this temperature."));
  thermalSummary_ = new QLabel(this);
  thermalSummary_->setObjectName(QStringLiteral("thermalSummary"));
  thermalSummary_->setWordWrap(true);
  thermalSummary_->hide();
  chartSummary_ = new QLabel(this);
  chartSummary_->setObjectName(QStringLiteral("chartSummary"));
  chartSummary_->setWordWrap(true);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("historySummary"));
  summary_->setWordWrap(true);
  // One above the other: side by side they would widen the archive dock
  // past what the window's first-start size gives it.
  auto* top = new QFormLayout;
  top->addRow(tr("Unit", "the RINS unit whose history is shown"), unit_);
  top->addRow(tr("Parameter"), parameter_);
  auto* against = new QHBoxLayout;
  against->addWidget(axis_, 1);
  against->addWidget(atTemperature_);
  against->addWidget(thermalReport_);
  top->addRow(tr("Against", "what the history is plotted against: date or temperature"), against);

  table_ = new QTableWidget(kNumCalibParams, 9, this);
  table_->setObjectName(QStringLiteral("repeatabilityTable"));
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Unit", "of measure"), tr("Sessions"), tr("Mean"),
                                     tr("Std. dev."), tr("Mean 1σ"), tr("Std. dev. / 1σ"),
                                     tr("Outliers (session)"), tr("Flagged by the chart (session)")});
  table_->setToolTip(tr("Over the accepted sessions, outliers left out. An outlier lies more than %1 robust "
                        "standard deviations from the median. Std. dev. / 1σ near 1: the sigmas are honest "
                        "and the unit is stable between sessions. Flagged by the chart: the sessions whose "
                        "estimate broke a rule of the parameter's control chart.")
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
  v->addWidget(thermalSummary_);
  v->addWidget(chartSummary_);
  v->addWidget(split, 1);

  connect(unit_, QOverload<int>::of(&QComboBox::activated), this,
          [this](int i) { showUnit(unit_->itemText(i)); });
  connect(parameter_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          &UnitHistoryView::showParameter);
  connect(axis_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
          [this] { showParameter(parameter_->currentIndex()); });
  connect(atTemperature_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
          [this] { describeThermal(parameter_->currentIndex()); });
  connect(table_, &QTableWidget::cellClicked, this,
          [this](int row, int) { parameter_->setCurrentIndex(row); });
  connect(thermalReport_, &QPushButton::clicked, this, [this] {
    const QString f = dialogs_->saveFileName(this, tr("Thermal report"), QString(), tr("PDF (*.pdf)"));
    if (f.isEmpty()) return;
    const QString err = exportThermalReport(f);
    if (!err.isEmpty()) dialogs_->error(this, tr("Thermal report"), err);
  });
}

void UnitHistoryView::setArchive(const db::Archive* archive) {
  archive_ = archive && archive->isOpen() ? archive : nullptr;
  const QString current = unit_->currentText();
  unit_->clear();
  if (archive_)
    for (const db::UnitRecord& u : archive_->units()) unit_->addItem(u.serial);
  const int keep = unit_->findText(current);
  if (keep >= 0) unit_->setCurrentIndex(keep);
  stale_ = true;
  if (isVisible()) showUnit(unit_->currentText());
}

void UnitHistoryView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) showUnit(unit_->currentText());
}

bool UnitHistoryView::showUnit(const QString& serial) {
  stale_ = false;
  history_.reset();
  campaign_.reset();
  serial_ = serial;
  bool ok = true;
  if (!archive_ || serial.isEmpty()) {
    summary_->setText(archive_ ? tr("The archive holds no unit yet.") : tr("No archive open."));
  } else {
    QString why;
    history_ = db::loadUnitHistory(*archive_, serial, &why);
    if (history_) campaign_ = db::loadThermalCampaign(*archive_, serial, {}, &why);
    ok = history_.has_value() && campaign_.has_value();
    if (!ok) history_.reset();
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
  delete thermalPlot_;
  thermalPlot_ = nullptr;
  const bool temperature = axis_->currentIndex() == 1;
  thermalSummary_->setVisible(temperature);
  chartSummary_->setVisible(!temperature);
  describeChart(p);
  atTemperature_->setVisible(temperature);
  // The repeatability is the scatter about one mean: across a campaign it
  // is the temperature's doing, and the plot needs the dock's height.
  table_->setVisible(!temperature);
  thermalReport_->setEnabled(campaign_ && campaign_->fit);
  describeThermal(p);
  if (!history_ || history_->history.sessions.empty() || p < 0) return;
  QwtPlot* shown = nullptr;
  if (temperature) {
    shown = thermalPlot_ = new report::ThermalPlot(*campaign_, p, this);
    thermalPlot_->setObjectName(QStringLiteral("thermalPlot"));
    // Five entries below the plot wrap to two rows in the dock's width and
    // take the height the plot needs; on the right they take none.
    thermalPlot_->insertLegend(new QwtLegend, QwtPlot::RightLegend);
  } else {
    shown = plot_ = new report::UnitHistoryPlot(history_->history, p, this);
    plot_->setObjectName(QStringLiteral("unitHistoryPlot"));
  }
  plotArea_->addWidget(shown);
  shown->replot();
  // Again once the layout has given it its size (the table just shown or
  // hidden, the summaries' lines): drawn before, the canvas keeps the scale
  // maps of its first size and its points miss the axes' ticks.
  QTimer::singleShot(0, shown, &QwtPlot::replot);
  table_->selectRow(p);
}

void UnitHistoryView::describeThermal(int p) {
  if (!campaign_ || p < 0) {
    thermalSummary_->clear();
    return;
  }
  const db::ThermalCampaign& c = *campaign_;
  QStringList parts;
  if (!c.fit && c.plateaus < 2) {
    parts << tr("No curve: the accepted sessions with a temperature are at %n plateau(s); a thermal model "
                "needs two at least, %1 °C apart or more.",
                nullptr, c.plateaus)
                 .arg(kThermalPlateauC);
  } else if (!c.fit) {
    parts << tr("No curve: %1").arg(c.whyNoFit);
  } else {
    const ThermalModel& m = c.fit->model;
    int heating = 0, cooling = 0;
    for (const ThermalFitSession& s : c.fit->sessions) {
      heating += s.direction == ThermalDirection::Heating;
      cooling += s.direction == ThermalDirection::Cooling;
    }
    parts << tr("Thermal model over %n session(s) from %1 to %2 °C (%3 heating, %4 cooling).", nullptr,
                static_cast<int>(c.inputs.size()))
                 .arg(m.min_c, 0, 'f', 1)
                 .arg(m.max_c, 0, 'f', 1)
                 .arg(heating)
                 .arg(cooling);
    const report::ThermalParamUnit u = report::thermal_param_unit(p);
    const double k = u.si_per_unit;
    const QString unit = QString::fromLatin1(u.unit);
    if (m.order[p] == 0) {
      parts << tr("This parameter is not in the model: a session has no sigma for it.");
    } else {
      parts << tr("Order %1; at %2 °C %3 ± %4 %5; c1 = %6 ± %7 %5/°C.")
                   .arg(m.order[p])
                   .arg(m.coefficients.reference_c, 0, 'f', 1)
                   .arg(thermal_vector(m.at_reference)[p] / k, 0, 'g', 6)
                   .arg(thermal_vector(m.sigma_at_reference)[p] / k, 0, 'g', 3)
                   .arg(unit)
                   .arg(thermal_vector(m.coefficients.per_c)[p] / k, 0, 'g', 4)
                   .arg(thermal_vector(m.sigma_per_c)[p] / k, 0, 'g', 3);
      if (m.order[p] == 2)
        parts << tr("c2 = %1 ± %2 %3/°C².")
                     .arg(thermal_vector(m.coefficients.per_c2)[p] / k, 0, 'g', 4)
                     .arg(thermal_vector(m.sigma_per_c2)[p] / k, 0, 'g', 3)
                     .arg(unit);
      // At the reference the sentence before says it.
      const double t = atTemperature_->value();
      if (t != m.coefficients.reference_c) {
        QString at = tr("At %1 °C: %2 ± %3 %4.")
                         .arg(t, 0, 'f', 1)
                         .arg(thermal_vector(m.at(t))[p] / k, 0, 'g', 6)
                         .arg(thermal_vector(m.sigma_at(t))[p] / k, 0, 'g', 3)
                         .arg(unit);
        // Beyond the sessions' temperatures the polynomial extrapolates.
        if (t < m.min_c || t > m.max_c) at += QLatin1Char(' ') + tr("(extrapolated)");
        parts << at;
      }
    }
  }
  if (c.withoutTemperature > 0)
    parts << tr("%n accepted session(s) without a temperature left out.", nullptr, c.withoutTemperature);
  if (c.withoutSigma > 0)
    parts << tr("%n accepted session(s) without a sigma left out.", nullptr, c.withoutSigma);
  thermalSummary_->setText(report::joinSentences(parts));
}

void UnitHistoryView::describeChart(int p) {
  if (!history_ || history_->history.sessions.empty() || p < 0) {
    chartSummary_->clear();
    return;
  }
  const UnitHistory& h = history_->history;
  const ControlChart& c = h.charts[p];
  const int charted = static_cast<int>(h.charted.size());
  if (!c.has_limits()) {
    chartSummary_->setText(
        charted < kControlBaseline
            ? tr("Control chart: no limits yet; they come from the first %1 accepted sessions, %n more "
                 "needed.",
                 nullptr, kControlBaseline - charted)
                  .arg(kControlBaseline)
            : tr("Control chart: no limits; the first %1 accepted sessions have neither scatter nor a 1σ.")
                  .arg(kControlBaseline));
    return;
  }
  const double k = calib_param_units()[p].si_per_unit;
  const QString flagged = report::flaggedSessionsText(h, p);
  chartSummary_->setText(
      tr("Control chart: centre %1, 3σ limits %2 to %3 %4 from the first %5 accepted sessions; EWMA λ %6, L "
         "%7. "
         "%8")
          .arg(c.center / k, 0, 'g', 6)
          .arg(c.lcl / k, 0, 'g', 6)
          .arg(c.ucl / k, 0, 'g', 6)
          .arg(QString::fromLatin1(calib_param_units()[p].unit))
          .arg(c.baseline)
          .arg(kEwmaLambda)
          .arg(kEwmaL)
          .arg(
              flagged.isEmpty()
                  ? tr("No session flagged.")
                  : tr("Flagged: session(s) %1 (the ringed points; hover one for its rules).").arg(flagged)));
}

QString UnitHistoryView::exportThermalReport(const QString& fileName) const {
  if (!campaign_) return tr("No unit shown.");
  report::ThermalReportData rd;
  rd.unitSerial = serial_;
  rd.archiveName = archive_ ? archive_->path() : QString();
  rd.softwareVersion = QStringLiteral("rinscal ") + db::softwareVersion();
  rd.createdUtc = QDateTime::currentDateTimeUtc();
  rd.campaign = &*campaign_;
  return report::writeThermalPdf(rd, fileName);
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
    const QString flagged = report::flaggedSessionsText(h, p);
    const QString cells[] = {QString::fromLatin1(calib_param_names()[p]),
                             QString::fromLatin1(calib_param_units()[p].unit),
                             QString::number(r.sessions),
                             QString::number(r.mean / k, 'g', 6),
                             QString::number(r.sd / k, 'g', 4),
                             QString::number(r.mean_sigma / k, 'g', 4),
                             QString::number(r.ratio, 'f', 2),
                             outliers.join(QStringLiteral(", ")),
                             flagged};
    for (int c = 0; c < 9; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c >= 2 && c <= 6) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (!r.outliers.empty()) item->setForeground(QColor(0xa3, 0x16, 0x16));
      if (c == 8 && !flagged.isEmpty()) item->setForeground(QColor(0xb3, 0x5a, 0x00));
      table_->setItem(p, c, item);
    }
  }
  table_->resizeColumnsToContents();
}

}  // namespace rinscal::ui
