// The guard band in the window: a constructed estimate near its change limit
// (gyro.bias.x 0.0155 deg/h against a previous 0, limit 0.02, 1-sigma 0.004)
// judged with k = 0, 1 and 2. The Results verdict and its text copy name the
// guard band and the row it decided, the row reads "FAIL (guard band)" with
// its change in red, and the limits chooser names the guard band of a file.
// Screenshots of the verdict (results_guard_band_k2_offscreen.png) and the
// report's parameter page, as a PDF beside them, for a look.

#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "rinscal/calibration/acceptance.h"
#include "rinscal/math/units.h"
#include "rinscal/report/calibration_report.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/window/dialog_provider.h"

using namespace rinscal;
using namespace rinscal::ui;

namespace {

QString screenshotPath(const QString& name) {
  return QDir(qEnvironmentVariable("RINSCAL_SCREENSHOT_DIR", QDir::tempPath())).filePath(name);
}

// Every sigma half its default limit, the estimate zero but gyro.bias.x.
CalibrationOutcome outcomeWithGuardBand(double k) {
  const AcceptanceLimits defaults = default_limits();
  auto r = std::make_shared<CalibrationResult>();
  r->ok = true;
  CalibVector s;
  for (int i = 0; i < kNumCalibParams; ++i) s[i] = 0.5 * *defaults.limit_for(i).max_sigma;
  r->sigma = ImuErrors::from_vector(s);
  r->estimate.gyro_bias.x() = units::deg_per_h(0.0155);
  r->sigma.gyro_bias.x() = units::deg_per_h(0.004);
  CalibrationOutcome o;
  o.result = r;
  o.unitSerial = QStringLiteral("G-1");
  o.operatorName = QStringLiteral("test");
  o.previous = ImuErrors{};
  o.previousSession = 1;
  o.sessionId = 2;
  o.hasAcceptance = true;
  AcceptanceLimits limits = defaults;
  limits.guard_band_sigma = k;
  o.acceptance = evaluate_acceptance(limits, {r->estimate, r->sigma}, o.previous);
  o.limitsName = QStringLiteral("guard test k=%1").arg(k);
  return o;
}

int rowOf(const ResultsTableModel& m, const char* name) {
  for (int row = 0; row < m.rowCount(); ++row)
    if (m.data(m.index(row, 0), Qt::ToolTipRole).toString().startsWith(QLatin1String(name))) return row;
  return -1;
}

}  // namespace

class TestGuardBandView : public QObject {
  Q_OBJECT

  QTemporaryDir settings_;

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(settings_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("RINScalTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_guard_band_view"));
    // The chooser keeps its recent files in settings of this run only.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
  }

  void verdictNamesTheGuardBandAndTheRowItDecided() {
    QueuedDialogProvider dialogs;
    ResultsView view(&dialogs);
    view.resize(1100, 760);
    const int row = [&] {
      view.setOutcome(outcomeWithGuardBand(0));
      return rowOf(*view.model(), "gyro.bias.x");
    }();
    QVERIFY(row >= 0);
    const QModelIndex verdict = view.model()->index(row, ResultsTableModel::Verdict),
                      change = view.model()->index(row, ResultsTableModel::Change);

    // k = 0: today's verdict, no word of a guard band.
    QVERIFY2(view.verdictLabel()->text().startsWith(QStringLiteral("ACCEPTED against guard test k=0")),
             qPrintable(view.verdictLabel()->text()));
    QVERIFY(!view.verdictLabel()->text().contains(QStringLiteral("Guard band")));
    QCOMPARE(view.model()->data(verdict).toString(), QStringLiteral("PASS"));

    // k = 1: accepted, the guard band named, no row decided by it.
    view.setOutcome(outcomeWithGuardBand(1));
    QVERIFY2(view.verdictLabel()->text().startsWith(QStringLiteral("ACCEPTED against guard test k=1")),
             qPrintable(view.verdictLabel()->text()));
    QVERIFY2(view.verdictLabel()->text().endsWith(
                 QStringLiteral("\nGuard band 1\u03c3 on the change limits: it decided no row")),
             qPrintable(view.verdictLabel()->text()));
    QCOMPARE(view.model()->data(verdict).toString(), QStringLiteral("PASS"));

    // k = 2: rejected by the guard band alone.
    view.setOutcome(outcomeWithGuardBand(2));
    QVERIFY2(view.verdictLabel()->text().startsWith(QStringLiteral(
                 "REJECTED against guard test k=2 \u2014 1 of 30 parameters outside the limits")),
             qPrintable(view.verdictLabel()->text()));
    QVERIFY2(view.verdictLabel()->text().endsWith(
                 QStringLiteral("\nGuard band 2\u03c3 on the change limits: it decided gyro.bias.x")),
             qPrintable(view.verdictLabel()->text()));
    QCOMPARE(view.model()->data(verdict).toString(), QStringLiteral("FAIL (guard band)"));
    QCOMPARE(view.model()->data(change, Qt::ForegroundRole).value<QColor>(),
             view.model()->data(verdict, Qt::ForegroundRole).value<QColor>());  // the failing ink
    QVERIFY(view.model()->data(verdict, Qt::ToolTipRole).toString().endsWith(QStringLiteral("(guard band)")));
    const QString text = view.model()->toText();
    QVERIFY2(
        text.contains(QStringLiteral("Verdict: REJECTED against guard test k=2\n"
                                     "Guard band 2\u03c3 on the change limits: it decided gyro.bias.x\n")),
        qPrintable(text));

    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QVERIFY(view.grab().save(screenshotPath(QStringLiteral("results_guard_band_k2_offscreen.png"))));
    const CalibrationOutcome o = outcomeWithGuardBand(2);
    const QString pdf = screenshotPath(QStringLiteral("report_guard_band_k2.pdf"));
    QCOMPARE(report::writeCalibrationPdf(reportData(o), pdf), QString());
  }

  void chooserNamesTheGuardBand() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("guard.json"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "rinscal-limits/1", "name": "Lot 7", "guard_band_sigma": 2})");
    f.close();
    QueuedDialogProvider dialogs;
    LimitsChooser chooser(&dialogs);
    QCOMPARE(chooser.nameLabel()->text(), QStringLiteral("Judged against: ") + shippedLimits().name);
    QVERIFY(chooser.chooseFile(file));
    QCOMPARE(chooser.nameLabel()->text(),
             QStringLiteral("Judged against: Lot 7, guard band 2\u03c3 on the change limits"));
    QCOMPARE(chooser.limits().limits.guard_band_sigma, 2.0);
    // A bad guard band is refused naming the field; the choice stays.
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(R"({"format": "rinscal-limits/1", "guard_band_sigma": -1})");
    f.close();
    QVERIFY(!chooser.chooseFile(file));
    QVERIFY2(dialogs.messages().last().text.endsWith(
                 QStringLiteral("guard_band_sigma: expected a number >= 0 (multiples of the 1-sigma)")),
             qPrintable(dialogs.messages().last().text));
    QCOMPARE(chooser.limits().name, QStringLiteral("Lot 7"));
  }
};

QTEST_MAIN(TestGuardBandView)
#include "test_guard_band_view.moc"
