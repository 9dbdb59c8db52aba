#include "rinscal/report/fleet_plot.h"

#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_scale_draw.h>

#include <QPen>
#include <algorithm>

#include "report_text.h"
#include "session_points.h"

namespace rinscal::report {
namespace {

const QColor kUnit(0x1f, 0x5f, 0xbf), kOutlier(0xc0, 0x39, 0x2b);

// The units' serials at their whole positions, nothing between them.
class SerialScaleDraw : public QwtScaleDraw {
 public:
  explicit SerialScaleDraw(QStringList serials) : serials_(std::move(serials)) {
    setLabelRotation(-40.0);
    setLabelAlignment(Qt::AlignLeft | Qt::AlignBottom);
  }
  QwtText label(double v) const override {
    const int i = static_cast<int>(std::lround(v));
    return std::abs(v - i) < 1e-6 && i >= 0 && i < serials_.size() ? QwtText(serials_[i]) : QwtText();
  }

 private:
  QStringList serials_;
};

}  // namespace

FleetPlot::FleetPlot(const FleetSummary& f, const QStringList& serials, int p, QWidget* parent)
    : QwtPlot(parent) {
  const ParamUnit unit = calib_param_units()[p];
  const double k = unit.si_per_unit;
  // The parameter and its unit above, not along the axis: the plot is short.
  setTitle(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(calib_param_names()[p]),
                                         QString::fromLatin1(unit.unit)));
  setCanvasBackground(Qt::white);
  setAxisScaleDraw(QwtPlot::xBottom, new SerialScaleDraw(serials));
  const int n = static_cast<int>(f.units.size());
  // A tick per unit up to 30; beyond that Qwt's own spacing, labels where they fall on a unit.
  if (n > 0 && n <= 30) setAxisScale(QwtPlot::xBottom, -0.5, n - 0.5, 1.0);
  setAxisMaxMinor(QwtPlot::xBottom, 0);
  auto* grid = new QwtPlotGrid;
  grid->setPen(QColor(0xd8, 0xd8, 0xd8), 0.0, Qt::DotLine);
  grid->enableX(false);
  grid->attach(this);

  const FleetParameter& r = f.parameters[p];
  QVector<QPointF> points[2];
  QVector<QwtIntervalSample> bars[2];
  for (int i = 0; i < n; ++i) {
    const double x = f.units[i].estimate.value.to_vector()[p] / k;
    const double sigma = f.units[i].estimate.sigma->to_vector()[p] / k;
    const bool out = std::find(r.outliers.begin(), r.outliers.end(), i) != r.outliers.end();
    points[out].append({static_cast<double>(i), x});
    bars[out].append({static_cast<double>(i), x - sigma, x + sigma});
  }
  if (n > 0) {
    const double lo = -0.5, hi = n - 0.5, m = r.median / k, w = kFleetZ * r.scale / k;
    auto* band = new QwtPlotIntervalCurve(Report::tr("median ± %1 × robust sd").arg(kFleetZ));
    band->setBrush(QColor(0x1f, 0x5f, 0xbf, 0x22));
    band->setPen(QPen(Qt::NoPen));
    band->setSamples(QVector<QwtIntervalSample>{{lo, m - w, m + w}, {hi, m - w, m + w}});
    band->attach(this);
    auto* median = new QwtPlotCurve(Report::tr("median"));
    median->setPen(kUnit.darker(130), 1.0, Qt::DashLine);
    median->setSamples(QVector<QPointF>{{lo, m}, {hi, m}});
    median->attach(this);
  }
  attachSessionPoints(this, Report::tr("unit ± 1σ"), QwtSymbol::Ellipse, 6, kUnit, points[0], bars[0]);
  attachSessionPoints(this, Report::tr("stands out"), QwtSymbol::Ellipse, 6, kOutlier, points[1], bars[1]);
  // No legend: in the archive dock's height it would take the points' room.
  setToolTip(Report::tr("Each unit's value with its 1σ bar; dashed, the median; shaded, the median ± %1 × "
                        "the robust sd, beyond which a unit stands out (red).")
                 .arg(kFleetZ));
  setAutoReplot(false);
}

}  // namespace rinscal::report
