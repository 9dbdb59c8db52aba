// The unit history's "vs temperature" view and the thermal report, in
// English and in Chinese, over a campaign written straight into a station
// archive: RINS-T's accepted sessions at five plateaus (-20 to +60 degC, up
// then down again), each estimate drawn from a known linear thermal model
// with its stated sigma; one accepted session without a temperature and one
// rejected beside them. And RINS-1, calibrated at one temperature only: no
// curve, and the view says why.
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>

#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <random>

#include "gui_test_support.h"
#include "rinscal/db/archive.h"
#include "rinscal/report/language.h"
#include "rinscal/report/thermal_plot.h"
#include "rinscal/report/thermal_report.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/archive/unit_history_view.h"
#include "rinscal/ui/calibration/calibration_workbench.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::screenshotPath;

namespace {

// The truth, per parameter in user units: p(T) = 10 sigma + kSlope sigma
// (T - 20), the sessions' sigma 1.5 units, so that the 80 degC of the
// campaign move every parameter by 40 of its sigma.
constexpr double kSigmaUser = 1.5, kSlopePerC = 0.5 * kSigmaUser;
double truthUser(double temperature_c) { return 10.0 * kSigmaUser + kSlopePerC * (temperature_c - 20.0); }

// Up the plateaus and down again: 4 heating (the first has no session
// before it: direction unknown), 3 cooling.
const double kPlateaus[] = {-20.0, 0.0, 20.0, 40.0, 60.0, 40.0, 20.0, 0.0};

bool addSession(db::Archive& a, const QString& unit, int day, const ParameterSet& set, bool passed,
                const SessionTemperature& t) {
  db::NewSession s;
  s.unitSerial = unit;
  s.startedUtc = QDateTime(QDate(2026, 3, 1).addDays(day), QTime(9, 0), Qt::UTC);
  const std::optional<qint64> id = a.createSession(s);
  return id && a.addParameterSet(*id, db::ParameterKind::Estimate, set, passed) &&
         a.storeAcceptance(*id, QStringLiteral("{}"), passed, QStringLiteral("{}")) &&
         (!t.known() || a.storeTemperature(*id, t)) && a.finishSession(*id, db::SessionState::Complete);
}

SessionTemperature plateau(double mean_c) {
  SessionTemperature t;
  t.samples = 37000;
  t.mean_c = mean_c;
  t.min_c = mean_c - 0.2;
  t.max_c = mean_c + 0.2;
  t.rate_c_per_h = 0.1;  // settled: the direction comes from the step from the previous plateau
  return t;
}

QString writeCampaign(const QString& path) {
  db::Archive a;
  if (const QString e = a.open(path); !e.isEmpty()) return e;
  std::mt19937_64 rng(31);
  std::normal_distribution<double> gauss;
  CalibVector sigma;
  for (int p = 0; p < kNumCalibParams; ++p) sigma[p] = kSigmaUser * calib_param_units()[p].si_per_unit;
  const auto draw = [&](double t) {
    CalibVector x;
    for (int p = 0; p < kNumCalibParams; ++p)
      x[p] = (truthUser(t) + kSigmaUser * gauss(rng)) * calib_param_units()[p].si_per_unit;
    return ParameterSet{ImuErrors::from_vector(x), ImuErrors::from_vector(sigma)};
  };
  int day = 0;
  // RINS-1 first (older): two sessions on one plateau.
  for (int i = 0; i < 2; ++i)
    if (!addSession(a, QStringLiteral("RINS-1"), day++, draw(20.0), true, plateau(20.0)))
      return a.lastError();
  for (double t : kPlateaus)
    if (!addSession(a, QStringLiteral("RINS-T"), day++, draw(t), true, plateau(t))) return a.lastError();
  // Accepted, but its log had no temperature; and one rejected, 40 sigma off.
  if (!addSession(a, QStringLiteral("RINS-T"), day++, draw(20.0), true, {})) return a.lastError();
  ParameterSet off = draw(30.0);
  off.value.gyro_bias.x() += 40.0 * sigma[6];
  if (!addSession(a, QStringLiteral("RINS-T"), day++, off, false, plateau(30.0))) return a.lastError();
  return {};
}

template <class Item>
const Item* item(const QwtPlot* plot, int rtti, const QString& title) {
  for (QwtPlotItem* i : plot->itemList(rtti))
    if (i->title().text() == title) return static_cast<const Item*>(i);
  return nullptr;
}

int points(const QwtPlot* plot, const QString& title) {
  const auto* c = item<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve, title);
  return c ? static_cast<int>(c->dataSize()) : 0;
}

QString pdfText(const QString& pdf) {
  QProcess p;
  p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
  p.waitForFinished(30000);
  return QString::fromUtf8(p.readAllStandardOutput());
}

}  // namespace

class TestThermalView : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCOMPARE(writeCampaign(archive()), QString());
  }
  void init() { QSettings().clear(); }

  void curveWithinItsBandOfTheTruthAndTheReport() {
    QueuedDialogProvider* dialogs = nullptr;
    auto w = test::makeTestWindow(archive(), &dialogs);
    UnitHistoryView* view = openHistory(*w);
    QCOMPARE(view->unitCombo()->currentText(), QStringLiteral("RINS-T"));
    view->axisCombo()->setCurrentIndex(1);
    QVERIFY(view->thermalPlot());
    QVERIFY(!view->plot());
    QVERIFY(view->thermalSummary()->isVisible());
    QVERIFY(!view->table()->isVisible());
    QVERIFY2(view->thermalSummary()->text().startsWith(QStringLiteral(
                 "Thermal model over 8 session(s) from -20.0 to 60.0 °C (4 heating, 3 cooling).")),
             qPrintable(view->thermalSummary()->text()));
    QVERIFY(view->thermalSummary()->text().contains(
        QStringLiteral("1 accepted session(s) without a temperature left out.")));

    // The parameter at a temperature the user names: the model's value and
    // its sigma there, as ThermalModel gives them, in the parameter's unit.
    QVERIFY(view->atTemperature()->isVisible());
    view->parameterCombo()->setCurrentIndex(0);
    view->atTemperature()->setValue(30.0);
    const ThermalModel& model = view->campaign()->fit->model;
    const double k = calib_param_units()[0].si_per_unit;
    const QString at30 = QStringLiteral("At 30.0 °C: %1 ± %2 %3.")
                             .arg(thermal_vector(model.at(30.0))[0] / k, 0, 'g', 6)
                             .arg(thermal_vector(model.sigma_at(30.0))[0] / k, 0, 'g', 3)
                             .arg(QString::fromLatin1(calib_param_units()[0].unit));
    QVERIFY2(view->thermalSummary()->text().contains(at30), qPrintable(view->thermalSummary()->text()));
    view->atTemperature()->setValue(70.0);
    QVERIFY2(view->thermalSummary()->text().contains(QStringLiteral("At 70.0 °C:")) &&
                 view->thermalSummary()->text().contains(QStringLiteral("(extrapolated)")),
             qPrintable(view->thermalSummary()->text()));
    view->atTemperature()->setValue(20.0);

    // Every parameter: the curve within 3 of its 1-sigma band of the truth
    // at every temperature it is drawn at (the model's error is Gaussian
    // with that sigma: a 3-sigma miss is a 0.3 % event per point, and the
    // seed is fixed); and the RMS of (curve - truth) / sigma over all of
    // them at most 1.5, the band honest.
    double sum2 = 0.0;
    int n = 0;
    for (int p = 0; p < kNumCalibParams; ++p) {
      view->parameterCombo()->setCurrentIndex(p);
      const report::ThermalPlot* plot = view->thermalPlot();
      QVERIFY(plot);
      QCOMPARE(points(plot, QStringLiteral("heating")), 4);
      QCOMPARE(points(plot, QStringLiteral("cooling")), 3);
      QCOMPARE(points(plot, QStringLiteral("direction unknown")), 1);
      const auto* curve =
          item<QwtPlotCurve>(plot, QwtPlotItem::Rtti_PlotCurve, QStringLiteral("model, order 1"));
      const auto* band =
          item<QwtPlotIntervalCurve>(plot, QwtPlotItem::Rtti_PlotIntervalCurve, QStringLiteral("model ± 1σ"));
      QVERIFY2(curve && band, calib_param_names()[p]);
      QCOMPARE(curve->dataSize(), band->dataSize());
      for (std::size_t i = 0; i < curve->dataSize(); ++i) {
        const QPointF c = curve->sample(i);
        const QwtIntervalSample b = band->sample(i);
        QCOMPARE(b.value, c.x());
        const double halfWidth = 0.5 * (b.interval.maxValue() - b.interval.minValue());
        const double z = (c.y() - truthUser(c.x())) / halfWidth;
        QVERIFY2(std::abs(z) < 3.0, qPrintable(QStringLiteral("%1 at %2 degC: z = %3")
                                                   .arg(QLatin1String(calib_param_names()[p]))
                                                   .arg(c.x())
                                                   .arg(z)));
        sum2 += z * z;
        ++n;
      }
    }
    const double rms = std::sqrt(sum2 / n);
    qInfo("RMS (curve - truth) / band over 30 parameters, %d points: %.3f", n, rms);
    QVERIFY(rms < 1.5);

    view->parameterCombo()->setCurrentIndex(report::thermal_main_parameters()[0]);  // gyro.bias.x
    w->findChild<QDockWidget*>(QStringLiteral("archiveDock"))->raise();
    QTest::qWait(50);
    w->calibration()->archiveBrowser()->grab().save(screenshotPath(QStringLiteral("thermal_view")));
    view->resize(900, 700);
    view->grab().save(screenshotPath(QStringLiteral("thermal_view_alone")));

    // The report's coefficient table: each main parameter's c1 within 3
    // sigma of the truth, order 1 (the truth is linear).
    QVERIFY(view->thermalReportButton()->isEnabled());
    const QString pdf = dir_.filePath(QStringLiteral("thermal.pdf"));
    dialogs->queueFileName(pdf);
    QTest::mouseClick(view->thermalReportButton(), Qt::LeftButton);
    QVERIFY2(dialogs->messages().isEmpty(), qPrintable(dialogs->messages().value(0).text));
    const QString text = pdfText(pdf);
    QVERIFY2(text.contains(QStringLiteral("Thermal model")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("Campaign")));
    QVERIFY(text.contains(QStringLiteral("Hysteresis")));
    QVERIFY2(
        text.simplified().contains(QStringLiteral("1 accepted session(s) without a temperature left out.")),
        qPrintable(text));
    for (int p : report::thermal_main_parameters()) {
      const QString name = QString::fromLatin1(calib_param_names()[p]);
      const QRegularExpression row(
          QStringLiteral("^\\s*%1\\s+(\\S+)\\s+(\\d)\\s+(\\S+)\\s+(\\S+)\\s+(\\S+)\\s+(\\S+)")
              .arg(QRegularExpression::escape(name)),
          QRegularExpression::MultilineOption);
      const QRegularExpressionMatch m = row.match(text);
      QVERIFY2(m.hasMatch(), qPrintable(name + QStringLiteral(" not in the table:\n") + text));
      QCOMPARE(m.captured(1), QString::fromLatin1(calib_param_units()[p].unit));
      QCOMPARE(m.captured(2), QStringLiteral("1"));
      const double ref = m.captured(3).toDouble(), sRef = m.captured(4).toDouble();
      const double c1 = m.captured(5).toDouble(), s1 = m.captured(6).toDouble();
      QVERIFY2(s1 > 0.0 && std::abs(c1 - kSlopePerC) < 3.0 * s1,
               qPrintable(name + QStringLiteral(" c1 ") + m.captured(5)));
      QVERIFY2(sRef > 0.0 && std::abs(ref - truthUser(20.0)) < 3.0 * sRef, qPrintable(name));
    }
    QProcess::execute(QStringLiteral("pdftoppm"),
                      {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("60"), pdf,
                       screenshotPath(QStringLiteral("thermal_report_en")).chopped(4)});
  }

  void onePlateauSaysWhyThereIsNoCurve() {
    QueuedDialogProvider* dialogs = nullptr;
    auto w = test::makeTestWindow(archive(), &dialogs);
    UnitHistoryView* view = openHistory(*w);
    view->axisCombo()->setCurrentIndex(1);
    QVERIFY(view->showUnit(QStringLiteral("RINS-1")));
    QCOMPARE(
        view->thermalSummary()->text(),
        QStringLiteral("No curve: the accepted sessions with a temperature are at 1 plateau(s); a thermal "
                       "model needs two at least, 0.5 °C apart or more."));
    QVERIFY(view->thermalPlot());
    QCOMPARE(view->thermalPlot()->itemList(QwtPlotItem::Rtti_PlotIntervalCurve).size(), 1);  // the bars only
    QCOMPARE(points(view->thermalPlot(), QStringLiteral("direction unknown")), 2);
    QVERIFY(!view->thermalReportButton()->isEnabled());
    // Back to the date: the history plot, the thermal line hidden.
    view->axisCombo()->setCurrentIndex(0);
    QVERIFY(view->plot());
    QVERIFY(!view->thermalPlot());
    QVERIFY(!view->thermalSummary()->isVisible());
    QVERIFY(view->table()->isVisible());
  }

  void inChinese() {
    report::LanguageScope zh(QStringLiteral("zh_CN"));
    QVERIFY(zh.ok());
    QueuedDialogProvider* dialogs = nullptr;
    auto w = test::makeTestWindow(archive(), &dialogs);
    UnitHistoryView* view = openHistory(*w);
    view->axisCombo()->setCurrentIndex(1);
    view->parameterCombo()->setCurrentIndex(report::thermal_main_parameters()[6]);  // accel.bias.x
    QVERIFY(view->thermalSummary()->text().contains(QStringLiteral("°C")));
    QVERIFY2(!view->thermalSummary()->text().contains(QStringLiteral("Thermal model")),
             qPrintable(view->thermalSummary()->text()));
    QVERIFY(!view->thermalReportButton()->text().contains(QStringLiteral("Thermal")));
    w->findChild<QDockWidget*>(QStringLiteral("archiveDock"))->raise();
    QTest::qWait(50);
    w->calibration()->archiveBrowser()->grab().save(screenshotPath(QStringLiteral("thermal_view_zh_CN")));
    view->resize(900, 700);
    view->grab().save(screenshotPath(QStringLiteral("thermal_view_alone_zh_CN")));
    const QString pdf = dir_.filePath(QStringLiteral("thermal_zh.pdf"));
    QCOMPARE(view->exportThermalReport(pdf), QString());
    const QString text = pdfText(pdf);
    for (const char* english : {"Campaign", "Hysteresis", "Outliers", "Coefficients", "heating", "cooling"})
      QVERIFY2(!text.contains(QLatin1String(english)), english);
    QVERIFY(text.contains(QStringLiteral("gyro.bias.x")));  // parameter names stay as they are
    QProcess::execute(QStringLiteral("pdftoppm"),
                      {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("60"), pdf,
                       screenshotPath(QStringLiteral("thermal_report_zh_CN")).chopped(4)});
  }

 private:
  QString archive() const { return dir_.filePath(QStringLiteral("station.sqlite")); }

  // The unit history of the newest session's unit, as the technician opens it.
  static UnitHistoryView* openHistory(MainWindow& w) {
    ArchiveBrowser* browser = w.calibration()->archiveBrowser();
    browser->table()->selectRow(0);
    QTest::mouseClick(browser->findChild<QPushButton*>(QStringLiteral("unitHistoryButton")), Qt::LeftButton);
    return browser->unitHistory();
  }

  QTemporaryDir dir_;
};

QTEST_MAIN(TestThermalView)
#include "test_thermal_view.moc"
