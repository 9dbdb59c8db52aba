// The verification dock, offscreen: the log the window opens, the
// parameters of a calibration run from the GUI and of a parameters file, a
// run on the worker thread, its plots, figures, verdict, archive entry and
// report page; the band of the calibration's uncertainty and the verdict on
// consistency with it where the parameters have a sigma (the session's
// estimate), not judged where they have none (the file); cancel; inputs
// missing or unusable, each with its message.
//
// The log: the shipped verification scenario (a 600 s dwell, then the
// 16-position modulation) cut to its first hour at 50 Hz, about 1 s to
// navigate twice. Compensated with the simulated truth it must drift within
// 3x what the sensor noise explains (the bound of
// tests/core/verification/test_verification.cpp: a 2-D Gaussian's radial
// error passes 3x its RMS with probability 1 % or less) and at least 10x
// slower than uncompensated.

#include <qwt_plot_curve.h>
#include <qwt_plot_item.h>

#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "gui_test_support.h"
#include "rinscal/db/archive.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/math/units.h"
#include "rinscal/report/verification_plot.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/log_loader.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/verification/verification_view.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::kShortPath;
using rinscal::test::screenshotPath;

namespace {

// The noise bound of tests/core/verification/test_verification.cpp (see above).
constexpr double kNoiseBound = 3.0;

Scenario hourOfVerification() {
  Scenario sc = verification_scenario();
  sc.rate_hz = 50.0;
  sc.duration_s = 3600.0;
  sc.path = truncated(sc.path, sc.duration_s);
  return sc;
}

int curvesOf(const QwtPlot* plot) { return plot->itemList(QwtPlotItem::Rtti_PlotCurve).size(); }

}  // namespace

class TestVerificationView : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QueuedDialogProvider* dialogs_ = nullptr;
  Scenario sc_;
  QString log_, truthParams_;

  QString file(const QString& name) const { return QDir(dir_.path()).filePath(name); }

  std::unique_ptr<MainWindow> makeWindow(const QString& archive) {
    return test::makeTestWindow(archive, &dialogs_);
  }

  // Opens the verification log in the window, as File > Open log does.
  static void openLog(MainWindow& w, const QString& fileName) {
    QSignalSpy loaded(w.logLoader(), &LogLoader::loaded);
    w.openLogFile(fileName);
    QVERIFY(loaded.wait(30000));
  }

  static VerificationOutcome verify(VerificationView* view, VerificationController* controller) {
    QSignalSpy done(controller, &VerificationController::finished);
    QTest::mouseClick(view->runButton(), Qt::LeftButton);
    if (!done.wait(120000)) return {};
    return done.first().first().value<VerificationOutcome>();
  }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QStandardPaths::setTestModeEnabled(true);
    sc_ = hourOfVerification();
    log_ = file(QStringLiteral("verification.rlog"));
    write_native_log(simulate_log(sc_), QFile::encodeName(log_).toStdString());
    truthParams_ = file(QStringLiteral("truth.json"));
    save_params({sc_.truth, std::nullopt}, QFile::encodeName(truthParams_).toStdString());
  }
  void init() { QSettings().clear(); }

  void truthFileVerifiesWithinTheNoiseAndReports() {
    auto w = makeWindow(file(QStringLiteral("truth.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    VerificationView* view = wb->verificationView();
    openLog(*w, log_);
    QCOMPARE(view->logEdit()->text(), log_);  // the open log is offered
    QVERIFY(view->chooseParametersFile(truthParams_));
    QVERIFY(view->parametersCombo()->currentText().contains(QStringLiteral("truth.json")));
    QVERIFY(view->plot(0) == nullptr);

    const VerificationOutcome o = verify(view, wb->verificationController());
    QVERIFY2(o.verification, qPrintable(o.error));
    const VerificationSummary &c = o.verification->compensated.summary,
                              &u = o.verification->uncompensated.summary;
    QCOMPARE(o.verification->samples, std::size_t(180000));
    QVERIFY(c.drift_m_s <= kNoiseBound * c.predicted_drift_m_s);
    QVERIFY(u.drift_m_s >= 10.0 * c.drift_m_s);
    QVERIFY(!o.verificationId);  // a file's parameters belong to no session
    // A log declares no noise: the accelerometers' is identified from the initial
    // dwell; the gyros' hides under the pulses at 50 Hz and stays the default.
    QVERIFY2(
        view->statusLabel()->text().contains(QStringLiteral("ARW 0.0005 deg/\u221ah (the default), VRW 20")),
        qPrintable(view->statusLabel()->text()));
    QVERIFY(view->statusLabel()->text().contains(QStringLiteral("(identified from the data)")));

    // Plots: radial error with the noise-limited curve, heading; every point of the series.
    QVERIFY(view->plot(0) && view->plot(1));
    QCOMPARE(curvesOf(view->plot(0)), 3);
    QCOMPARE(curvesOf(view->plot(1)), 2);
    const auto* first =
        static_cast<const QwtPlotCurve*>(view->plot(0)->itemList(QwtPlotItem::Rtti_PlotCurve)[0]);
    QCOMPARE(first->dataSize(), o.verification->compensated.series.size());
    // The figures as the batch prints them, and the default limits' verdict.
    QCOMPARE(view->figures()->item(0, 0)->text(), QString::number(units::to_nmi_per_h(c.drift_m_s), 'f', 4));
    QCOMPARE(view->figures()->item(0, 1)->text(), QString::number(units::to_nmi_per_h(u.drift_m_s), 'f', 4));
    QCOMPARE(view->figures()->item(2, 1)->text(), QString::number(u.max_position_error_m, 'f', 1));
    QVERIFY2(view->verdictLabel()->text().contains(QString::fromStdString(o.verdict.reason)),
             qPrintable(view->verdictLabel()->text()));
    // A file without sigma: no band, and the consistency not judged.
    QVERIFY(view->plot(0)->itemList(QwtPlotItem::Rtti_PlotIntervalCurve).isEmpty());
    QVERIFY2(view->consistencyLabel()->text().contains(QStringLiteral("not judged")),
             qPrintable(view->consistencyLabel()->text()));
    const auto j = nlohmann::json::parse(o.json.toStdString());
    QCOMPARE(QString::fromStdString(j.at("format").get<std::string>()), QStringLiteral("rinscal-verify/1"));
    QCOMPARE(j.at("compensated").at("drift_nmi_per_h").get<double>(), units::to_nmi_per_h(c.drift_m_s));

    // A drift limit below what the truth reaches rejects it, named in the verdict.
    const QString strict = file(QStringLiteral("strict.json"));
    QFile f(strict);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(
        "{\"format\": \"rinscal-limits/1\", \"name\": \"Strict drift\", \"max_drift_nmi_per_h\": 1e-6}\n");
    f.close();
    QVERIFY(view->limitsChooser()->chooseFile(strict));
    const VerificationOutcome rejected = verify(view, wb->verificationController());
    QVERIFY(rejected.verification);
    QVERIFY(!rejected.verdict.passed);
    QVERIFY(view->verdictLabel()->text().contains(QStringLiteral("Strict drift")));
    QVERIFY(view->verdictLabel()->text().contains(QStringLiteral("REJECTED")));

    wb->docks().back()->raise();
    w->grab().save(screenshotPath(QStringLiteral("verification_window")));
    view->grab().save(screenshotPath(QStringLiteral("verification_view")));

    // The report page, through the Report button's file dialog.
    const QString pdf = file(QStringLiteral("verification.pdf"));
    dialogs_->queueFileName(pdf);
    QTest::mouseClick(view->reportButton(), Qt::LeftButton);
    QVERIFY(QFileInfo(pdf).size() > 10000);
    QProcess text;
    text.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    QVERIFY(text.waitForFinished(30000));
    const QString page = QString::fromUtf8(text.readAllStandardOutput());
    QVERIFY2(page.contains(QStringLiteral("Verification by free inertial navigation")), qPrintable(page));
    QVERIFY(page.contains(QStringLiteral("truth.json")));
    QVERIFY(page.contains(QStringLiteral("Strict drift")));
  }

  void sessionParametersAreArchivedWithTheSession() {
    // A calibration run from the GUI (the short path at 100 Hz, one round),
    // then its estimate verified: the archive keeps the verification with it.
    const QString db = file(QStringLiteral("session.sqlite"));
    auto w = makeWindow(db);
    CalibrationWorkbench* wb = w->calibration();
    w->pathModel()->resetPath(path_from_json(kShortPath));
    wb->panel()->findChild<QDoubleSpinBox*>(QStringLiteral("rate"))->setValue(100.0);
    wb->panel()->findChild<QSpinBox*>(QStringLiteral("rounds"))->setValue(1);
    wb->panel()->setUnitSerial(QStringLiteral("RINS-0042"));
    QSignalSpy calibrated(wb->controller(), &CalibrationController::finished);
    QVERIFY(wb->run());
    QVERIFY(calibrated.wait(120000));
    const auto run = calibrated.first().first().value<CalibrationOutcome>();
    QVERIFY(run.sessionId);
    VerificationView* view = wb->verificationView();
    QVERIFY(
        view->parametersCombo()->currentText().contains(QStringLiteral("session %1").arg(*run.sessionId)));
    QVERIFY(view->parametersCombo()->currentText().contains(QStringLiteral("RINS-0042")));
    openLog(*w, log_);

    const VerificationOutcome o = verify(view, wb->verificationController());
    QVERIFY2(o.verification, qPrintable(o.error));
    QVERIFY(o.verificationId);
    QVERIFY(
        view->statusLabel()->text().contains(QStringLiteral("archived with session %1").arg(*run.sessionId)));
    // The estimate of a 10-minute calibration still beats the nominal model.
    QVERIFY(o.verification->compensated.summary.drift_m_s < o.verification->uncompensated.summary.drift_m_s);
    // The session's estimate has its sigma: the band of its uncertainty,
    // the figures with it, and the verdict on it.
    const VerificationSummary& c = o.verification->compensated.summary;
    QVERIFY(c.with_calibration);
    QCOMPARE(view->plot(0)->itemList(QwtPlotItem::Rtti_PlotIntervalCurve).size(), 1);
    QCOMPARE(view->figures()->item(2, 0)->text(),
             QString::number(units::to_nmi_per_h(c.with_calibration->drift_m_s), 'f', 4));
    QCOMPARE(view->figures()->item(2, 1)->text(), QStringLiteral("\u2014"));
    const QString judged = o.verification->consistency.state == VerificationConsistency::Consistent
                               ? QStringLiteral("consistent with the calibration")
                               : QStringLiteral("not consistent with the calibration");
    QVERIFY2(view->consistencyLabel()->text().startsWith(judged),
             qPrintable(view->consistencyLabel()->text()));
    const auto j = nlohmann::json::parse(o.json.toStdString());
    QCOMPARE(j.at("compensated").at("predicted_with_calibration").at("max_radial_rms_m").get<double>(),
             c.with_calibration->max_radial_rms_m);
    std::printf(
        "session estimate: largest radial error %.0f m, predicted RMS with the calibration %.0f m: %s\n",
        c.max_position_error_m, c.with_calibration->max_radial_rms_m,
        o.verification->consistency.reason.c_str());
    view->grab().save(screenshotPath(QStringLiteral("verification_view_band")));

    db::Archive archive;
    QCOMPARE(archive.open(db), QString());
    const QList<db::VerificationRecord> kept = archive.verifications(*run.sessionId);
    QCOMPARE(kept.size(), 1);
    QCOMPARE(kept[0].id, *o.verificationId);
    QCOMPARE(kept[0].logPath, QFileInfo(log_).absoluteFilePath());
    QCOMPARE(kept[0].logSha256.size(), 64);
    QCOMPARE(kept[0].passed, o.verdict.passed);
    QCOMPARE(kept[0].resultJson, o.json);
    // The archive browser shows it with the session: drift and verdict, each verification in the tooltip.
    SessionListModel* sessions = wb->archiveBrowser()->sessions();
    const int row = sessions->rowOf(*run.sessionId);
    QVERIFY(row >= 0);
    const QModelIndex verified = sessions->index(row, SessionListModel::Verified);
    const QString drift =
        QString::number(units::to_nmi_per_h(o.verification->compensated.summary.drift_m_s), 'f', 3);
    QCOMPARE(verified.data().toString(),
             QStringLiteral("%1 nmi/h, %2")
                 .arg(drift, o.verdict.passed ? QStringLiteral("pass") : QStringLiteral("fail")));
    QVERIFY(verified.data(Qt::ToolTipRole).toString().contains(QStringLiteral("verification.rlog")));
    wb->docks()[3]->raise();
    w->grab().save(screenshotPath(QStringLiteral("verification_archive")));
  }

  void cancelStopsWithNothingArchived() {
    auto w = makeWindow(file(QStringLiteral("cancel.sqlite")));
    VerificationView* view = w->calibration()->verificationView();
    VerificationController* controller = w->calibration()->verificationController();
    view->setLog(log_, std::nullopt);
    QVERIFY(view->chooseParametersFile(truthParams_));
    QSignalSpy done(controller, &VerificationController::finished);
    QTest::mouseClick(view->runButton(), Qt::LeftButton);
    QVERIFY(controller->isRunning());
    QVERIFY(!view->runButton()->isEnabled());
    QTest::mouseClick(view->cancelButton(), Qt::LeftButton);
    QVERIFY(done.wait(60000));
    const auto o = done.first().first().value<VerificationOutcome>();
    QVERIFY(o.cancelled);
    QVERIFY(!o.verification);
    QVERIFY(view->statusLabel()->text().startsWith(QStringLiteral("Cancelled after")));
    QVERIFY(view->runButton()->isEnabled());
    QVERIFY(view->plot(0) == nullptr);
  }

  void missingOrUnusableInputsSayWhy() {
    auto w = makeWindow(file(QStringLiteral("inputs.sqlite")));
    VerificationView* view = w->calibration()->verificationView();
    VerificationController* controller = w->calibration()->verificationController();

    QVERIFY(!view->run());
    QCOMPARE(dialogs_->messages().last().text, QStringLiteral("Choose the log to navigate."));
    view->setLog(log_, std::nullopt);
    QVERIFY(!view->run());
    QVERIFY(dialogs_->messages().last().text.startsWith(QStringLiteral("Choose the parameters to verify")));

    // A parameters file that is not one: core's message, naming the file; nothing chosen.
    const QString bad = file(QStringLiteral("bad-params.json"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"rinscal-params/1\", \"gyro\": 3}");
    f.close();
    QVERIFY(!view->chooseParametersFile(bad));
    QVERIFY2(dialogs_->messages().last().text.contains(QStringLiteral("bad-params.json")),
             qPrintable(dialogs_->messages().last().text));
    QVERIFY(!view->run());

    // Through the combo's last item and its file dialog.
    dialogs_->queueFileName(truthParams_);
    view->parametersCombo()->setCurrentIndex(view->parametersCombo()->count() - 1);
    QMetaObject::invokeMethod(view->parametersCombo(), "activated",
                              Q_ARG(int, view->parametersCombo()->count() - 1));
    QVERIFY(view->parametersCombo()->currentText().contains(QStringLiteral("truth.json")));

    // A log that cannot be read, and one that never leaves its first dwell.
    view->setLog(file(QStringLiteral("missing.rlog")), std::nullopt);
    QVERIFY(view->run());
    QSignalSpy done(controller, &VerificationController::finished);
    QVERIFY(done.wait(30000));
    QVERIFY2(view->statusLabel()->text().contains(QStringLiteral("missing.rlog")),
             qPrintable(view->statusLabel()->text()));
    Scenario still = sc_;
    still.duration_s = 300.0;
    still.path.steps.clear();
    still.path.end_s = still.duration_s;
    const QString stillLog = file(QStringLiteral("still.rlog"));
    write_native_log(simulate_log(still), QFile::encodeName(stillLog).toStdString());
    view->setLog(stillLog, std::nullopt);
    QVERIFY(view->run());
    QVERIFY(done.wait(30000));
    QVERIFY2(view->statusLabel()->text().contains(QStringLiteral("never leaves its initial static dwell")),
             qPrintable(view->statusLabel()->text()));
    QVERIFY(view->statusLabel()->text().startsWith(stillLog));
  }
};

QTEST_MAIN(TestVerificationView)
#include "test_verification_view.moc"
