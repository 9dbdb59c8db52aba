// The calibration docks of the main window, offscreen: a simulated
// run started by clicking Run, its results and archive session; cancel in the
// reverse pass (latency, aborted session, no thread left); the event loop's
// largest gap during a run; the archive browser over sessions written by
// `rinscal --batch`; screenshots of the panel mid-run and of the results;
// the noise of an opened log: the Allan view's fitted terms
// against the simulated noise, the panel's noise and its origin, an edited
// noise used by the run, a log without static dwells.
//
// Runs: the 600 s short path of tests/app/test_batch.sh (outer and inner
// rotations) simulated at 100 Hz, backtracking 1 round (about 1-2 s each);
// the cancel test uses Table 2 (1800 s) at 100 Hz so the reverse pass lasts.
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "gui_test_support.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/calibration_history.h"
#include "rinscal/gimbal/path.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/math/units.h"
#include "rinscal/report/allan_plot.h"
#include "rinscal/report/convergence_plot.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/convergence_view.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/calibration/log_loader.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/noise/allan_view.h"
#include "rinscal/ui/noise/noise_analysis.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::kShortPath;
using rinscal::test::screenshotPath;

namespace {

// Records when the event loop runs: a 0 ms timer fires once per iteration.
class LoopProbe : public QObject {
 public:
  LoopProbe() {
    timer_.setInterval(0);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] { stamps_.push_back(clock_.nsecsElapsed()); });
  }
  void start() {
    stamps_.clear();
    clock_.start();
    timer_.start();
  }
  void stop() { timer_.stop(); }
  double maxGapMs() const {
    double gap = 0.0;
    for (std::size_t i = 1; i < stamps_.size(); ++i) gap = std::max(gap, (stamps_[i] - stamps_[i - 1]) / 1e6);
    return gap;
  }
  std::size_t iterations() const { return stamps_.size(); }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  std::vector<qint64> stamps_;
};

// Equal to rounding: parameter sets go through user-unit decimals (JSON, spin boxes).
bool nearlyEqual(const ImuErrors& a, const ImuErrors& b) {
  const CalibVector x = a.to_vector(), y = b.to_vector();
  for (int i = 0; i < kNumCalibParams; ++i)
    if (!(std::abs(x[i] - y[i]) <= 1e-9 * std::abs(y[i]) + 1e-300)) return false;
  return true;
}

}  // namespace

class TestCalibrationGui : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QueuedDialogProvider* dialogs_ = nullptr;

  QString file(const QString& name) const { return QDir(dir_.path()).filePath(name); }

  std::unique_ptr<MainWindow> makeWindow(const QString& archive, bool shortPath = true) {
    auto w = test::makeTestWindow(archive, &dialogs_);
    if (shortPath) w->pathModel()->resetPath(path_from_json(kShortPath));
    CalibrationPanel* panel = w->calibration()->panel();
    panel->findChild<QDoubleSpinBox*>(QStringLiteral("rate"))->setValue(100.0);
    panel->findChild<QSpinBox*>(QStringLiteral("seed"))->setValue(7);
    panel->setUnitSerial(QStringLiteral("RINS-0042"));
    panel->setOperatorName(QStringLiteral("tester"));
    return w;
  }

  static bool waitFinished(QSignalSpy& spy, int ms = 90000) { return spy.count() > 0 || spy.wait(ms); }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("RINScalTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_calibration_gui"));
    // Settings of this run only: another run of these tests (another work tree)
    // clears the shared file in its init() and would empty the recent lists under us.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
  }
  void init() { QSettings().clear(); }

  void runFromTheGuiCompletesAndIsArchived() {
    const QString db = file(QStringLiteral("run.sqlite"));
    auto w = makeWindow(db);
    CalibrationWorkbench* wb = w->calibration();
    wb->docks()[0]->raise();  // the calibration panel in front of the path editor
    w->resizeDocks({wb->docks()[0], wb->docks()[1]}, {440, 860}, Qt::Horizontal);
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    bool grabbed = false;
    connect(wb->controller(), &CalibrationController::progressChanged, this,
            [&](const CalibrationProgress& p, double, double) {
              if (grabbed || p.phase != Phase::Forward || p.fraction < 0.75) return;
              grabbed = true;
              wb->convergence()->refreshNow();
              w->grab().save(screenshotPath(QStringLiteral("calibration_midrun")));
              wb->panel()->grab().save(screenshotPath(QStringLiteral("calibration_panel_midrun")));
              wb->convergence()->grab().save(screenshotPath(QStringLiteral("convergence_midrun")));
            });
    auto* fileReport = w->findChild<QAction*>(QStringLiteral("actionExportReport"));
    QVERIFY(!fileReport->isEnabled());  // no result yet
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    QVERIFY(wb->controller()->isRunning());
    QVERIFY(!wb->panel()->runButton()->isEnabled());
    QVERIFY(wb->panel()->cancelButton()->isEnabled());
    QVERIFY(waitFinished(done));
    QVERIFY(grabbed);
    QVERIFY(fileReport->isEnabled());
    const auto outcome = done.first().first().value<CalibrationOutcome>();
    QCOMPARE(int(outcome.state), int(db::SessionState::Complete));
    QVERIFY(outcome.result->ok);

    // The results table holds every parameter once.
    ResultsTableModel* model = wb->results()->model();
    QCOMPARE(model->rowCount(), kNumCalibParams);
    std::set<int> params;
    for (int r = 0; r < model->rowCount(); ++r) params.insert(model->parameterAt(r));
    QCOMPARE(int(params.size()), kNumCalibParams);
    QCOMPARE(model->columnCount(),
             int(ResultsTableModel::ColumnCount));  // truth known: truth and error columns
    QVERIFY(!model->data(model->index(0, ResultsTableModel::Estimate)).toString().isEmpty());
    QVERIFY(!wb->results()->verdictLabel()->text().isEmpty());

    // The archive: one complete session with its estimate, truth and history.
    db::Archive* archive = wb->archive();
    const QList<db::SessionRecord> sessions = archive->listSessions();
    QCOMPARE(sessions.size(), 1);
    QCOMPARE(int(sessions[0].state), int(db::SessionState::Complete));
    QCOMPARE(int(sessions[0].source), int(db::SessionSource::Simulation));
    QCOMPARE(sessions[0].unitSerial, QStringLiteral("RINS-0042"));
    int estimates = 0, truths = 0;
    for (const db::ParameterSetRecord& p : archive->parameterSets(sessions[0].id)) {
      estimates += p.kind == db::ParameterKind::Estimate;
      truths += p.kind == db::ParameterKind::Truth;
      if (p.kind == db::ParameterKind::Estimate)
        QVERIFY(nearlyEqual(p.parameters().value, outcome.result->estimate));
    }
    QCOMPARE(estimates, 1);
    QCOMPARE(truths, 1);
    const auto history = archive->loadHistory(sessions[0].id);
    QVERIFY(history);
    QCOMPARE(std::size_t(history->rows()), outcome.result->history.size());
    QCOMPARE(wb->convergence()->history().size(), outcome.result->history.size());
    QCOMPARE(archive->acceptanceResults(sessions[0].id).size(), 1);
    // The plots show what the GUI received: one forward-pass curve per parameter.
    QVERIFY(wb->convergence()->refreshCount() > 1);

    // Copy, exports and "make active".
    wb->results()->copyCsv();
    QCOMPARE(QApplication::clipboard()->text().count(QLatin1Char('\n')), kNumCalibParams + 1);
    wb->results()->copyText();
    QVERIFY(QApplication::clipboard()->text().contains(QStringLiteral("Gyro bias x")));
    dialogs_->queueFileName(file(QStringLiteral("result.json")));
    QVERIFY(wb->results()->exportJson());
    QVERIFY(load_params(QFile::encodeName(file(QStringLiteral("result.json"))).toStdString()).sigma);
    dialogs_->queueFileName(file(QStringLiteral("result.comp")));
    QVERIFY(wb->results()->exportCompensation());
    QVERIFY(QFileInfo(file(QStringLiteral("result.comp"))).size() > 0);
    dialogs_->queueFileName(file(QStringLiteral("report.pdf")));
    QVERIFY(wb->results()->exportReport());
    QVERIFY(QFileInfo(file(QStringLiteral("report.pdf"))).size() > 10000);
    // File > Export report... writes the same report.
    dialogs_->queueFileName(file(QStringLiteral("file-menu-report.pdf")));
    fileReport->trigger();
    QVERIFY(QFileInfo(file(QStringLiteral("file-menu-report.pdf"))).size() > 10000);
    dialogs_->queueFileName(file(QStringLiteral("plot.svg")));
    QCOMPARE(wb->convergence()->exportPlot(0, file(QStringLiteral("plot.svg"))), QString());
    QVERIFY(QFileInfo(file(QStringLiteral("plot.svg"))).size() > 0);

    dialogs_->queueAnswer(QMessageBox::No);
    QVERIFY(!wb->results()->makeActive());
    QVERIFY(!archive->activeParameterSet(QStringLiteral("RINS-0042")));
    dialogs_->queueAnswer(QMessageBox::Yes);
    QVERIFY(wb->results()->makeActive());
    QCOMPARE(dialogs_->messages().constLast().kind, QStringLiteral("question"));
    const auto active = archive->activeParameterSet(QStringLiteral("RINS-0042"));
    QVERIFY(active);
    QCOMPARE(active->sessionId, sessions[0].id);
    bool audited = false;
    for (const db::AuditEntry& e : archive->audit(20))
      audited = audited || e.action == QLatin1String("activate");
    QVERIFY(audited);

    // Error against truth: the plots subtract the truth.
    auto* plot = wb->convergence()->plots()[0];
    const auto curves = plot->itemList(QwtPlotItem::Rtti_PlotCurve);
    QVERIFY(!curves.isEmpty());
    auto* curve = static_cast<QwtPlotCurve*>(curves.constLast());
    const double estimate = curve->sample(curve->dataSize() - 1).y();
    wb->convergence()->setShowError(true);
    const double error = curve->sample(curve->dataSize() - 1).y();
    QVERIFY(std::abs(estimate - error) > 1e-6);
    wb->convergence()->setShowError(false);
    // Legend toggles hide a parameter's curves.
    wb->convergence()->setCurveVisible(0, curve->title().text(), false);
    QVERIFY(!curve->isVisible());
    wb->convergence()->setCurveVisible(0, curve->title().text(), true);
    QVERIFY(curve->isVisible());

    wb->docks()[2]->raise();
    QApplication::processEvents();
    w->grab().save(screenshotPath(QStringLiteral("calibration_results_window")));
    wb->results()->grab().save(screenshotPath(QStringLiteral("results_view")));
  }

  void eventLoopStaysResponsiveDuringARun() {
#ifdef __SANITIZE_THREAD__
    QSKIP("ThreadSanitizer slows everything 5-15x: the latency bound is checked in the plain build");
#endif
    auto w = makeWindow(file(QStringLiteral("latency.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    wb->docks()[1]->raise();  // the plots visible: their redraws count
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    LoopProbe probe;
    probe.start();
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    QVERIFY(waitFinished(done));
    probe.stop();
    const double gap = probe.maxGapMs();
    std::printf(
        "event loop during a run: %zu iterations, largest gap %.1f ms (limit 250 ms), %d plot refreshes\n",
        probe.iterations(), gap, wb->convergence()->refreshCount());
    std::fflush(stdout);
    QVERIFY(probe.iterations() > 50);
    QVERIFY2(gap < 250.0, qPrintable(QStringLiteral("largest gap %1 ms").arg(gap)));
  }

  void cancelInTheReversePassStopsAndArchivesAborted() {
    auto w = makeWindow(file(QStringLiteral("cancel.sqlite")), false);  // Table 2, 1800 s
    CalibrationWorkbench* wb = w->calibration();
    CalibrationController* c = wb->controller();
    QSignalSpy done(c, &CalibrationController::finished);
    bool inReverse = false;
    connect(c, &CalibrationController::progressChanged, this,
            [&](const CalibrationProgress& p, double, double) {
              inReverse = inReverse || (p.phase == Phase::Reverse && p.fraction > 0.05);
            });
    QElapsedTimer sinceCancel;
    double toWorkerFinishedMs = -1.0;
    connect(c, &CalibrationController::workerFinished, this,
            [&] { toWorkerFinishedMs = sinceCancel.isValid() ? sinceCancel.nsecsElapsed() / 1e6 : -1.0; });
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(inReverse, 60000);
    QVERIFY(c->isRunning());
    QVERIFY(wb->panel()->progressBar()->text().contains(QStringLiteral("Reverse pass, round 1 of 3")));
    LoopProbe probe;
    probe.start();
    sinceCancel.start();
    QTest::mouseClick(wb->panel()->cancelButton(), Qt::LeftButton);
    QVERIFY(waitFinished(done, 5000));
    probe.stop();
    std::printf(
        "cancel in the reverse pass: %.1f ms to the worker's finished signal (controller: %.1f ms, limit "
        "200 ms); largest event-loop gap %.1f ms\n",
        toWorkerFinishedMs, c->lastCancelLatencyMs(), probe.maxGapMs());
    std::fflush(stdout);
    QVERIFY(toWorkerFinishedMs >= 0.0);
    QVERIFY2(toWorkerFinishedMs < 200.0, qPrintable(QStringLiteral("%1 ms").arg(toWorkerFinishedMs)));
    QVERIFY(probe.maxGapMs() < 250.0);
    QTRY_VERIFY_WITH_TIMEOUT(!c->isWorkerRunning(), 2000);
    QVERIFY(!c->isRunning());
    QVERIFY(wb->panel()->runButton()->isEnabled());

    const auto outcome = done.first().first().value<CalibrationOutcome>();
    QCOMPARE(int(outcome.state), int(db::SessionState::Aborted));
    const QList<db::SessionRecord> sessions = wb->archive()->listSessions();
    QCOMPARE(sessions.size(), 1);
    QCOMPARE(int(sessions[0].state), int(db::SessionState::Aborted));
    QCOMPARE(sessions[0].endReason, QStringLiteral("cancelled by the operator"));
    QVERIFY(sessions[0].endedUtc.isValid());
    // What was computed is kept: the estimate so far and the history of the partial pass.
    QCOMPARE(wb->archive()->parameterSets(sessions[0].id).size(), 2);  // estimate and truth
    const auto history = wb->archive()->loadHistory(sessions[0].id);
    QVERIFY(history && history->rows() > 0);
    QVERIFY(wb->archive()->acceptanceResults(sessions[0].id).isEmpty());
    QVERIFY(wb->results()->verdictLabel()->text().startsWith(QStringLiteral("ABORTED")));
  }

  void archiveBrowserShowsBatchSessions() {
    const QString db = file(QStringLiteral("batch.sqlite"));
    std::ofstream(QFile::encodeName(file(QStringLiteral("short.json"))).toStdString()) << kShortPath;
    std::ofstream(QFile::encodeName(file(QStringLiteral("loose.json"))).toStdString())
        << R"({"format": "rinscal-limits/1", "name": "short test session"})";
    for (const char* seed : {"7", "8"}) {
      QProcess p;
      p.setProcessChannelMode(QProcess::MergedChannels);
      p.start(QStringLiteral(RINSCAL_EXECUTABLE),
              {QStringLiteral("--batch"), QStringLiteral("--simulate"), QStringLiteral("--path"),
               file(QStringLiteral("short.json")), QStringLiteral("--rate"), QStringLiteral("100"),
               QStringLiteral("--seed"), QLatin1String(seed), QStringLiteral("--limits"),
               file(QStringLiteral("loose.json")), QStringLiteral("--db"), db, QStringLiteral("--unit"),
               QStringLiteral("RINS-0042"), QStringLiteral("--operator"), QStringLiteral("qa-batch"),
               QStringLiteral("--quiet")});
      QVERIFY(p.waitForFinished(120000));
      QVERIFY2(p.exitCode() == 0, p.readAll().constData());
    }
    auto w = makeWindow(db);
    CalibrationWorkbench* wb = w->calibration();
    ArchiveBrowser* browser = wb->archiveBrowser();
    QCOMPARE(browser->sessions()->rowCount(), 2);
    QCOMPARE(browser->proxy()->rowCount(), 2);
    // Filter by text and by unit, sort by column.
    browser->textFilter()->setText(QStringLiteral("qa-batch"));
    QCOMPARE(browser->proxy()->rowCount(), 2);
    browser->textFilter()->setText(QStringLiteral("nobody"));
    QCOMPARE(browser->proxy()->rowCount(), 0);
    browser->textFilter()->clear();
    QCOMPARE(browser->unitFilter()->count(), 2);  // all units, RINS-0042
    browser->table()->sortByColumn(SessionListModel::Id, Qt::AscendingOrder);
    const qint64 first = browser->proxy()->index(0, 0).data(SessionListModel::SortRole).toLongLong();
    const qint64 second = browser->proxy()->index(1, 0).data(SessionListModel::SortRole).toLongLong();
    QVERIFY(first < second);
    QCOMPARE(browser->proxy()->index(0, SessionListModel::State).data().toString(),
             QStringLiteral("complete"));
    QCOMPARE(browser->proxy()->index(0, SessionListModel::Source).data().toString(),
             QStringLiteral("simulation"));

    // Opening redraws the stored history without recomputing.
    QSignalSpy opened(browser, &ArchiveBrowser::sessionOpened);
    QVERIFY(browser->openSession(first));
    QCOMPARE(opened.count(), 1);
    const auto stored = db::historyPoints(*wb->archive()->loadHistory(first));
    QVERIFY(!stored.empty());
    QCOMPARE(wb->convergence()->history().size(), stored.size());
    std::size_t points = 0;  // curves of the first parameter of plot 0, over both passes
    const QString name = static_cast<QwtPlotCurve*>(
                             wb->convergence()->plots()[0]->itemList(QwtPlotItem::Rtti_PlotCurve).first())
                             ->title()
                             .text();
    for (QwtPlotItem* item : wb->convergence()->plots()[0]->itemList(QwtPlotItem::Rtti_PlotCurve))
      if (item->title().text() == name) points += static_cast<QwtPlotCurve*>(item)->dataSize();
    QCOMPARE(points, stored.size());
    QCOMPARE(wb->results()->model()->rowCount(), kNumCalibParams);
    QVERIFY(wb->results()->verdictLabel()->text().startsWith(QStringLiteral("ACCEPTED")));

    // Comparison: second minus first, per parameter, in user units.
    QVERIFY(browser->compareSessions(first, second));
    ParameterComparisonModel* cmp = browser->comparison();
    QCOMPARE(cmp->rowCount(), kNumCalibParams);
    auto estimate = [&](qint64 id) {
      for (const db::ParameterSetRecord& p : wb->archive()->parameterSets(id))
        if (p.kind == db::ParameterKind::Estimate) return p.parameters().value.to_vector();
      return CalibVector(CalibVector::Zero());
    };
    const CalibVector a = estimate(first), b = estimate(second);
    double largest = 0.0;
    for (int i = 0; i < kNumCalibParams; ++i) {
      const double expected = (b[i] - a[i]) / calib_param_units()[i].si_per_unit;
      QVERIFY(std::abs(cmp->differenceUser(i) - expected) <= 1e-9 * std::max(1.0, std::abs(expected)));
      largest = std::max(largest, std::abs(expected));
      // Highlighted exactly where the difference exceeds the change limit.
      const ParamLimit limit = default_limits().limit_for(i);
      QCOMPARE(cmp->beyondLimit(i), limit.max_change && std::abs(b[i] - a[i]) > *limit.max_change);
      const QModelIndex cell = cmp->index(0, ParameterComparisonModel::Difference);
      if (cmp->parameterAt(0) == i) QCOMPARE(cell.data(Qt::BackgroundRole).isValid(), cmp->beyondLimit(i));
    }
    QVERIFY(largest > 0.0);  // two seeds, two estimates
    browser->grab().save(screenshotPath(QStringLiteral("archive_browser")));

    // Delete asks first, and the archive audits it.
    dialogs_->queueAnswer(QMessageBox::No);
    QVERIFY(!browser->deleteSession(first));
    QCOMPARE(browser->sessions()->rowCount(), 2);
    dialogs_->queueAnswer(QMessageBox::Yes);
    QVERIFY(browser->deleteSession(first));
    QCOMPARE(browser->sessions()->rowCount(), 1);
    bool audited = false;
    for (const db::AuditEntry& e : wb->archive()->audit(20))
      audited = audited ||
                (e.action == QLatin1String("delete") && e.object == QStringLiteral("session %1").arg(first));
    QVERIFY(audited);
  }

  void runOnTheOpenLog() {
    // A recorded log (native .rlog, written by core from a simulation) opened in the window.
    Scenario sc = default_scenario();
    sc.path = path_from_json(kShortPath);
    sc.duration_s = sc.path.end_s;
    sc.rate_hz = 100.0;
    sc.unit_serial = "RINS-LOG-7";
    const QString logFile = file(QStringLiteral("session.rlog"));
    // The unit warms at 0.01 degC/s (36 degC/h) from 20 degC.
    ImuLog log = simulate_log(sc);
    log.header.has_temperature = true;
    double sum = 0.0, lo = 1e9, hi = -1e9;
    for (ImuSample& s : log.samples) {
      s.temperature_c = 20.0 + 0.01 * (s.t_s - log.samples.front().t_s);
      sum += s.temperature_c;
      lo = std::min(lo, s.temperature_c);
      hi = std::max(hi, s.temperature_c);
    }
    const double mean = sum / static_cast<double>(log.samples.size());
    write_native_log(log, QFile::encodeName(logFile).toStdString());
    auto w = makeWindow(file(QStringLiteral("log.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    QSignalSpy loaded(w->logLoader(), &LogLoader::loaded);
    w->openLogFile(logFile);
    QVERIFY(loaded.wait(30000));
    QCOMPARE(int(wb->panel()->source()), int(db::SessionSource::Log));
    QCOMPARE(wb->panel()->unitSerial(), QStringLiteral("RINS-LOG-7"));
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    QVERIFY(waitFinished(done));
    const auto outcome = done.first().first().value<CalibrationOutcome>();
    QCOMPARE(int(outcome.state), int(db::SessionState::Complete));
    QVERIFY(!outcome.truth);  // a log carries no truth: no "error against truth"
    QCOMPARE(wb->results()->model()->columnCount(), int(ResultsTableModel::Truth));
    const QList<db::SessionRecord> sessions = wb->archive()->listSessions();
    QCOMPARE(sessions.size(), 1);
    QCOMPARE(int(sessions[0].source), int(db::SessionSource::Log));
    QCOMPARE(sessions[0].unitSerial, QStringLiteral("RINS-LOG-7"));
    QCOMPARE(sessions[0].logSha256.size(), 64);
    // The session's temperature: in the results, archived, and plotted over time.
    const SessionTemperature& t = sessions[0].temperature;
    QCOMPARE(t.samples, log.samples.size());
    QVERIFY2(std::abs(t.mean_c - mean) < 1e-9 && std::abs(t.span_c() - (hi - lo)) < 1e-9 &&
                 std::abs(t.rate_c_per_h - 36.0) < 1e-6,
             qPrintable(QStringLiteral("%1 %2 %3").arg(t.mean_c).arg(t.span_c()).arg(t.rate_c_per_h)));
    QCOMPARE(wb->results()->temperatureLabel()->text(),
             QStringLiteral("Temperature: mean %1 \u00b0C, span %2 \u00b0C, rate +36.00 \u00b0C/h.")
                 .arg(mean, 0, 'f', 2)
                 .arg(hi - lo, 0, 'f', 2));
    QwtPlot* plot = wb->convergence()->temperaturePlot();
    const QwtPlotItemList items = plot->itemList(QwtPlotItem::Rtti_PlotCurve);
    QCOMPARE(items.size(), 1);
    const auto* curve = static_cast<const QwtPlotCurve*>(items[0]);
    QVERIFY(curve->dataSize() <= 2000 && curve->dataSize() >= 1000);
    // Each point is the mean of a run of consecutive samples: on the ramp.
    for (std::size_t i : {std::size_t(0), curve->dataSize() - 1}) {
      const QPointF p = curve->sample(i);
      QVERIFY2(std::abs(p.y() - (20.0 + 0.01 * p.x())) < 1e-9, qPrintable(QString::number(p.y())));
    }
    QVERIFY(plot->title().text().startsWith(QStringLiteral("Temperature: mean ")));
    wb->results()->grab().save(screenshotPath(QStringLiteral("results_view_temperature")));
    wb->convergence()->figureTabs()->setCurrentWidget(plot);
    QCoreApplication::processEvents();
    wb->convergence()->grab().save(screenshotPath(QStringLiteral("convergence_temperature")));
    // The archive browser lists it with its mean, the span and rate in the tooltip.
    ArchiveBrowser* browser = wb->archiveBrowser();
    browser->refresh();
    const QModelIndex cell = browser->proxy()->index(0, SessionListModel::Temperature);
    QCOMPARE(cell.data().toString(), QStringLiteral("%1 \u00b0C").arg(mean, 0, 'f', 2));
    QVERIFY(cell.data(Qt::ToolTipRole).toString().endsWith(QStringLiteral("rate +36.00 \u00b0C/h")));
    // Opened again from the archive: the summary, without the samples.
    QVERIFY(browser->openSession(sessions[0].id));
    QCOMPARE(wb->results()->temperatureLabel()->text(),
             QStringLiteral("Temperature: mean %1 \u00b0C, span %2 \u00b0C, rate +36.00 \u00b0C/h.")
                 .arg(mean, 0, 'f', 2)
                 .arg(hi - lo, 0, 'f', 2));
    QVERIFY(plot->itemList(QwtPlotItem::Rtti_PlotCurve).isEmpty());
    QVERIFY(plot->title().text().endsWith(QStringLiteral("(the log's samples are not open here)")));
  }

  void aDelayTheModelLeavesOutRejectsTheRunInTheWindow() {
    // A log whose accelerometers sample 1 ms after the gyros, calibrated with
    // the delay "off" in the panel: the model check finds the delay, the
    // verdict is a rejection and the results say which check, with its
    // figure and bound.
    Scenario sc = default_scenario();
    sc.path = path_from_json(kShortPath);
    sc.duration_s = sc.path.end_s;
    sc.rate_hz = 100.0;
    sc.timing.accel_delay_s = units::ms(1.0);
    const QString logFile = file(QStringLiteral("delayed.rlog"));
    write_native_log(simulate_log(sc), QFile::encodeName(logFile).toStdString());
    auto w = makeWindow(file(QStringLiteral("delay.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    QSignalSpy loaded(w->logLoader(), &LogLoader::loaded);
    w->openLogFile(logFile);
    QVERIFY(loaded.wait(30000));
    wb->panel()->findChild<QComboBox*>(QStringLiteral("accelDelay"))->setCurrentIndex(1);
    // The a-priori sigmas the panel edits are the 30 parameters'; the delay keeps its own.
    QCOMPARE(wb->panel()->runSettings().filter.prior_sigma.accel_delay_s,
             default_filter_settings().prior_sigma.accel_delay_s);
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
    QVERIFY(waitFinished(done));
    const auto outcome = done.first().first().value<CalibrationOutcome>();
    QCOMPARE(int(outcome.state), int(db::SessionState::Complete));
    QVERIFY2(outcome.acceptance.model_check_failed(),
             model_check_summary(outcome.acceptance.model_check).c_str());
    QVERIFY(outcome.acceptance.model_check.delay_z > kMaxDelayZ);
    const QString verdict = wb->results()->findChild<QLabel*>(QStringLiteral("verdictLabel"))->text();
    QVERIFY2(verdict.contains(QStringLiteral("REJECTED")) &&
                 verdict.contains(QStringLiteral("the data show an effect the error model leaves out")),
             qPrintable(verdict));
    const QString check = wb->results()->findChild<QLabel*>(QStringLiteral("resultsNoise"))->text();
    QVERIFY2(check.contains(QStringLiteral("Model check: FAILED: the data show an accelerometer delay of")) &&
                 check.contains(QStringLiteral("bound 4")),
             qPrintable(check));
    wb->results()->grab().save(screenshotPath(QStringLiteral("results_model_check")));
  }

  void openedLogShowsItsNoiseAndTheRunUsesThePanels() {
    // The default unit's white noise (ARW 0.0005 deg/sqrt(h), VRW 20 ug/sqrt(Hz)) on the
    // short path at 100 Hz, without the pulse quantization: at 100 Hz undithered 0.2-arcsec
    // pulses hide the gyros' white noise (tests/app/test_noise.sh, docs/accuracy.md).
    Scenario sc = default_scenario();
    sc.path = path_from_json(kShortPath);
    sc.duration_s = sc.path.end_s;
    sc.rate_hz = 100.0;
    sc.sensors.gyro_quantum_rad = 0.0;
    sc.sensors.accel_quantum_m_s = 0.0;
    sc.unit_serial = "RINS-NOISE";
    const double arw = units::to_deg_per_sqrt_h(sc.sensors.gyro_arw_rad_sqrt_s);
    const double vrw = units::to_ug_per_sqrt_hz(sc.sensors.accel_vrw_m_s_sqrt_s);
    QCOMPARE(arw, 0.0005);
    QCOMPARE(vrw, 20.0);
    const QString logFile = file(QStringLiteral("noise.rlog"));
    write_native_log(simulate_log(sc), QFile::encodeName(logFile).toStdString());

    auto w = makeWindow(file(QStringLiteral("noise.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    CalibrationPanel* panel = wb->panel();
    AllanView* view = wb->allanView();
    QSignalSpy loaded(w->logLoader(), &LogLoader::loaded);
    QSignalSpy analysed(wb->noiseAnalysis(), &NoiseAnalysis::finished);
    w->openLogFile(logFile);
    QVERIFY(loaded.wait(30000));
    // The analysis runs on its worker while the window's event loop goes on.
    QVERIFY(analysed.count() == 0 && wb->noiseAnalysis()->isRunning());
    QVERIFY(view->statusLabel()->text().contains(QStringLiteral("computing the Allan deviation")));
    QCOMPARE(panel->findChild<QLabel*>(QStringLiteral("gyroArwOrigin"))->text(),
             QStringLiteral("the default"));
    QVERIFY(analysed.wait(30000));
    const auto id = wb->noiseAnalysis()->identification();
    QVERIFY(id);
    QVERIFY(id->usable());
    QVERIFY2(id->dwells.size() >= 7, qPrintable(QString::number(id->dwells.size())));

    // Both plots: per axis a curve and its fit, and the confidence bars.
    for (int triad = 0; triad < 2; ++triad) {
      report::AllanPlot* plot = view->plot(triad);
      QVERIFY(plot);
      QCOMPARE(plot->itemList(QwtPlotItem::Rtti_PlotCurve).size(), 6);
      const QwtPlotItemList bars = plot->itemList(QwtPlotItem::Rtti_PlotIntervalCurve);
      QCOMPARE(bars.size(), 3);
      QVERIFY(static_cast<QwtPlotIntervalCurve*>(bars.first())->dataSize() >= 8);
    }
    // The table's white noise of every axis within 10 % of the simulated one (about 2 % is 1-sigma).
    for (int axis = 0; axis < 3; ++axis) {
      const double gyro = view->terms(0)->index(axis, 0).data(NoiseTermsModel::ValueRole).toDouble();
      const double accel = view->terms(1)->index(axis, 0).data(NoiseTermsModel::ValueRole).toDouble();
      QVERIFY2(std::abs(gyro / arw - 1.0) < 0.10,
               qPrintable(QStringLiteral("gyro %1: %2").arg(axis).arg(gyro)));
      QVERIFY2(std::abs(accel / vrw - 1.0) < 0.10,
               qPrintable(QStringLiteral("accel %1: %2").arg(axis).arg(accel)));
      QVERIFY(view->terms(0)->index(axis, 0).data().toString().contains(QStringLiteral("\u00b1")));
    }
    QCOMPARE(view->terms(0)->headerData(0, Qt::Horizontal).toString(), QStringLiteral("ARW\n(deg/\u221ah)"));
    QCOMPARE(view->terms(1)->headerData(0, Qt::Horizontal).toString(), QStringLiteral("VRW\n(ug/\u221aHz)"));

    // The panel: the identified noise (the noisiest axis of each triad), said so.
    auto* arwSpin = panel->findChild<QDoubleSpinBox*>(QStringLiteral("gyroArw"));
    auto* vrwSpin = panel->findChild<QDoubleSpinBox*>(QStringLiteral("accelVrw"));
    auto* arwOrigin = panel->findChild<QLabel*>(QStringLiteral("gyroArwOrigin"));
    auto* vrwOrigin = panel->findChild<QLabel*>(QStringLiteral("accelVrwOrigin"));
    QCOMPARE(arwOrigin->text(), QStringLiteral("identified from the data"));
    QCOMPARE(vrwOrigin->text(), QStringLiteral("identified from the data"));
    QVERIFY(std::abs(arwSpin->value() / arw - 1.0) < 0.10);
    QVERIFY(std::abs(vrwSpin->value() / vrw - 1.0) < 0.10);
    QVERIFY(std::abs(arwSpin->value() - units::to_deg_per_sqrt_h(id->gyro_arw_rad_sqrt_s)) <= 0.5e-6);
    QVERIFY(std::abs(vrwSpin->value() - units::to_ug_per_sqrt_hz(id->accel_vrw_m_s_sqrt_s)) <= 0.005);

    wb->docks()[4]->raise();
    wb->docks()[0]->raise();
    w->resizeDocks({wb->docks()[0], wb->docks()[4]}, {440, 1100}, Qt::Horizontal);
    QApplication::processEvents();
    view->grab().save(screenshotPath(QStringLiteral("allan_view")));
    panel->findChild<QScrollArea*>()->ensureWidgetVisible(
        panel->findChild<QGroupBox*>(QStringLiteral("noiseBox")));
    panel->grab().save(screenshotPath(QStringLiteral("calibration_panel_noise")));
    w->grab().save(screenshotPath(QStringLiteral("allan_window")));

    // Automatic: the run identifies the same noise from the same samples, and uses it.
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    QVERIFY(waitFinished(done));
    const auto automatic = done.takeFirst().first().value<CalibrationOutcome>();
    QCOMPARE(int(automatic.state), int(db::SessionState::Complete));
    QCOMPARE(int(automatic.result->noise.gyro_origin), int(NoiseOrigin::Identified));
    QCOMPARE(int(automatic.result->noise.accel_origin), int(NoiseOrigin::Identified));
    QCOMPARE(automatic.result->noise.gyro_arw_rad_sqrt_s, id->gyro_arw_rad_sqrt_s);
    QCOMPARE(automatic.result->noise.accel_vrw_m_s_sqrt_s, id->accel_vrw_m_s_sqrt_s);
    QVERIFY2(wb->results()->noiseLabel()->text().contains(QStringLiteral("(identified from the data)")),
             qPrintable(wb->results()->noiseLabel()->text()));
    QVERIFY(wb->results()->noiseLabel()->text().contains(QStringLiteral("Consistency: the sigma agrees")));

    // An edit makes the noise the settings', and the run uses exactly what the panel shows.
    arwSpin->setValue(0.0012);
    QCOMPARE(arwOrigin->text(), QStringLiteral("from the settings"));
    QCOMPARE(vrwOrigin->text(), QStringLiteral("from the settings"));
    const double vrwShown = vrwSpin->value();
    QTest::mouseClick(panel->runButton(), Qt::LeftButton);
    QVERIFY(waitFinished(done));
    const auto edited = done.takeFirst().first().value<CalibrationOutcome>();
    QCOMPARE(int(edited.state), int(db::SessionState::Complete));
    QCOMPARE(int(edited.result->noise.gyro_origin), int(NoiseOrigin::Settings));
    QCOMPARE(int(edited.result->noise.accel_origin), int(NoiseOrigin::Settings));
    QVERIFY(std::abs(edited.result->noise.gyro_arw_rad_sqrt_s / units::deg_per_sqrt_h(0.0012) - 1.0) < 1e-12);
    QVERIFY(std::abs(edited.result->noise.accel_vrw_m_s_sqrt_s / units::ug_per_sqrt_hz(vrwShown) - 1.0) <
            1e-12);
    QVERIFY2(wb->results()->noiseLabel()->text().contains(
                 QStringLiteral("ARW 0.0012 deg/\u221ah (from the settings)")),
             qPrintable(wb->results()->noiseLabel()->text()));
    wb->docks()[2]->raise();
    QApplication::processEvents();
    wb->results()->grab().save(screenshotPath(QStringLiteral("results_view_noise")));
    // The archive keeps the noise with the verdict, and shows it when the session is opened again.
    const auto reopened = outcomeFromArchive(*wb->archive(), *edited.sessionId);
    QVERIFY(reopened && reopened->noiseKnown);
    QCOMPARE(int(reopened->result->noise.gyro_origin), int(NoiseOrigin::Settings));
    QVERIFY(std::abs(reopened->result->noise.gyro_arw_rad_sqrt_s / units::deg_per_sqrt_h(0.0012) - 1.0) <
            1e-9);

    // Automatic again: back to what the data show.
    QTest::mouseClick(panel->findChild<QPushButton*>(QStringLiteral("noiseAutomaticButton")), Qt::LeftButton);
    QCOMPARE(arwOrigin->text(), QStringLiteral("identified from the data"));
    QCOMPARE(int(panel->settings().noise_origin), int(NoiseOrigin::Defaults));
    QVERIFY(std::abs(arwSpin->value() - units::to_deg_per_sqrt_h(id->gyro_arw_rad_sqrt_s)) <= 0.5e-6);
    // A simulated session's unit declares its noise.
    panel->setSource(db::SessionSource::Simulation);
    QCOMPARE(arwOrigin->text(), QStringLiteral("declared by the unit"));
    QCOMPARE(arwSpin->value(), 0.0005);
  }

  void logWithoutStaticDwellsSaysWhy() {
    // Turning all the time: no still run of 10 s to take the noise from.
    Scenario sc = default_scenario();
    sc.path = path_from_json(R"({"format": "rinscal-path/1", "end_s": 120, "steps": [
      {"start_s": 0, "axis": "inner", "angle_deg": 2350, "rate_deg_s": 20, "accel_deg_s2": 100}]})");
    sc.duration_s = 120.0;
    sc.rate_hz = 100.0;
    const QString logFile = file(QStringLiteral("spinning.rlog"));
    write_native_log(simulate_log(sc), QFile::encodeName(logFile).toStdString());
    auto w = makeWindow(file(QStringLiteral("spinning.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    QSignalSpy analysed(wb->noiseAnalysis(), &NoiseAnalysis::finished);
    w->openLogFile(logFile);
    QVERIFY(analysed.wait(30000));
    QVERIFY(wb->noiseAnalysis()->identification()->dwells.empty());
    AllanView* view = wb->allanView();
    const QString status = view->statusLabel()->text();
    QVERIFY2(status.startsWith(QStringLiteral(
                 "spinning.rlog: no static dwell of at least 10 s in the data to identify the noise from")),
             qPrintable(status));
    QVERIFY(!view->plot(0) && !view->plot(1));
    QCOMPARE(view->terms(0)->rowCount(), 0);
    CalibrationPanel* panel = wb->panel();
    QCOMPARE(panel->findChild<QLabel*>(QStringLiteral("gyroArwOrigin"))->text(),
             QStringLiteral("the default"));
    QCOMPARE(panel->findChild<QLabel*>(QStringLiteral("accelVrwOrigin"))->text(),
             QStringLiteral("the default"));
    QVERIFY(panel->findChild<QLabel*>(QStringLiteral("noiseNote"))
                ->text()
                .startsWith(QStringLiteral("no static dwell")));
    QCOMPARE(panel->findChild<QDoubleSpinBox*>(QStringLiteral("gyroArw"))->value(), 0.0005);
    wb->docks()[4]->raise();
    QApplication::processEvents();
    view->grab().save(screenshotPath(QStringLiteral("allan_view_no_dwell")));
  }

  void sessionsCutOffByACrashShowAsInterrupted() {
    // A session left "recording" by a program that died (started before this
    // one) is interrupted; one being recorded by this program is recording.
    QTemporaryDir dir;
    rinscal::db::Archive a;
    QCOMPARE(a.open(dir.filePath(QStringLiteral("a.sqlite"))), QString());
    rinscal::ui::SessionListModel model;
    rinscal::db::NewSession old;
    old.unitSerial = QStringLiteral("RINS-OLD");
    old.startedUtc = rinscal::ui::SessionListModel::programStartUtc().addSecs(-3600);
    QVERIFY(a.createSession(old));
    QTest::qWait(20);
    rinscal::db::NewSession now;
    now.unitSerial = QStringLiteral("RINS-NOW");
    QVERIFY(a.createSession(now));
    model.refresh(a);
    QCOMPARE(model.rowCount(), 2);
    QMap<QString, QString> state;
    for (int r = 0; r < 2; ++r)
      state[model.index(r, rinscal::ui::SessionListModel::Unit).data().toString()] =
          model.index(r, rinscal::ui::SessionListModel::State).data().toString();
    QCOMPARE(state.value(QStringLiteral("RINS-OLD")), QStringLiteral("interrupted"));
    QCOMPARE(state.value(QStringLiteral("RINS-NOW")), QStringLiteral("recording"));
  }

  void abortedSessionsShowWhyTheyEnded() {
    QTemporaryDir dir;
    rinscal::db::Archive a;
    QCOMPARE(a.open(dir.filePath(QStringLiteral("a.sqlite"))), QString());
    rinscal::db::NewSession ns;
    ns.unitSerial = QStringLiteral("RINS-FULL");
    const auto id = a.createSession(ns);
    QVERIFY(id);
    const QString why = QStringLiteral("recording: /data/x.rlog: cannot write: File too large");
    QVERIFY(a.finishSession(*id, rinscal::db::SessionState::Aborted, why));
    rinscal::ui::SessionListModel model;
    model.refresh(a);
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(model.index(0, rinscal::ui::SessionListModel::State).data().toString(),
             QStringLiteral("aborted"));
    const QString tip = model.index(0, rinscal::ui::SessionListModel::State).data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.endsWith(QStringLiteral("\nEnded: ") + why), qPrintable(tip));
  }

  // The panel's limits chooser. A strict file (gyro bias 1-sigma at
  // most 1e-9 deg/h) rejects the short run, a loose one without a name (named
  // after its file) accepts it; the verdict, the report and the archive name
  // the chosen limits and keep the file's exact text, and only the accepted
  // estimate becomes the unit's active set. A bad file is refused with the
  // parser's message and the previous choice stays.
  void chosenLimitsJudgeTheRunAndTheArchiveKeepsThem() {
    const QByteArray strictText =
        "{\"format\": \"rinscal-limits/1\", \"name\": \"Strict test limits\",\n"
        "  \"groups\": {\"gyro_bias\": {\"unit\": \"deg/h\", \"max_sigma\": 1e-9}}}\n";
    const QByteArray looseText =
        "{\"format\": \"rinscal-limits/1\", \"comment\": \"everything but the gyro bias unlimited\",\n"
        "  \"groups\": {\"gyro_bias\": {\"max_sigma\": 1000}}}\n";
    const QByteArray badText =
        "{\"format\": \"rinscal-limits/1\", \"groups\": {\"gyro_bias\": {\"max_sigma\": -1}}}";
    const QString strict = file(QStringLiteral("strict.json")), loose = file(QStringLiteral("loose.json")),
                  bad = file(QStringLiteral("bad.json"));
    for (const auto& [name, text] : {std::pair{strict, strictText}, {loose, looseText}, {bad, badText}}) {
      QFile f(name);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(text);
    }
    auto w = makeWindow(file(QStringLiteral("limits.sqlite")));
    CalibrationWorkbench* wb = w->calibration();
    wb->docks()[0]->raise();
    LimitsChooser* chooser = wb->panel()->limitsChooser();
    QComboBox* combo = chooser->combo();
    QCOMPARE(chooser->limits().name, shippedLimits().name);
    QCOMPARE(combo->currentText(), QStringLiteral("Shipped defaults (%1)").arg(shippedLimits().name));
    QCOMPARE(combo->count(), 2);  // the defaults and "Choose file..."
    // The user picks "Choose file..." (the last item) and the dialog answers.
    auto chooseThroughDialog = [&](const QString& name) {
      dialogs_->queueFileName(name);
      combo->setFocus();
      QTest::keyClick(combo, Qt::Key_End);
    };
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    auto runOnce = [&]() -> CalibrationOutcome {
      done.clear();
      QTest::mouseClick(wb->panel()->runButton(), Qt::LeftButton);
      if (!waitFinished(done)) return {};
      return done.first().first().value<CalibrationOutcome>();
    };
    auto storedLimits = [&](const CalibrationOutcome& o) {
      const QList<db::AcceptanceRecord> a = wb->archive()->acceptanceResults(o.sessionId.value_or(-1));
      return a.isEmpty() ? QString() : a.constLast().limitsJson;
    };

    chooseThroughDialog(strict);
    QCOMPARE(dialogs_->fileDialogs().constLast(), QStringLiteral("Choose acceptance limits"));
    QCOMPARE(chooser->limits().name, QStringLiteral("Strict test limits"));
    QCOMPARE(chooser->nameLabel()->text(), QStringLiteral("Judged against: Strict test limits"));
    QCOMPARE(combo->currentText(), QStringLiteral("strict.json"));
    wb->panel()->findChild<QScrollArea*>()->ensureWidgetVisible(chooser);
    QApplication::processEvents();
    wb->panel()->grab().save(screenshotPath(QStringLiteral("calibration_panel_limits")));

    const CalibrationOutcome rejected = runOnce();
    QCOMPARE(int(rejected.state), int(db::SessionState::Complete));
    QVERIFY(!rejected.acceptance.passed);
    QCOMPARE(rejected.limitsName, QStringLiteral("Strict test limits"));
    QVERIFY2(wb->results()->verdictLabel()->text().startsWith(
                 QStringLiteral("REJECTED against Strict test limits \u2014 3 of 30 parameters")),
             qPrintable(wb->results()->verdictLabel()->text()));
    QCOMPARE(storedLimits(rejected), QString::fromUtf8(strictText));
    QVERIFY(!wb->archive()->activeParameterSet(QStringLiteral("RINS-0042")));
    // The report exported from the window names them too.
    dialogs_->queueFileName(file(QStringLiteral("strict.pdf")));
    QVERIFY(wb->results()->exportReport());
    const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
    QVERIFY2(!pdftotext.isEmpty(), "pdftotext (poppler-utils) reads the report back");
    QProcess pdf;
    pdf.start(pdftotext, {file(QStringLiteral("strict.pdf")), QStringLiteral("-")});
    QVERIFY(pdf.waitForFinished(30000));
    QVERIFY(QString::fromUtf8(pdf.readAllStandardOutput())
                .contains(QStringLiteral("Limits: Strict test limits")));

    // A bad file: the parser's message, naming the file and the field; the strict limits stay.
    chooseThroughDialog(bad);
    QCOMPARE(dialogs_->messages().constLast().kind, QStringLiteral("error"));
    QCOMPARE(dialogs_->messages().constLast().text,
             bad + QStringLiteral(": groups.gyro_bias.max_sigma: expected a number >= 0 (deg/h)"));
    QCOMPARE(chooser->limits().name, QStringLiteral("Strict test limits"));
    QCOMPARE(combo->currentText(), QStringLiteral("strict.json"));

    chooseThroughDialog(loose);
    QCOMPARE(chooser->limits().name, QStringLiteral("loose.json"));  // no "name": the file's
    const CalibrationOutcome accepted = runOnce();
    QCOMPARE(int(accepted.state), int(db::SessionState::Complete));
    QVERIFY2(wb->results()->verdictLabel()->text().startsWith(QStringLiteral("ACCEPTED against loose.json")),
             qPrintable(wb->results()->verdictLabel()->text()));
    QCOMPARE(storedLimits(accepted), QString::fromUtf8(looseText));
    const auto active = wb->archive()->activeParameterSet(QStringLiteral("RINS-0042"));
    QVERIFY(active);
    QCOMPARE(active->sessionId, *accepted.sessionId);

    // The recent list: the files chosen, most recent first, the refused one not.
    const QStringList recent = {QFileInfo(loose).absoluteFilePath(), QFileInfo(strict).absoluteFilePath()};
    QCOMPARE(LimitsChooser::recentLimitsFiles(), recent);
    QCOMPARE(combo->count(), 4);
    QCOMPARE(combo->itemText(1), QStringLiteral("loose.json"));
    QCOMPARE(combo->itemText(2), QStringLiteral("strict.json"));
    // A recent entry is chosen without the dialog; the shipped defaults come back with the first item.
    const int dialogsAsked = dialogs_->fileDialogs().size();
    QTest::keyClick(combo, Qt::Key_Down);
    QCOMPARE(chooser->limits().name, QStringLiteral("Strict test limits"));
    QCOMPARE(dialogs_->fileDialogs().size(), dialogsAsked);
    QTest::keyClick(combo, Qt::Key_Home);
    QCOMPARE(chooser->limits().name, shippedLimits().name);
    QVERIFY(chooser->limits().fileName.isEmpty());
    // A file deleted since leaves the list.
    QVERIFY(QFile::remove(strict));
    QCOMPARE(LimitsChooser::recentLimitsFiles(), QStringList{recent[0]});
    LimitsChooser fresh(dialogs_);
    QCOMPARE(fresh.combo()->count(), 3);
  }

  // The model beyond the paper's 39 states: the delay and the drift as the
  // settings file spells them, the strengths only where the drift is a
  // random walk of given strengths, and back through setSettings.
  void panelEditsTheModel() {
    QueuedDialogProvider dialogs;
    CalibrationPanel panel(&dialogs);
    auto* delay = panel.findChild<QComboBox*>(QStringLiteral("accelDelay"));
    auto* drift = panel.findChild<QComboBox*>(QStringLiteral("biasDrift"));
    auto* gyro = panel.findChild<QDoubleSpinBox*>(QStringLiteral("gyroBiasDrift"));
    auto* accel = panel.findChild<QDoubleSpinBox*>(QStringLiteral("accelBiasDrift"));
    QVERIFY(delay && drift && gyro && accel);
    FilterSettings f = panel.settings().filter;
    QVERIFY(f.estimate_accel_delay && f.drift_from_data());
    QVERIFY(!gyro->isEnabled());
    QCOMPARE(accel->value(), 28.0);  // the default strength, shown
    delay->setCurrentIndex(1);
    drift->setCurrentIndex(1);
    QVERIFY(gyro->isEnabled() && accel->isEnabled());
    gyro->setValue(0.02);
    accel->setValue(40.0);
    f = panel.settings().filter;
    QVERIFY(!f.estimate_accel_delay && f.drifts());
    QVERIFY(std::abs(f.gyro_bias_drift_rad_s_sqrt_s - units::deg_per_h(0.02) / 60.0) < 1e-18);
    QVERIFY(std::abs(f.accel_bias_drift_m_s2_sqrt_s - units::ug(40.0) / 60.0) < 1e-15);
    CalibrationPanel other(&dialogs);
    other.setSettings(panel.settings());
    QCOMPARE(other.findChild<QComboBox*>(QStringLiteral("biasDrift"))->currentIndex(), 1);
    QCOMPARE(other.findChild<QDoubleSpinBox*>(QStringLiteral("accelBiasDrift"))->value(), 40.0);
    // The bias-temperature states: off by default, on as settings "model.bias_temperature": "estimate".
    auto* temperature = panel.findChild<QComboBox*>(QStringLiteral("biasTemperature"));
    QVERIFY(temperature && !panel.settings().filter.estimate_bias_temperature);
    temperature->setCurrentIndex(1);
    QVERIFY(panel.settings().filter.estimate_bias_temperature);
    other.setSettings(panel.settings());
    QCOMPARE(other.findChild<QComboBox*>(QStringLiteral("biasTemperature"))->currentIndex(), 1);
    panel.resize(420, 900);
    panel.findChild<QWidget*>(QStringLiteral("calibrationSettingsBox"))
        ->grab()
        .save(screenshotPath(QStringLiteral("calibration_panel_model")));
    drift->setCurrentIndex(2);
    f = panel.settings().filter;
    QVERIFY(!f.estimate_bias_drift && !f.drifts() && !f.drift_from_data());
    QVERIFY(!gyro->isEnabled());
  }

  void panelDefaultsAndProgressText() {
    QueuedDialogProvider dialogs;
    CalibrationPanel panel(&dialogs);
    auto* rounds = panel.findChild<QSpinBox*>(QStringLiteral("rounds"));
    rounds->setValue(5);
    auto* prior = panel.findChild<QDoubleSpinBox*>(QStringLiteral("prior_gyro_bias"));
    prior->setValue(0.2);
    QVERIFY(std::abs(panel.settings().filter.prior_sigma.gyro_bias.x() - units::deg_per_h(0.2)) < 1e-15);
    QCOMPARE(panel.settings().rounds, 5);
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("resetDefaultsButton")), Qt::LeftButton);
    QCOMPARE(panel.settings().rounds, CalibrationSettings{}.rounds);
    QVERIFY(nearlyEqual(panel.settings().filter.prior_sigma, default_filter_settings().prior_sigma));
    CalibrationProgress p;
    p.phase = Phase::Forward;
    p.round = 2;
    p.rounds = 3;
    p.fraction = 0.425;
    QCOMPARE(progressText(p, 75.0), QStringLiteral("Forward pass, round 2 of 3 \u00b7 42 % \u00b7 ETA 1:15"));
    p.phase = Phase::Alignment;
    QVERIFY(progressText(p, -1.0).startsWith(QStringLiteral("Coarse alignment")));
  }
};

QTEST_MAIN(TestCalibrationGui)
#include "test_calibration_gui.moc"
