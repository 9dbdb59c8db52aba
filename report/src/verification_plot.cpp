#include "rinscal/report/verification_plot.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_engine.h>
#include <qwt_series_data.h>

#include <QPen>
#include <algorithm>

#include "report_text.h"
#include "rinscal/math/units.h"

namespace rinscal::report {
namespace {

class VerificationSeries : public QwtSeriesData<QPointF> {
 public:
  using Value = double (*)(const VerificationPoint&);
  VerificationSeries(const std::vector<VerificationPoint>& series, Value value)
      : series_(series), value_(value), t0_s_(series.empty() ? 0.0 : series.front().t_s) {}
  std::size_t size() const override { return series_.size(); }
  QPointF sample(std::size_t i) const override {
    return {(series_[i].t_s - t0_s_) / units::kHour, value_(series_[i])};
  }
  QRectF boundingRect() const override { return qwtBoundingRect(*this); }

 private:
  const std::vector<VerificationPoint>& series_;
  Value value_;
  double t0_s_;
};

void addCurve(QwtPlot& plot, const QString& title, const std::vector<VerificationPoint>& series,
              VerificationSeries::Value value, const QPen& pen, int yAxis = QwtPlot::yLeft) {
  auto* curve = new QwtPlotCurve(title);
  curve->setData(new VerificationSeries(series, value));
  curve->setPen(pen);
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setYAxis(yAxis);
  curve->attach(&plot);
}

// The radial error on a log scale, floored at 0.1 m where the navigation starts from zero.
double radialM(const VerificationPoint& p) { return std::max(p.radial_error_m, 0.1); }
double predicted3SigmaM(const VerificationPoint& p) { return std::max(3.0 * p.predicted_radial_rms_m, 0.1); }
double headingArcsec(const VerificationPoint& p) { return units::to_arcsec(p.attitude_error_rad.z()); }

}  // namespace

VerificationPlot::VerificationPlot(const VerificationResult& compensated,
                                   const VerificationResult& uncompensated, Quantity quantity,
                                   QWidget* parent)
    : QwtPlot(parent) {
  setCanvasBackground(Qt::white);
  insertLegend(new QwtLegend(), QwtPlot::TopLegend);
  auto* grid = new QwtPlotGrid;
  grid->setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 0.0, Qt::DotLine));
  grid->attach(this);
  const QColor comp(0x1f, 0x5f, 0xa8), nominal(0xc0, 0x39, 0x2b), noise(0x70, 0x70, 0x70);
  setAxisTitle(QwtPlot::xBottom, Report::tr("time since the alignment (h)"));
  if (quantity == Quantity::RadialError) {
    setAxisScaleEngine(QwtPlot::yLeft, new QwtLogScaleEngine);
    setAxisTitle(QwtPlot::yLeft, Report::tr("radial error (m)"));
    addCurve(*this, Report::tr("with the parameters"), compensated.series, radialM, QPen(comp, 1.4));
    addCurve(*this, Report::tr("3× noise-limited RMS"), compensated.series, predicted3SigmaM,
             QPen(noise, 1.0, Qt::DashLine));
    addCurve(*this, Report::tr("uncompensated"), uncompensated.series, radialM, QPen(nominal, 1.4));
  } else {
    enableAxis(QwtPlot::yRight, true);
    setAxisTitle(QwtPlot::yLeft, Report::tr("heading error (arcsec)"));
    setAxisTitle(QwtPlot::yRight, Report::tr("heading error (arcsec)"));
    setAxisMaxMajor(QwtPlot::yLeft, 5);
    setAxisMaxMajor(QwtPlot::yRight, 5);
    addCurve(*this, Report::tr("with the parameters (left axis)"), compensated.series, headingArcsec,
             QPen(comp, 1.4));
    addCurve(*this, Report::tr("uncompensated (right axis)"), uncompensated.series, headingArcsec,
             QPen(nominal, 1.4), QwtPlot::yRight);
  }
  setAxisScale(QwtPlot::xBottom, 0.0, std::max(compensated.summary.navigation_s, 1.0) / units::kHour);
}

}  // namespace rinscal::report
