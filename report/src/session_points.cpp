#include "session_points.h"

#include <qwt_interval_symbol.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>

#include <QPen>

namespace rinscal::report {

void attachSessionPoints(QwtPlot* plot, const QString& name, QwtSymbol::Style style, int size,
                         const QColor& colour, const QVector<QPointF>& points,
                         const QVector<QwtIntervalSample>& bars) {
  if (points.isEmpty()) return;
  auto* curve = new QwtPlotCurve(name);
  curve->setStyle(QwtPlotCurve::NoCurve);
  curve->setSymbol(new QwtSymbol(style, QBrush(colour), QPen(colour), QSize(size, size)));
  curve->setSamples(points);
  curve->setZ(3.0);
  curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
  curve->attach(plot);
  auto* sigma = new QwtPlotIntervalCurve;
  sigma->setStyle(QwtPlotIntervalCurve::NoCurve);
  auto* bar = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
  bar->setWidth(5);
  bar->setPen(QPen(colour, 1.0));
  sigma->setSymbol(bar);
  sigma->setSamples(bars);
  sigma->setItemAttribute(QwtPlotItem::Legend, false);
  sigma->setZ(2.0);
  sigma->attach(plot);
}

}  // namespace rinscal::report
