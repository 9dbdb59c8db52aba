#include "rinscal/report/allan_plot.h"

#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QPen>
#include <algorithm>
#include <cmath>

#include "report_text.h"
#include "rinscal/math/units.h"

namespace rinscal::report {

AllanPlot::AllanPlot(const NoiseIdentification& id, int triad, QWidget* parent) : QwtPlot(parent) {
  const bool gyro = triad == 0;
  const double k = gyro ? units::to_deg_per_h(1.0) : units::to_ug(1.0);
  setTitle(gyro ? Report::tr("Gyros") : Report::tr("Accelerometers"));
  setCanvasBackground(Qt::white);
  setAxisScaleEngine(QwtPlot::xBottom, new QwtLogScaleEngine);
  setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
  setAxisTitle(QwtPlot::xBottom, Report::tr("averaging time τ (s)"));
  setAxisTitle(QwtPlot::yLeft,
               gyro ? Report::tr("Allan deviation (deg/h)") : Report::tr("Allan deviation (ug)"));
  auto* grid = new QwtPlotGrid;
  grid->setPen(QColor(0xd8, 0xd8, 0xd8), 0.0, Qt::DotLine);
  grid->enableXMin(true);
  grid->enableYMin(true);
  grid->attach(this);
  const QColor colours[3] = {QColor(0xc0, 0x39, 0x2b), QColor(0x27, 0x8e, 0x3f), QColor(0x1f, 0x5f, 0xbf)};
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const int axis = 3 * triad + a;
    QVector<QPointF> points, model;
    QVector<QwtIntervalSample> bars;
    for (const AllanPoint& p : id.curve.points) {
      const double v = p.adev[axis] * k;
      if (!(v > 0.0)) continue;
      points.append({p.tau_s, v});
      bars.append({p.tau_s, v * std::max(1e-3, 1.0 - p.relative_error), v * (1.0 + p.relative_error)});
    }
    // The fitted terms on a grid of their own, so the fit shows its slopes
    // between the octave points rather than joining them.
    if (!points.isEmpty()) {
      const double first = std::log10(points.first().x()), last = std::log10(points.last().x());
      const int n = std::max(2, static_cast<int>(std::ceil((last - first) * 10.0)) + 1);
      for (int j = 0; j < n; ++j) {
        const double tau = std::pow(10.0, first + (last - first) * j / (n - 1));
        model.append({tau, model_deviation(id.terms[axis], tau) * k});
      }
    }
    auto* curve = new QwtPlotCurve(QStringLiteral("%1 %2").arg(gyro ? "gyro" : "accel", names[a]));
    curve->setPen(colours[a], 1.2);
    curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colours[a]), QPen(colours[a]), QSize(4, 4)));
    curve->setSamples(points);
    curve->attach(this);
    auto* confidence = new QwtPlotIntervalCurve;
    confidence->setStyle(QwtPlotIntervalCurve::NoCurve);
    confidence->setSymbol(new QwtIntervalSymbol(QwtIntervalSymbol::Bar));
    confidence->setPen(colours[a], 0.8);
    confidence->setSamples(bars);
    confidence->setItemAttribute(QwtPlotItem::Legend, false);
    confidence->attach(this);
    auto* fitted = new QwtPlotCurve(Report::tr("fit %1").arg(names[a]));
    // Darker and above the data: where the fit describes the curve it lies on it.
    fitted->setPen(colours[a].darker(170), 1.4, Qt::DashLine);
    fitted->setZ(curve->z() + 1.0);
    fitted->setSamples(model);
    fitted->setItemAttribute(QwtPlotItem::Legend, false);
    fitted->attach(this);
  }
  insertLegend(new QwtLegend, QwtPlot::RightLegend);
  setAutoReplot(false);
}

}  // namespace rinscal::report
