// The convergence plot's series are views of the history, not copies, and
// pick up a history that grows (the live GUI) on refresh().
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>

#include <QApplication>
#include <QDir>
#include <QtTest>
#include <vector>

#include "rinscal/math/units.h"
#include "rinscal/report/convergence_plot.h"

using namespace rinscal;
using rinscal::report::ConvergencePlot;

namespace {

constexpr int kGyroBiasX = 6;  // calib_param_names()[6] == "gyro.bias.x"

HistoryPoint point(double t_s, int pass, TimeDirection direction, double bias_dph, double sigma_dph) {
  HistoryPoint h;
  h.t_s = t_s;
  h.pass = pass;
  h.direction = direction;
  h.estimate.setZero();
  h.sigma.setZero();
  h.estimate[idx::CALIB + kGyroBiasX] = units::deg_per_h(bias_dph);
  h.sigma[idx::CALIB + kGyroBiasX] = units::deg_per_h(sigma_dph);
  return h;
}

std::vector<QwtPlotCurve*> curves(const report::ConvergencePlot& plot) {
  std::vector<QwtPlotCurve*> out;
  for (QwtPlotItem* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
    out.push_back(static_cast<QwtPlotCurve*>(item));
  return out;
}

}  // namespace

class TestConvergencePlot : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void seriesViewTheHistoryInUserUnits() {
    std::vector<HistoryPoint> history;
    for (int i = 0; i < 3; ++i) history.push_back(point(600.0 - i, 0, TimeDirection::Reverse, 0.01 * i, 0.1));
    // The plot holds the vector itself, so reallocation as it grows is harmless.
    report::ConvergencePlot plot(history, {kGyroBiasX, kGyroBiasX + 1}, QStringLiteral("Gyro bias (deg/h)"));
    QCOMPARE(curves(plot).size(), std::size_t(2));  // one per parameter and pass
    const QwtPlotCurve* x = curves(plot)[0];
    QCOMPARE(x->dataSize(), std::size_t(3));
    QCOMPARE(x->sample(2).x(), 598.0);
    QVERIFY(std::abs(x->sample(2).y() - 0.02) < 1e-12);
    QCOMPARE(x->pen().style(), Qt::DotLine);  // reverse pass dotted
    const auto* band =
        static_cast<QwtPlotIntervalCurve*>(plot.itemList(QwtPlotItem::Rtti_PlotIntervalCurve)[0]);
    QVERIFY(std::abs(band->sample(1).interval.minValue() - (0.01 - 0.1)) < 1e-12);
    QVERIFY(std::abs(band->sample(1).interval.maxValue() - (0.01 + 0.1)) < 1e-12);

    // The history grows: the reverse pass gets a point, then the forward pass starts.
    history.push_back(point(597.0, 0, TimeDirection::Reverse, 0.03, 0.05));
    history.push_back(point(0.0, 1, TimeDirection::Forward, 0.03, 0.04));
    history.push_back(point(1.0, 1, TimeDirection::Forward, 0.031, 0.04));
    plot.refresh();
    QCOMPARE(curves(plot).size(), std::size_t(4));
    QCOMPARE(curves(plot)[0]->dataSize(), std::size_t(4));
    const QwtPlotCurve* forward = curves(plot)[2];
    QCOMPARE(forward->dataSize(), std::size_t(2));
    QCOMPARE(forward->pen().style(), Qt::SolidLine);
    // A view: changing the model changes what the plot shows, without a refresh.
    history[4].estimate[idx::CALIB + kGyroBiasX] = units::deg_per_h(0.5);
    QVERIFY(std::abs(forward->sample(0).y() - 0.5) < 1e-12);
    // Legend: the first forward pass names each parameter once.
    QVERIFY(forward->testItemAttribute(QwtPlotItem::Legend));
    QVERIFY(!curves(plot)[0]->testItemAttribute(QwtPlotItem::Legend));

    plot.resize(640, 300);
    plot.replot();
    const QString dir = qEnvironmentVariable("RINSCAL_SCREENSHOT_DIR", QDir::tempPath());
    const QString tag = qEnvironmentVariable("RINSCAL_SCREENSHOT_TAG", QStringLiteral("default"));
    QVERIFY(plot.grab().save(QDir(dir).filePath(QStringLiteral("convergence_plot_%1.png").arg(tag))));
  }
};

QTEST_MAIN(TestConvergencePlot)
#include "test_convergence_plot.moc"
