#include "rinscal/report/verification_plot.h"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_scale_engine.h>
#include <qwt_series_data.h>

#include <QPen>
#include <algorithm>

#include "report_text.h"
#include "rinscal/math/units.h"
#include "rinscal/verification/consistency.h"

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

// The band from the plot's floor up to k times the RMS radial error predicted with the calibration's
// uncertainty.
class BandSeries : public QwtSeriesData<QwtIntervalSample> {
 public:
  BandSeries(const std::vector<VerificationPoint>& series, double k)
      : series_(series), k_(k), t0_s_(series.empty() ? 0.0 : series.front().t_s) {}
  std::size_t size() const override { return series_.size(); }
  QwtIntervalSample sample(std::size_t i) const override {
    const VerificationPoint& p = series_[i];
    return {(p.t_s - t0_s_) / units::kHour, kFloorM,
            std::max(k_ * p.predicted_radial_rms_with_calibration_m, kFloorM)};
  }
  QRectF boundingRect() const override { return qwtBoundingRect(*this); }
  static constexpr double kFloorM = 0.1;

 private:
  const std::vector<VerificationPoint>& series_;
  double k_;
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
double radialM(const VerificationPoint& p) { return std::max(p.radial_error_m, BandSeries::kFloorM); }
double predicted3SigmaM(const VerificationPoint& p) {
  return std::max(3.0 * p.predicted_radial_rms_m, BandSeries::kFloorM);
}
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
    if (compensated.summary.with_calibration) {
      auto* band =
          new QwtPlotIntervalCurve(Report::tr("%1σ with the calibration").arg(kConsistencySigma, 0, 'g', 3));
      band->setData(new BandSeries(compensated.series, kConsistencySigma));
      band->setPen(QPen(QColor(0x1f, 0x5f, 0xa8, 0x90), 0.8));
      band->setBrush(QColor(0x1f, 0x5f, 0xa8, 0x30));
      band->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      band->setZ(-1.0);  // under the curves
      band->attach(this);
    }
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
