#include "rinscal/report/convergence_plot.h"
#include "report_text.h"

#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <QPen>
#include <array>
#include <initializer_list>
#include <utility>

namespace rinscal::report {
namespace {

// One colour per parameter of a plot (at most six: the accelerometer misalignments).
const std::array<QColor, 6> kColours = {QColor(0x1f, 0x5f, 0xa8), QColor(0xc0, 0x39, 0x2b),
                                        QColor(0x23, 0x8b, 0x45), QColor(0x7d, 0x3c, 0x98),
                                        QColor(0xd3, 0x7a, 0x0b), QColor(0x5d, 0x6d, 0x7e)};

// The axis or axis pair a parameter name ends with: "gyro.bias.x" -> "x".
QString shortName(int parameter) {
  const QString name = QString::fromLatin1(calib_param_names()[parameter]);
  return name.mid(name.lastIndexOf(QLatin1Char('.')) + 1);
}

std::vector<int> range(int first, std::initializer_list<int> offsets) {
  std::vector<int> v;
  for (int o : offsets) v.push_back(first + o);
  return v;
}

}  // namespace

std::vector<ConvergenceFigure> convergenceFigures() {
  // Parameter indices in state order (calib_param_names()); made at each
  // call, in the language installed then.
  return {
      {Report::tr("Biases"),
       {{Report::tr("Gyro bias (deg/h)"), range(6, {0, 1, 2})},
        {Report::tr("Accelerometer bias (ug)"), range(24, {0, 1, 2})}}},
      {Report::tr("Scale factors"),
       {{Report::tr("Gyro scale factor (ppm)"), {0, 3, 5}},
        {Report::tr("Accelerometer scale factor (ppm)"), {9, 13, 17}}}},
      {Report::tr("Misalignments"),
       {{Report::tr("Gyro misalignment (arcsec)"), {1, 2, 4}},
        {Report::tr("Accelerometer misalignment (arcsec)"), {12, 15, 10, 16, 11, 14}}}},
      {Report::tr("Lever arms and quadratic terms"),
       {{Report::tr("Accelerometer quadratic term (ug/g^2)"), range(18, {0, 1, 2})},
        {Report::tr("Inner lever arm (mm)"), range(21, {0, 1, 2})},
        {Report::tr("Outer lever arm (mm)"), range(27, {0, 1, 2})}}},
  };
}

ConvergencePlot::ConvergencePlot(const std::vector<HistoryPoint>& history, std::vector<int> parameters,
                                 const QString& title, QWidget* parent)
    : QwtPlot(parent), history_(history), parameters_(std::move(parameters)) {
  setTitle(QwtText(title, QwtText::PlainText));
  setCanvasBackground(Qt::white);
  setAutoFillBackground(true);
  setPalette(QPalette(Qt::white));
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(this->canvas())) {
    canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
    canvas->setLineWidth(1);
  }
  unit_ = parameters_.empty() ? QString() : QString::fromLatin1(calib_param_units()[parameters_[0]].unit);
  setAxisTitle(QwtPlot::xBottom, QwtText(Report::tr("data time (s)"), QwtText::PlainText));
  setAxisTitle(QwtPlot::yLeft, QwtText(unit_, QwtText::PlainText));
  auto* grid = new QwtPlotGrid;
  grid->setMajorPen(QColor(0xd0, 0xd0, 0xd0), 0.0, Qt::DotLine);
  grid->attach(this);
  insertLegend(new QwtLegend, QwtPlot::RightLegend);
  setAxisMaxMajor(QwtPlot::yLeft, 6);
  setAxisMaxMinor(QwtPlot::yLeft, 2);
  setAxisMaxMinor(QwtPlot::xBottom, 2);
  refresh();
}

void setPlotFontSize(QwtPlot& plot, double points) {
  QFont f = plot.font();
  f.setPointSizeF(points);
  plot.setFont(f);
  QFont titleFont = f;
  titleFont.setPointSizeF(points * 1.15);
  titleFont.setBold(true);
  QwtText t = plot.title();
  t.setFont(titleFont);
  plot.setTitle(t);
  for (int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) {
    plot.setAxisFont(axis, f);
    QwtText at = plot.axisTitle(axis);
    at.setFont(f);
    plot.setAxisTitle(axis, at);
  }
  if (plot.legend()) plot.legend()->setFont(f);
}

void ConvergencePlot::setBaseFontSize(double points) { setPlotFontSize(*this, points); }

void ConvergencePlot::setReference(const std::optional<CalibVector>& reference) {
  reference_ = reference;
  for (Pass& p : passes_)
    for (std::size_t k = 0; k < parameters_.size(); ++k) {
      const double offset = reference_ ? (*reference_)[parameters_[k]] : 0.0;
      p.estimates[k]->setOffset(offset);
      p.sigmas[k]->setOffset(offset);
    }
  QwtText t = axisTitle(QwtPlot::yLeft);
  t.setText(reference_ ? Report::tr("error (%1)").arg(unit_) : unit_);
  setAxisTitle(QwtPlot::yLeft, t);
  replot();
}

void ConvergencePlot::addPass(std::size_t begin, std::size_t end, int pass, TimeDirection direction) {
  Pass p{begin, end, {}, {}};
  const bool reverse = direction == TimeDirection::Reverse;
  bool hasForward = false;
  for (const Pass& q : passes_)
    hasForward = hasForward || history_[q.begin].direction == TimeDirection::Forward;
  for (std::size_t k = 0; k < parameters_.size(); ++k) {
    const int param = parameters_[k];
    const int state = idx::CALIB + param;
    const double unit = calib_param_units()[param].si_per_unit;
    const QColor colour = kColours[k % kColours.size()];

    auto* band = new QwtPlotIntervalCurve(QwtText(shortName(param), QwtText::PlainText));
    QColor fill = colour;
    fill.setAlpha(reverse ? 20 : 42);
    band->setBrush(fill);
    band->setPen(QPen(Qt::NoPen));
    band->setItemAttribute(QwtPlotItem::Legend, false);
    band->setItemAttribute(QwtPlotItem::AutoScale, false);  // the prior sigma would dwarf the estimates
    band->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    auto* sigma = new HistorySigmaSeries(history_, begin, end, state, unit);
    if (reference_) sigma->setOffset((*reference_)[param]);
    band->setData(sigma);
    band->setZ(10 + pass);
    band->attach(this);

    auto* curve = new QwtPlotCurve(QwtText(shortName(param), QwtText::PlainText));
    QPen pen(colour, 1.3, reverse ? Qt::DotLine : Qt::SolidLine);
    pen.setCapStyle(Qt::FlatCap);
    curve->setPen(pen);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    // The legend names each parameter once, by its curve of the first forward pass.
    curve->setItemAttribute(QwtPlotItem::Legend, !reverse && !hasForward);
    auto* estimate = new HistoryEstimateSeries(history_, begin, end, state, unit);
    if (reference_) estimate->setOffset((*reference_)[param]);
    curve->setData(estimate);
    curve->setZ(20 + pass);
    curve->attach(this);
    p.estimates.push_back(estimate);
    p.sigmas.push_back(sigma);
  }
  passes_.push_back(std::move(p));
}

void ConvergencePlot::reset() {
  detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
  passes_.clear();
  refresh();
}

void ConvergencePlot::refresh() {
  // Passes are contiguous in the history (processing order); extend the last
  // one, then add the ones that started since.
  std::size_t i = passes_.empty() ? 0 : passes_.back().end;
  if (!passes_.empty()) {
    Pass& last = passes_.back();
    const int pass = history_[last.begin].pass;
    while (i < history_.size() && history_[i].pass == pass) ++i;
    last.end = i;
    for (auto* s : last.estimates) s->setEnd(i);
    for (auto* s : last.sigmas) s->setEnd(i);
  }
  while (i < history_.size()) {
    const std::size_t begin = i;
    const int pass = history_[i].pass;
    while (i < history_.size() && history_[i].pass == pass) ++i;
    addPass(begin, i, pass, history_[begin].direction);
  }
  replot();
}

}  // namespace rinscal::report
