// The archive browser's unit history over 24 sessions written by
// tests/db's archive writer (estimates drawn around a truth with their sigma,
// one 40 sigma off in accel.bias.y, two rejected) and its control chart, on the lab's server of
// CTest's pg_server fixture (RINSCAL_TEST_PG), opened from the window's
// archive field; and a refused location that keeps the archive open.
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_map.h>

#include <QComboBox>
#include <QDockWidget>
#include <QFontMetrics>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <vector>

#include "gui_test_support.h"
#include "rinscal/report/unit_history_plot.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/archive/unit_history_view.h"
#include "rinscal/ui/calibration/calibration_workbench.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::screenshotPath;

namespace {

// Runs a program; whether it exited 0 (else its stderr is printed).
bool run(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  const bool ok = p.waitForFinished(120000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
  if (!ok) qWarning("%s failed: %s", qPrintable(program), p.readAllStandardError().constData());
  return ok;
}

const QwtPlotCurve* curve(const report::UnitHistoryPlot* plot, const QString& title) {
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
    if (item->title().text() == title) return static_cast<QwtPlotCurve*>(item);
  return nullptr;
}

// Points of the plot's curve called title (the sessions of one kind).
int points(const report::UnitHistoryPlot* plot, const QString& title) {
  const QwtPlotCurve* c = curve(plot, title);
  return c ? static_cast<int>(c->dataSize()) : 0;
}

// The level a horizontal line of the plot is drawn at; NaN without it.
double level(const report::UnitHistoryPlot* plot, const QString& title) {
  const QwtPlotCurve* c = curve(plot, title);
  if (!c || c->dataSize() != 2 || c->sample(0).y() != c->sample(1).y()) return NAN;
  return c->sample(0).y();
}

}  // namespace

class TestUnitHistory : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void init() { QSettings().clear(); }

  void historyOfTwentyFourSessionsFromTheServer() {
    const QString server = qEnvironmentVariable("RINSCAL_TEST_PG");
    QVERIFY2(!server.isEmpty(), "RINSCAL_TEST_PG is not set: run through CTest (pg_server fixture)");
    const QString name = QStringLiteral("rinscal_gui_%1").arg(QCoreApplication::applicationPid());
    QVERIFY(run(QStringLiteral("psql"), {QStringLiteral("-q"), server, QStringLiteral("-c"),
                                         QStringLiteral("CREATE DATABASE ") + name}));
    QUrl url(server);
    url.setPath(QLatin1Char('/') + name);
    const QString lab = url.toString();
    QVERIFY(run(QStringLiteral(RINSCAL_ARCHIVE_WRITER),
                {QStringLiteral("history"), lab, QStringLiteral("RINS-H"), QStringLiteral("24")}));

    // The window starts on a station file; the technician types the lab's URL.
    QTemporaryDir dir;
    QueuedDialogProvider* dialogs = nullptr;
    auto w = rinscal::test::makeTestWindow(dir.filePath(QStringLiteral("station.sqlite")), &dialogs);
    CalibrationWorkbench* wb = w->calibration();
    ArchiveBrowser* browser = wb->archiveBrowser();
    QCOMPARE(browser->archiveLocation()->text(), dir.filePath(QStringLiteral("station.sqlite")));
    browser->archiveLocation()->setText(lab);
    QTest::mouseClick(browser->findChild<QPushButton*>(QStringLiteral("openArchiveButton")), Qt::LeftButton);
    QVERIFY2(dialogs->messages().isEmpty(), qPrintable(dialogs->messages().value(0).text));
    QVERIFY(wb->archive()->isServer());
    QCOMPARE(wb->archive()->path(), lab);
    QCOMPARE(QSettings().value(QStringLiteral("archive/path")).toString(), lab);  // kept for the next start
    QCOMPARE(browser->sessions()->rowCount(), 24);

    // Unit history of the selected session's unit.
    browser->table()->selectRow(0);
    QTest::mouseClick(browser->findChild<QPushButton*>(QStringLiteral("unitHistoryButton")), Qt::LeftButton);
    UnitHistoryView* view = browser->unitHistory();
    QCOMPARE(browser->findChild<QTabWidget*>(QStringLiteral("archiveTabs"))->currentWidget(), view);
    QCOMPARE(view->summary()->text(),
             QStringLiteral("RINS-H: 24 session(s), 22 accepted, 2026-01-01 to 2026-11-19"));
    QTableWidget* table = view->table();
    int biasY = -1;
    for (int r = 0; r < table->rowCount(); ++r) {
      const QString parameter = table->item(r, 0)->text();
      if (parameter == QLatin1String("accel.bias.y")) biasY = r;
      QCOMPARE(table->item(r, 2)->text(),
               parameter == QLatin1String("accel.bias.y") ? QStringLiteral("21") : QStringLiteral("22"));
      // Honest sigmas by construction: sd / sigma within [0.5, 1.5], the
      // sampling error of 22 values 3 times over (tests/app/test_archive_server.sh).
      const double ratio = table->item(r, 6)->text().toDouble();
      QVERIFY2(ratio > 0.5 && ratio < 1.5, qPrintable(parameter));
    }
    QVERIFY(biasY >= 0);
    QCOMPARE(table->item(biasY, 7)->text(), QStringLiteral("10"));

    // The plot follows the table: accel.bias.y shows the outlier apart.
    table->setCurrentCell(biasY, 0);
    Q_EMIT table->cellClicked(biasY, 0);
    QCOMPARE(view->parameterCombo()->currentIndex(), biasY);
    QVERIFY(view->plot());
    QCOMPARE(view->plot()->title().text(), QStringLiteral("accel.bias.y"));
    QCOMPARE(points(view->plot(), QStringLiteral("outlier")), 1);
    QCOMPARE(points(view->plot(), QStringLiteral("rejected")), 2);
    QCOMPARE(points(view->plot(), QStringLiteral("accepted \u00b1 1\u03c3")), 21);

    // Its control chart: limits from the first 8 accepted sessions (1-5, 7-9:
    // the 6th was rejected), recomputed here from the estimates as archived,
    // the centre their mean and sigma the larger of their mean moving range
    // / 1.128 and the sessions' stated 1.5.
    const UnitHistory& h = view->history()->history;
    std::vector<double> x;
    for (const UnitSession& s : h.sessions)
      if (s.accepted && x.size() < 8)
        x.push_back(s.estimate.value.to_vector()[biasY] / calib_param_units()[biasY].si_per_unit);
    QCOMPARE(x.size(), 8u);
    double mean = 0.0, range = 0.0;
    for (std::size_t i = 0; i < 8; ++i) {
      mean += x[i] / 8.0;
      if (i > 0) range += std::abs(x[i] - x[i - 1]) / 7.0;
    }
    const double sigma = std::max(range / 1.128, 1.5);
    QVERIFY(std::abs(level(view->plot(), QStringLiteral("centre")) - mean) < 1e-9 * mean);
    QVERIFY(std::abs(level(view->plot(), QStringLiteral("UCL, LCL")) - (mean + 3.0 * sigma)) < 1e-9 * mean);
    QVERIFY(std::abs(level(view->plot(), QStringLiteral("LCL")) - (mean - 3.0 * sigma)) < 1e-9 * mean);
    // The 40-sigma session 10 breaks rule 1 and sends the EWMA beyond its
    // limit, where its memory keeps it for the sessions after (a decay of
    // 0.8 a session from 8 of its sigma; session 10 counts in a run rule
    // or two there too); each flagged point ringed once.
    const auto& flagged = view->plot()->violations();
    QVERIFY(!flagged.isEmpty());
    QCOMPARE(flagged[0].text, QStringLiteral("Session 10: 1 beyond 3\u03c3; EWMA beyond its limit"));
    for (int i = 1; i < flagged.size(); ++i)
      QVERIFY2(flagged[i].text.endsWith(QStringLiteral("EWMA beyond its limit")),
               qPrintable(flagged[i].text));
    QCOMPARE(points(view->plot(), QStringLiteral("flagged")), flagged.size());
    // Sessions 10 to 19 are charted points 9 to 17 (18 was rejected), each flagged: one run.
    QCOMPARE(flagged.size(), 9);
    QCOMPARE(table->item(biasY, 8)->text(), QStringLiteral("10\u201319"));
    QVERIFY2(view->chartSummary()->text().contains(QStringLiteral("Flagged: session(s) 10\u201319")),
             qPrintable(view->chartSummary()->text()));
    QVERIFY2(view->chartSummary()->text().contains(QStringLiteral("from the first 8 accepted sessions")),
             qPrintable(view->chartSummary()->text()));
    // The tooltip of the ringed point names its rules; a few pixels away, nothing.
    QTest::qWait(50);
    const QwtScaleMap mx = view->plot()->canvasMap(QwtPlot::xBottom),
                      my = view->plot()->canvasMap(QwtPlot::yLeft);
    const QPoint ring(qRound(mx.transform(flagged[0].at.x())), qRound(my.transform(flagged[0].at.y())));
    QCOMPARE(view->plot()->violationAt(ring), flagged[0].text);
    QVERIFY(view->plot()->violationAt(ring + QPoint(0, 30)).isEmpty());
    QHelpEvent help(QEvent::ToolTip, ring, view->plot()->canvas()->mapToGlobal(ring));
    QCoreApplication::sendEvent(view->plot()->canvas(), &help);
    QCOMPARE(QToolTip::text(), flagged[0].text);
    // The chart as the report draws it, at a size to read it by.
    QPixmap chart(1000, 500);
    chart.fill(Qt::white);
    QwtPlotRenderer().renderTo(view->plot(), chart);
    chart.save(screenshotPath(QStringLiteral("unit_history_chart")));
    w->findChild<QDockWidget*>(QStringLiteral("archiveDock"))->raise();
    QTest::qWait(50);
    browser->grab().save(screenshotPath(QStringLiteral("unit_history")));
    w->grab().save(screenshotPath(QStringLiteral("unit_history_window")));

    // At the report's size (a plot 85 mm wide at 96 dpi, 6.5 pt), the date
    // labels do not overlap: adjacent major ticks lie further apart than the
    // widest label. Before the plot limited their number there were 7 on
    // this axis, nearer than the 52 px of a label.
    report::UnitHistoryPlot small(h, biasY);
    QFont f = small.axisFont(QwtPlot::xBottom);
    f.setPointSizeF(6.5);
    small.setAxisFont(QwtPlot::xBottom, f);
    small.resize(321, 227);
    small.show();
    QVERIFY(QTest::qWaitForWindowExposed(&small));
    small.replot();
    const QwtScaleMap map = small.canvasMap(QwtPlot::xBottom);
    const QList<double> ticks = small.axisScaleDiv(QwtPlot::xBottom).ticks(QwtScaleDiv::MajorTick);
    const double label = QFontMetrics(f).horizontalAdvance(QStringLiteral("2026-01-01"));
    QVERIFY(ticks.size() >= 2);
    for (int i = 1; i < ticks.size(); ++i)
      QVERIFY2(map.transform(ticks[i]) - map.transform(ticks[i - 1]) > label,
               qPrintable(QStringLiteral("%1 ticks, a label %2 px").arg(ticks.size()).arg(label)));
    small.hide();

    // A location that cannot be opened is refused; the lab's archive stays open.
    browser->archiveLocation()->setText(QStringLiteral("mysql://lab/rinscal"));
    QTest::keyClick(browser->archiveLocation(), Qt::Key_Return);
    QCOMPARE(dialogs->messages().size(), 1);
    QVERIFY(dialogs->messages()[0].text.contains(QStringLiteral("unknown archive scheme \"mysql:\"")));
    QVERIFY(wb->archive()->isOpen());
    QCOMPARE(wb->archive()->path(), lab);
    QCOMPARE(browser->archiveLocation()->text(), lab);
    QCOMPARE(QSettings().value(QStringLiteral("archive/path")).toString(), lab);
  }
};

QTEST_MAIN(TestUnitHistory)
#include "test_unit_history.moc"
