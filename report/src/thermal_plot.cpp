#include "rinscal/report/thermal_plot.h"

#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_symbol.h>

#include <QPen>
#include <algorithm>

#include "report_text.h"
#include "session_points.h"

namespace rinscal::report {
namespace {

// Warm and cool colours, and the triangle pointing the way the temperature
// went: the symbol says it where the colour is not seen (print, colour
// blindness).
const QColor kHeating(0xc0, 0x39, 0x2b), kCooling(0x1f, 0x5f, 0xbf), kUnknown(0x6b, 0x6b, 0x6b),
    kModel(0x20, 0x20, 0x20);

}  // namespace

ThermalParamUnit thermal_param_unit(int p) {
  if (p == kThermalDelayIndex) return {"us", 1e-6};
  return {calib_param_units()[p].unit, calib_param_units()[p].si_per_unit};
}

ThermalPlot::ThermalPlot(const db::ThermalCampaign& c, int p, QWidget* parent) : QwtPlot(parent) {
  const ThermalParamUnit unit = thermal_param_unit(p);
  const double k = unit.si_per_unit;
  const QString name = QString::fromLatin1(thermal_param_names()[p]);
  setTitle(name);
  setCanvasBackground(Qt::white);
  // The unit alone: the title names the parameter, and the archive dock
  // leaves the axis little height for more.
  setAxisTitle(QwtPlot::yLeft, QString::fromLatin1(unit.unit));
  setAxisTitle(QwtPlot::xBottom, Report::tr("Temperature (°C)"));
  auto* grid = new QwtPlotGrid;
  grid->setPen(QColor(0xd8, 0xd8, 0xd8), 0.0, Qt::DotLine);
  // Under everything: plateaus sit on round temperatures, and Qwt's default
  // z for a grid (10) would draw its lines over their 1-sigma bars.
  grid->setZ(0.0);
  grid->attach(this);

  if (c.fit && c.fit->model.order[p] > 0) {
    const ThermalModel& m = c.fit->model;
    // The campaign's span, and a little beyond so that the end points' bars
    // do not sit on the curve's ends; the model extrapolates no further.
    const double margin = 0.05 * (m.max_c - m.min_c);
    const double lo = m.min_c - margin, hi = m.max_c + margin;
    constexpr int kSteps = 60;
    QVector<QPointF> curve;
    QVector<QwtIntervalSample> band;
    for (int i = 0; i <= kSteps; ++i) {
      const double t = lo + (hi - lo) * i / kSteps;
      const double x = thermal_vector(m.at(t))[p] / k, s = thermal_vector(m.sigma_at(t))[p] / k;
      curve.append({t, x});
      band.append({t, x - s, x + s});
    }
    auto* sigma = new QwtPlotIntervalCurve(Report::tr("model ± 1σ"));
    sigma->setBrush(QColor(0x20, 0x20, 0x20, 0x22));
    sigma->setPen(QPen(Qt::NoPen));
    sigma->setSamples(band);
    sigma->setZ(1.0);
    sigma->attach(this);
    auto* model = new QwtPlotCurve(Report::tr("model, order %1").arg(m.order[p]));
    model->setPen(kModel, 1.2);
    model->setSamples(curve);
    model->setZ(1.5);
    model->attach(this);
  }

  QVector<QPointF> points[3];
  QVector<QwtIntervalSample> bars[3];
  for (std::size_t i = 0; i < c.inputs.size(); ++i) {
    const ThermalSessionInput& s = c.inputs[i];
    const double t = s.temperature.mean_c;
    const double x = thermal_vector(s.estimate)[p] / k, sigma = thermal_vector(s.sigma)[p] / k;
    const ThermalDirection d = c.fit ? c.fit->sessions[i].direction : ThermalDirection::Unknown;
    const int kind = d == ThermalDirection::Heating ? 0 : d == ThermalDirection::Cooling ? 1 : 2;
    points[kind].append({t, x});
    bars[kind].append({t, x - sigma, x + sigma});
  }
  attachSessionPoints(this, Report::tr("heating"), QwtSymbol::UTriangle, 8, kHeating, points[0], bars[0]);
  attachSessionPoints(this, Report::tr("cooling"), QwtSymbol::DTriangle, 8, kCooling, points[1], bars[1]);
  attachSessionPoints(this, Report::tr("direction unknown"), QwtSymbol::Ellipse, 8, kUnknown, points[2],
                      bars[2]);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  setAutoReplot(false);
}

}  // namespace rinscal::report
