#include "rinscal/ui/import/preview_plot.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_series_data.h>

#include <QPen>
#include <QVBoxLayout>
#include <utility>

#include "rinscal/math/units.h"
#include "rinscal/report/convergence_plot.h"

namespace rinscal::ui {

namespace {

enum class Quantity { Gyro, Accel, Outer, Inner, Temperature };

// One quantity of the preview's samples against time since the first sample.
class PreviewSeries : public QwtSeriesData<QPointF> {
 public:
  PreviewSeries(std::shared_ptr<const ImportPreview> preview, Quantity q, int axis)
      : preview_(std::move(preview)), q_(q), axis_(axis) {
    d_boundingRect = qwtBoundingRect(*this);  // the samples do not change
  }
  size_t size() const override { return preview_->samples.size(); }
  QPointF sample(size_t i) const override {
    const std::vector<ImuSample>& s = preview_->samples;
    const double t = s[i].t_s - s.front().t_s;
    // The interval ending at the stamp; the first sample's is the nominal one (docs/formats.md).
    const double dt_s = i > 0 ? s[i].t_s - s[i - 1].t_s : 1.0 / preview_->header.rate_hz;
    switch (q_) {
      case Quantity::Gyro:
        return {t, units::to_deg_per_s(s[i].dtheta_rad[axis_] / dt_s)};
      case Quantity::Accel:
        return {t, s[i].dv_m_s[axis_] / dt_s};
      case Quantity::Outer:
        return {t, units::to_deg(s[i].outer_rad)};
      case Quantity::Temperature:
        return {t, s[i].temperature_c};
      case Quantity::Inner:
        break;
    }
    return {t, units::to_deg(s[i].inner_rad)};
  }
  QRectF boundingRect() const override { return d_boundingRect; }

 private:
  std::shared_ptr<const ImportPreview> preview_;
  Quantity q_;
  int axis_;
};

QwtPlot* newPlot(QWidget* parent, const QString& title, const QString& unit) {
  auto* p = new QwtPlot(parent);
  p->setTitle(QwtText(title, QwtText::PlainText));
  p->setAxisTitle(QwtPlot::yLeft, QwtText(unit, QwtText::PlainText));
  p->setAxisTitle(QwtPlot::xBottom,
                  QwtText(QObject::tr("time since the first sample (s)"), QwtText::PlainText));
  p->setCanvasBackground(Qt::white);
  if (auto* canvas = qobject_cast<QwtPlotCanvas*>(p->canvas()))
    canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
  auto* grid = new QwtPlotGrid;
  grid->setPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
  grid->attach(p);
  p->insertLegend(new QwtLegend, QwtPlot::RightLegend);
  report::setPlotFontSize(*p, 8.5);
  p->setMinimumHeight(130);
  return p;
}

}  // namespace

ImportPreviewPlot::ImportPreviewPlot(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("importPreview"));
  auto* v = new QVBoxLayout(this);
  v->setContentsMargins(0, 0, 0, 0);
  plots_[0] = newPlot(this, tr("Gyros"), tr("deg/s"));
  plots_[1] = newPlot(this, tr("Accelerometers"), tr("m/s^2"));
  plots_[2] = newPlot(this, tr("Gimbal angles"), tr("deg"));
  plots_[3] = newPlot(this, tr("Temperature"), QStringLiteral("\u00b0C"));
  const char* names[4] = {"gyroPreview", "accelPreview", "gimbalPreview", "temperaturePreview"};
  for (int i = 0; i < 4; ++i) {
    plots_[i]->setObjectName(QLatin1String(names[i]));
    v->addWidget(plots_[i], 1);
  }
}

void ImportPreviewPlot::setPreview(std::shared_ptr<const ImportPreview> preview) {
  for (QwtPlot* p : plots_) p->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  preview_ = std::move(preview);
  const bool samples = preview_ && !preview_->samples.empty();
  if (samples) {
    const QColor axisColors[3] = {QColor(200, 40, 40), QColor(30, 140, 40), QColor(30, 70, 200)};
    const auto add = [this](QwtPlot* plot, const QString& title, Quantity q, int axis, const QColor& color) {
      auto* c = new QwtPlotCurve(title);
      c->setPen(color, 1.0);
      c->setRenderHint(QwtPlotItem::RenderAntialiased, false);  // thousands of points: fast and sharp
      c->setData(new PreviewSeries(preview_, q, axis));
      c->attach(plot);
    };
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      add(plots_[0], QLatin1String(axes[k]), Quantity::Gyro, k, axisColors[k]);
      add(plots_[1], QLatin1String(axes[k]), Quantity::Accel, k, axisColors[k]);
    }
    if (preview_->header.has_gimbal) {
      add(plots_[2], tr("outer"), Quantity::Outer, 0, axisColors[0]);
      add(plots_[2], tr("inner"), Quantity::Inner, 0, axisColors[2]);
    }
    if (preview_->header.has_temperature)
      add(plots_[3], tr("IMU"), Quantity::Temperature, 0, QColor(200, 110, 0));
  }
  // Only a profile that maps the temperature has one to show.
  plots_[3]->setVisible(samples && preview_->header.has_temperature);
  plots_[2]->setTitle(QwtText(samples && !preview_->header.has_gimbal
                                  ? tr("Gimbal angles: none in this import")
                                  : tr("Gimbal angles"),
                              QwtText::PlainText));
  report::setPlotFontSize(*plots_[2], 8.5);
  for (QwtPlot* p : plots_) p->replot();
}

}  // namespace rinscal::ui
