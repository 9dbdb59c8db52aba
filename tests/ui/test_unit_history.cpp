// The archive browser's unit history over 24 sessions written by
// tests/db's archive writer (estimates drawn around a truth with their sigma,
// one 40 sigma off in accel.bias.y, two rejected), on the lab's server of
// CTest's pg_server fixture (RINSCAL_TEST_PG), opened from the window's
// archive field; and a refused location that keeps the archive open.
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>

#include <QComboBox>
#include <QDockWidget>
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
#include <QUrl>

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

// Points of the plot's curve called title (the sessions of one kind).
int points(const report::UnitHistoryPlot* plot, const QString& title) {
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve))
    if (item->title().text() == title) return static_cast<int>(static_cast<QwtPlotCurve*>(item)->dataSize());
  return 0;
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
    w->findChild<QDockWidget*>(QStringLiteral("archiveDock"))->raise();
    QTest::qWait(50);
    browser->grab().save(screenshotPath(QStringLiteral("unit_history")));
    w->grab().save(screenshotPath(QStringLiteral("unit_history_window")));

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
