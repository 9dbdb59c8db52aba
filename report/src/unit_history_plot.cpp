#include "rinscal/report/unit_history_plot.h"

#include <qwt_date.h>
#include <qwt_date_scale_draw.h>
#include <qwt_date_scale_engine.h>
#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>

#include <QPen>
#include <algorithm>

#include "report_text.h"
#include "session_points.h"

namespace rinscal::report {
namespace {

const QColor kAccepted(0x1f, 0x5f, 0xbf), kRejected(0x9a, 0x9a, 0x9a), kOutlier(0xc0, 0x39, 0x2b);

}  // namespace

UnitHistoryPlot::UnitHistoryPlot(const UnitHistory& h, int p, QWidget* parent) : QwtPlot(parent) {
  const ParamUnit unit = calib_param_units()[p];
  const double k = unit.si_per_unit;
  setTitle(QString::fromLatin1(calib_param_names()[p]));
  setCanvasBackground(Qt::white);
  setAxisTitle(QwtPlot::yLeft, QStringLiteral("%1 (%2)").arg(QString::fromLatin1(calib_param_names()[p]),
                                                             QString::fromLatin1(unit.unit)));
  auto* dates = new QwtDateScaleDraw(Qt::UTC);
  dates->setDateFormat(QwtDate::Day, QStringLiteral("yyyy-MM-dd"));
  dates->setDateFormat(QwtDate::Week, QStringLiteral("yyyy-MM-dd"));
  dates->setDateFormat(QwtDate::Month, QStringLiteral("yyyy-MM"));
  setAxisScaleDraw(QwtPlot::xBottom, dates);
  setAxisScaleEngine(QwtPlot::xBottom, new QwtDateScaleEngine(Qt::UTC));
  auto* grid = new QwtPlotGrid;
  grid->setPen(QColor(0xd8, 0xd8, 0xd8), 0.0, Qt::DotLine);
  grid->attach(this);

  const Repeatability& r = h.parameters[p];
  QVector<QPointF> points[3];
  QVector<QwtIntervalSample> bars[3];
  for (int i = 0; i < static_cast<int>(h.sessions.size()); ++i) {
    const UnitSession& s = h.sessions[i];
    const double t = s.time_s * 1000.0;  // QwtDate: milliseconds since the epoch
    const double x = s.estimate.value.to_vector()[p] / k;
    const double sigma = s.estimate.sigma ? s.estimate.sigma->to_vector()[p] / k : 0.0;
    const bool outlier = std::find(r.outliers.begin(), r.outliers.end(), i) != r.outliers.end();
    const int kind = outlier ? 2 : s.accepted ? 0 : 1;
    points[kind].append({t, x});
    bars[kind].append({t, x - sigma, x + sigma});
  }
  if (r.sessions > 0 && !h.sessions.empty()) {
    const double first = h.sessions.front().time_s * 1000.0, last = h.sessions.back().time_s * 1000.0;
    auto* band = new QwtPlotIntervalCurve(Report::tr("accepted mean ± sd"));
    band->setBrush(QColor(0x1f, 0x5f, 0xbf, 0x22));
    band->setPen(QPen(Qt::NoPen));
    band->setSamples(QVector<QwtIntervalSample>{{first, (r.mean - r.sd) / k, (r.mean + r.sd) / k},
                                                {last, (r.mean - r.sd) / k, (r.mean + r.sd) / k}});
    band->attach(this);
    auto* mean = new QwtPlotCurve(Report::tr("accepted mean"));
    mean->setPen(kAccepted.darker(130), 1.0, Qt::DashLine);
    mean->setSamples(QVector<QPointF>{{first, r.mean / k}, {last, r.mean / k}});
    mean->setItemAttribute(QwtPlotItem::Legend, false);
    mean->attach(this);
  }
  attachSessionPoints(this, Report::tr("accepted ± 1σ"), QwtSymbol::Ellipse, 6, kAccepted, points[0],
                      bars[0]);
  attachSessionPoints(this, Report::tr("rejected"), QwtSymbol::Ellipse, 6, kRejected, points[1], bars[1]);
  attachSessionPoints(this, Report::tr("outlier"), QwtSymbol::Ellipse, 6, kOutlier, points[2], bars[2]);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  setAutoReplot(false);
}

}  // namespace rinscal::report
