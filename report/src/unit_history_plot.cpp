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
#include <qwt_scale_widget.h>
#include <qwt_symbol.h>

#include <QFontMetrics>
#include <QHelpEvent>
#include <QPen>
#include <QStringList>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <vector>

#include "report_text.h"
#include "session_points.h"

namespace rinscal::report {
namespace {

const QColor kAccepted(0x1f, 0x5f, 0xbf), kRejected(0x9a, 0x9a, 0x9a), kOutlier(0xc0, 0x39, 0x2b);
const QColor kLimit(0xc0, 0x39, 0x2b), kViolation(0xe6, 0x7e, 0x22);
constexpr int kTooltipPx = 8;  // how near the pointer a ringed point answers

// A horizontal line over the sessions' dates.
QwtPlotCurve* attachLevel(QwtPlot* plot, const QString& title, double first, double last, double y,
                          const QPen& pen) {
  auto* c = new QwtPlotCurve(title);
  c->setPen(pen);
  c->setLegendAttribute(QwtPlotCurve::LegendShowLine);
  c->setSamples(QVector<QPointF>{{first, y}, {last, y}});
  c->attach(plot);
  return c;
}

}  // namespace

QString controlRuleName(ControlRule rule) {
  switch (rule) {
    case ControlRule::Beyond3Sigma:
      return Report::tr("1 beyond 3σ");
    case ControlRule::TwoOfThreeBeyond2Sigma:
      return Report::tr("2 of 3 beyond 2σ (same side)");
    case ControlRule::FourOfFiveBeyond1Sigma:
      return Report::tr("4 of 5 beyond 1σ (same side)");
    case ControlRule::EightOnOneSide:
      return Report::tr("8 in a row on one side");
    case ControlRule::SixTrending:
      return Report::tr("6 in a row trending");
    case ControlRule::EwmaBeyondLimit:
      return Report::tr("EWMA beyond its limit");
  }
  return {};
}

QString flaggedSessionsText(const UnitHistory& h, int p) {
  std::vector<int> points;
  for (const ControlViolation& v : h.charts[p].violations)
    if (points.empty() || points.back() != v.point) points.push_back(v.point);
  const auto label = [&](int point) { return QString::fromStdString(h.sessions[h.charted[point]].label); };
  QStringList runs;
  for (std::size_t i = 0; i < points.size();) {
    std::size_t j = i;
    while (j + 1 < points.size() && points[j + 1] == points[j] + 1) ++j;
    runs << (j == i ? label(points[i]) : label(points[i]) + QStringLiteral("–") + label(points[j]));
    i = j + 1;
  }
  return runs.join(QStringLiteral(", "));
}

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
  const ControlChart& c = h.charts[p];
  const double first = h.sessions.empty() ? 0.0 : h.sessions.front().time_s * 1000.0;
  const double last = h.sessions.empty() ? 0.0 : h.sessions.back().time_s * 1000.0;
  if (c.has_limits()) {
    attachLevel(this, Report::tr("centre"), first, last, c.center / k, QPen(kAccepted.darker(130), 1.0));
    attachLevel(this, Report::tr("UCL, LCL"), first, last, c.ucl / k, QPen(kLimit, 1.0, Qt::DashLine));
    attachLevel(this, Report::tr("LCL"), first, last, c.lcl / k, QPen(kLimit, 1.0, Qt::DashLine))
        ->setItemAttribute(QwtPlotItem::Legend, false);
    // Between the baseline's last session and the next: the limits' data ends there.
    auto* end = new QwtPlotMarker(Report::tr("end of baseline"));
    end->setLineStyle(QwtPlotMarker::VLine);
    end->setLinePen(QColor(0x70, 0x70, 0x70), 1.0, Qt::DotLine);
    const double lastBaseline = h.sessions[h.charted[c.baseline - 1]].time_s * 1000.0;
    const double next = c.baseline < static_cast<int>(h.charted.size())
                            ? h.sessions[h.charted[c.baseline]].time_s * 1000.0
                            : lastBaseline;
    end->setXValue(0.5 * (lastBaseline + next));
    end->setItemAttribute(QwtPlotItem::Legend, true);
    end->attach(this);
  } else if (r.sessions > 0 && !h.sessions.empty()) {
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
  // Rings over the points, drawn last so that no bar hides them.
  QVector<QPointF> rung;
  for (const ControlViolation& v : c.violations) {
    const UnitSession& s = h.sessions[h.charted[v.point]];
    const QPointF at(s.time_s * 1000.0, c.values[v.point] / k);
    if (!rung.isEmpty() && rung.back() == at) {
      violations_.back().text += QStringLiteral("; ") + controlRuleName(v.rule);
      continue;
    }
    rung.append(at);
    violations_.append(
        {at, Report::tr("Session %1: %2").arg(QString::fromStdString(s.label), controlRuleName(v.rule))});
  }
  if (!rung.isEmpty()) {
    auto* ring = new QwtPlotCurve(Report::tr("flagged"));
    ring->setStyle(QwtPlotCurve::NoCurve);
    ring->setSymbol(new QwtSymbol(QwtSymbol::Diamond, Qt::NoBrush, QPen(kViolation, 2.0), QSize(13, 13)));
    ring->setLegendAttribute(QwtPlotCurve::LegendShowSymbol);
    ring->setSamples(rung);
    ring->setZ(100.0);
    ring->attach(this);
  }
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  setAutoReplot(false);
}

QString UnitHistoryPlot::violationAt(const QPoint& pos) const {
  const QwtScaleMap x = canvasMap(QwtPlot::xBottom), y = canvasMap(QwtPlot::yLeft);
  for (const Violation& v : violations_) {
    const QPointF at(x.transform(v.at.x()), y.transform(v.at.y()));
    if (std::abs(at.x() - pos.x()) <= kTooltipPx && std::abs(at.y() - pos.y()) <= kTooltipPx) return v.text;
  }
  return {};
}

bool UnitHistoryPlot::eventFilter(QObject* object, QEvent* event) {
  if (object == canvas() && event->type() == QEvent::ToolTip) {
    const auto* help = static_cast<QHelpEvent*>(event);
    const QString text = violationAt(help->pos());
    if (text.isEmpty())
      QToolTip::hideText();
    else
      QToolTip::showText(help->globalPos(), text, canvas());
    return true;
  }
  return QwtPlot::eventFilter(object, event);
}

void UnitHistoryPlot::replot() {
  // A label is at most "2026-01-01"; two characters between labels.
  const QFontMetrics fm(axisWidget(QwtPlot::xBottom)->font());
  const int label = fm.horizontalAdvance(QStringLiteral("2026-01-01")) + 2 * fm.averageCharWidth();
  const int room = width() - axisWidget(QwtPlot::yLeft)->sizeHint().width();
  setAxisMaxMajor(QwtPlot::xBottom, std::max(2, room / label));
  QwtPlot::replot();
}

}  // namespace rinscal::report
