#pragma once
// One kind of session in a parameter's plot (the unit history, the thermal
// model): its estimates as symbols, a legend entry, and their 1-sigma bars
// under them.

#include <qwt_plot.h>
#include <qwt_samples.h>
#include <qwt_symbol.h>

#include <QColor>
#include <QPointF>
#include <QString>
#include <QVector>

namespace rinscal::report {

void attachSessionPoints(QwtPlot* plot, const QString& name, QwtSymbol::Style style, int size,
                         const QColor& colour, const QVector<QPointF>& points,
                         const QVector<QwtIntervalSample>& bars);

}  // namespace rinscal::report
