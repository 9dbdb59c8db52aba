#include "rinscal/ui/calibration/convergence_view.h"

#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_picker_machine.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_renderer.h>
#include <qwt_plot_zoomer.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QTabWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "rinscal/report/calibration_text.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/ui/window/dialog_provider.h"

namespace rinscal::ui {
namespace {

// The value under the cursor: data time and the plot's unit.
class ValuePicker : public QwtPlotPicker {
 public:
  ValuePicker(QWidget* canvas, QString unit)
      : QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOn, canvas),
        unit_(std::move(unit)) {
    setStateMachine(new QwtPickerTrackerMachine);
    setTrackerPen(QPen(QColor(0x20, 0x20, 0x20)));
  }

 protected:
  QwtText trackerTextF(const QPointF& pos) const override {
    QwtText t(QStringLiteral("t = %1 s\n%2 %3").arg(pos.x(), 0, 'f', 1).arg(pos.y(), 0, 'g', 5).arg(unit_),
              QwtText::PlainText);
    QColor bg(Qt::white);
    bg.setAlpha(220);
    t.setBackgroundBrush(bg);
    return t;
  }

 private:
  QString unit_;
};

QString itemTitle(const QwtPlotItem* item) { return item->title().text(); }

}  // namespace

ConvergenceView::ConvergenceView(DialogProvider* dialogs, QWidget* parent)
    : QWidget(parent), dialogs_(dialogs) {
  setObjectName(QStringLiteral("convergenceView"));
  auto* top = new QHBoxLayout;
  status_ = new QLabel(tr("No calibration yet: run one, or open a session from the archive."), this);
  status_->setObjectName(QStringLiteral("convergenceStatus"));
  // Never widens the dock, and wraps to be read whole.
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  status_->setWordWrap(true);
  showError_ = new QCheckBox(tr("Error against truth"), this);
  showError_->setObjectName(QStringLiteral("showErrorCheck"));
  showError_->setToolTip(tr("Simulated sessions: plot estimate minus the simulated truth"));
  showError_->setEnabled(false);
  auto* resetZoomButton = new QToolButton(this);
  resetZoomButton->setObjectName(QStringLiteral("resetZoomButton"));
  resetZoomButton->setText(tr("Reset zoom"));
  resetZoomButton->setToolTip(tr("Left drag zooms, right click zooms out, middle drag pans"));
  auto* exportButton = new QToolButton(this);
  exportButton->setObjectName(QStringLiteral("exportPlotButton"));
  exportButton->setText(tr("Export plot"));
  exportButton->setPopupMode(QToolButton::InstantPopup);
  auto* exportMenu = new QMenu(exportButton);
  exportButton->setMenu(exportMenu);
  top->addWidget(status_, 1);
  top->addWidget(showError_, 0, Qt::AlignTop);
  // The plot's buttons in a row of their own: beside the status and the
  // check box they would widen the dock past its first-start share.
  auto* plotButtons = new QHBoxLayout;
  plotButtons->addWidget(resetZoomButton);
  plotButtons->addWidget(exportButton);
  plotButtons->addStretch(1);

  // One tab per figure: a figure's plots need the height, and the dock may be narrow.
  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("figureTabs"));
  tabs_->setDocumentMode(true);
  const auto& figures = report::convergenceFigures();
  for (std::size_t f = 0; f < figures.size(); ++f) {
    auto* box = new QWidget(tabs_);
    auto* v = new QVBoxLayout(box);
    v->setContentsMargins(2, 6, 2, 2);
    v->setSpacing(6);
    for (const auto& [title, params] : figures[f].plots) {
      auto* plot = new report::ConvergencePlot(history_, params, title, box);
      plot->setObjectName(QStringLiteral("convergencePlot%1").arg(plots_.size()));
      plot->setBaseFontSize(8.0);
      plot->setMinimumHeight(120);
      auto* legend = new QwtLegend;
      legend->setDefaultItemMode(QwtLegendData::Checkable);
      plot->insertLegend(legend, QwtPlot::TopLegend);
      legend->setFont(plot->font());
      const int index = static_cast<int>(plots_.size());
      connect(legend, &QwtLegend::checked, this, [this, plot, index](const QVariant& info, bool on, int) {
        if (QwtPlotItem* item = plot->infoToItem(info)) setCurveVisible(index, itemTitle(item), on);
      });
      auto* zoomer = new QwtPlotZoomer(plot->canvas());
      zoomer->setTrackerMode(QwtPicker::AlwaysOff);
      zoomer->setRubberBandPen(QPen(QColor(0x1f, 0x5f, 0xa8), 1, Qt::DashLine));
      zoomer->setMousePattern(QwtEventPattern::MouseSelect3, Qt::RightButton, Qt::ShiftModifier);
      // Back at the base: autoscale again, so a live run keeps growing into view.
      connect(zoomer, &QwtPlotZoomer::zoomed, plot, [plot, zoomer](const QRectF&) {
        if (zoomer->zoomRectIndex() == 0) {
          plot->setAxisAutoScale(QwtPlot::xBottom);
          plot->setAxisAutoScale(QwtPlot::yLeft);
          plot->replot();
        }
      });
      auto* panner = new QwtPlotPanner(plot->canvas());
      panner->setMouseButton(Qt::MiddleButton);
      new ValuePicker(plot->canvas(), QString::fromLatin1(calib_param_units()[params.front()].unit));
      v->addWidget(plot, 1);
      plots_.push_back(plot);
      hidden_.emplace_back();
      QAction* a = exportMenu->addAction(title + QStringLiteral("..."));
      connect(a, &QAction::triggered, this, [this, index] { promptExport(index); });
    }
    tabs_->addTab(box, tr("Fig. %1 \u00b7 %2").arg(f + 1).arg(figures[f].caption));
  }
  temperature_ = new QwtPlot(tabs_);
  temperature_->setObjectName(QStringLiteral("temperaturePlot"));
  temperature_->setCanvasBackground(Qt::white);
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(temperature_->canvas()))
    canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
  auto* grid = new QwtPlotGrid;
  grid->setPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
  grid->attach(temperature_);
  temperature_->setAxisTitle(QwtPlot::yLeft, QwtText(QStringLiteral("\u00b0C"), QwtText::PlainText));
  temperature_->setAxisTitle(QwtPlot::xBottom,
                             QwtText(tr("time since the first sample (s)"), QwtText::PlainText));
  new ValuePicker(temperature_->canvas(), QStringLiteral("\u00b0C"));
  report::setPlotFontSize(*temperature_, 8.0);
  tabs_->addTab(temperature_, tr("Temperature"));
  setTemperature({}, nullptr);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  layout->addLayout(top);
  layout->addLayout(plotButtons);
  layout->addWidget(tabs_, 1);

  redraw_ = new QTimer(this);
  redraw_->setSingleShot(true);
  redraw_->setInterval(40);  // 25 Hz at most
  connect(redraw_, &QTimer::timeout, this, &ConvergenceView::refreshNow);
  connect(showError_, &QCheckBox::toggled, this, &ConvergenceView::setShowError);
  connect(resetZoomButton, &QToolButton::clicked, this, &ConvergenceView::resetZoom);
}

void ConvergenceView::setTemperature(const SessionTemperature& summary,
                                     const std::vector<ImuSample>* samples) {
  temperature_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  QVector<QPointF> points;
  std::size_t readings = 0;
  if (samples)
    for (const ImuSample& s : *samples) readings += s.has_temperature();
  if (readings > 0) {
    // Means of equal runs of readings: a 30-minute 1000 Hz log is 1.8 million.
    const std::size_t per = (readings + kTemperaturePoints - 1) / kTemperaturePoints;
    const double t0 = samples->front().t_s;
    double st = 0.0, sy = 0.0;
    std::size_t n = 0;
    for (const ImuSample& s : *samples) {
      if (!s.has_temperature()) continue;
      st += s.t_s - t0;
      sy += s.temperature_c;
      if (++n == per) {
        points.append({st / n, sy / n});
        st = sy = 0.0;
        n = 0;
      }
    }
    if (n > 0) points.append({st / n, sy / n});
    auto* c = new QwtPlotCurve(tr("IMU temperature"));
    c->setPen(QColor(200, 110, 0), 1.5);
    c->setSamples(points);
    c->attach(temperature_);
  }
  QString title = tr("Temperature: %1").arg(report::temperatureText(summary));
  if (summary.known() && points.isEmpty())
    title += QStringLiteral("\n") + tr("(the log's samples are not open here)");
  QwtText text(title, QwtText::PlainText);
  text.setRenderFlags(Qt::AlignHCenter | Qt::TextWordWrap);  // the dock may be narrow
  temperature_->setTitle(text);
  report::setPlotFontSize(*temperature_, 8.0);
  temperature_->replot();
}

void ConvergenceView::setRedrawIntervalMs(int ms) { redraw_->setInterval(ms); }

void ConvergenceView::clear() {
  redraw_->stop();
  history_.clear();
  for (report::ConvergencePlot* p : plots_) p->reset();
  status_->setText(tr("Waiting for the first estimates..."));
}

void ConvergenceView::append(const std::vector<HistoryPoint>& points) {
  history_.insert(history_.end(), points.begin(), points.end());
  if (!redraw_->isActive()) redraw_->start();  // coalesce: one redraw per interval
}

void ConvergenceView::setHistory(std::vector<HistoryPoint> history) {
  redraw_->stop();
  history_ = std::move(history);
  for (report::ConvergencePlot* p : plots_) p->reset();
  refreshNow();
}

void ConvergenceView::refreshNow() {
  auto legendItems = [](const report::ConvergencePlot* p) {
    int n = 0;
    for (const QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotCurve))
      n += item->testItemAttribute(QwtPlotItem::Legend);
    return n;
  };
  for (report::ConvergencePlot* p : plots_) {
    const int items = legendItems(p);
    p->refresh();
    syncLegend(p);
    // New legend items (the first forward pass): lay the plot out now, not at the next layout request.
    if (legendItems(p) != items) {
      p->updateLayout();
      p->replot();
    }
  }
  ++refreshes_;
  if (history_.empty()) return;
  int passes = 0;
  for (std::size_t i = 0; i < history_.size(); ++i)
    if (i == 0 || history_[i].pass != history_[i - 1].pass) ++passes;
  const HistoryPoint& last = history_.back();
  status_->setText(
      tr("%n point(s), %1 pass(es); latest: %2 pass at t = %3 s", nullptr, static_cast<int>(history_.size()))
          .arg(passes)
          .arg(last.direction == TimeDirection::Reverse ? tr("reverse") : tr("forward"))
          .arg(last.t_s, 0, 'f', 0));
}

void ConvergenceView::syncLegend(report::ConvergencePlot* plot) {
  const auto index = static_cast<std::size_t>(std::find(plots_.begin(), plots_.end(), plot) - plots_.begin());
  const std::vector<QString>& hidden = hidden_[index];
  auto* legend = qobject_cast<QwtLegend*>(plot->legend());
  for (QwtPlotItem* item : plot->itemList()) {
    const int rtti = item->rtti();
    if (rtti != QwtPlotItem::Rtti_PlotCurve && rtti != QwtPlotItem::Rtti_PlotIntervalCurve) continue;
    const bool visible = std::find(hidden.begin(), hidden.end(), itemTitle(item)) == hidden.end();
    if (item->isVisible() != visible) item->setVisible(visible);
    if (legend && item->testItemAttribute(QwtPlotItem::Legend))
      if (auto* label = qobject_cast<QwtLegendLabel*>(legend->legendWidget(plot->itemToInfo(item))))
        label->setChecked(visible);
  }
}

void ConvergenceView::setCurveVisible(int plot, const QString& title, bool visible) {
  if (plot < 0 || plot >= static_cast<int>(plots_.size())) return;
  std::vector<QString>& hidden = hidden_[static_cast<std::size_t>(plot)];
  hidden.erase(std::remove(hidden.begin(), hidden.end(), title), hidden.end());
  if (!visible) hidden.push_back(title);
  syncLegend(plots_[static_cast<std::size_t>(plot)]);
  plots_[static_cast<std::size_t>(plot)]->replot();
}

void ConvergenceView::setTruth(const std::optional<ImuErrors>& truth) {
  truth_ = truth;
  showError_->setEnabled(truth.has_value());
  if (!truth && showError_->isChecked())
    showError_->setChecked(false);
  else
    setShowError(showError_->isChecked());
}

void ConvergenceView::setShowError(bool on) {
  const std::optional<CalibVector> reference =
      on && truth_ ? std::optional<CalibVector>(truth_->to_vector()) : std::nullopt;
  for (report::ConvergencePlot* p : plots_) p->setReference(reference);
  if (showError_->isChecked() != (on && truth_)) showError_->setChecked(on && truth_);
  resetZoom();
}

void ConvergenceView::resetZoom() {
  for (report::ConvergencePlot* p : plots_) {
    if (auto* zoomer = p->canvas()->findChild<QwtPlotZoomer*>()) zoomer->zoom(0);
    p->setAxisAutoScale(QwtPlot::xBottom);
    p->setAxisAutoScale(QwtPlot::yLeft);
    p->replot();
  }
}

QString ConvergenceView::exportPlot(int plot, const QString& fileName) {
  if (plot < 0 || plot >= static_cast<int>(plots_.size())) return tr("no plot %1").arg(plot);
  const QString suffix = QFileInfo(fileName).suffix().toLower();
  if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") && suffix != QLatin1String("pdf"))
    return tr("%1: choose a .png, .svg or .pdf file").arg(fileName);
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
  renderer.renderDocument(plots_[static_cast<std::size_t>(plot)], fileName, suffix, QSizeF(180, 100), 150);
  if (!QFileInfo::exists(fileName) || QFileInfo(fileName).size() == 0)
    return tr("%1: cannot write").arg(fileName);
  return {};
}

void ConvergenceView::promptExport(int plot) {
  QString f = dialogs_->saveFileName(this, tr("Export plot"), QString(),
                                     tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
  if (f.isEmpty()) return;
  if (QFileInfo(f).suffix().isEmpty()) f += QStringLiteral(".png");
  const QString err = exportPlot(plot, f);
  if (!err.isEmpty()) dialogs_->error(this, tr("Cannot export the plot"), err);
}

}  // namespace rinscal::ui
