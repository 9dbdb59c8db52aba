// The archive browser over a station file of 450 sessions, offscreen: it
// shows the first page of the list, reads the next when the table scrolls to
// its end, and so on to the last session, each once and newest first; the
// unit filter starts again from its first page; the unit history is read
// when its tab is shown, not when the archive opens. The Fleet tab over a lot
// of nine units, one with a planted gyro bias, names that unit and plots it
// apart.
#include <qwt_plot_curve.h>

#include <QComboBox>
#include <QLabel>
#include <QSet>
#include <QSortFilterProxyModel>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <random>

#include "gui_test_support.h"

#include "rinscal/report/fleet_plot.h"
#include "rinscal/ui/archive/archive_browser.h"
#include "rinscal/ui/archive/fleet_view.h"
#include "rinscal/ui/archive/unit_history_view.h"
#include "rinscal/ui/window/dialog_provider.h"

using namespace rinscal;
using namespace rinscal::ui;

class TestArchiveBrowser : public QObject {
  Q_OBJECT

  static constexpr int kSessions = 450;  // two full pages and a part
  QTemporaryDir dir_;
  db::Archive archive_;
  QueuedDialogProvider dialogs_;

  // The model's session ids, in its rows' order.
  static QList<qint64> ids(const SessionListModel& m) {
    QList<qint64> out;
    for (int r = 0; r < m.rowCount(); ++r) out << m.sessionId(r);
    return out;
  }
  // Scrolls the table to its last row and lets the view ask for more.
  static void scrollToEnd(ArchiveBrowser& b) {
    b.table()->scrollToBottom();
    QCoreApplication::processEvents();
  }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCOMPARE(archive_.open(dir_.filePath(QStringLiteral("station.sqlite"))), QString());
    // Session i starts i minutes after the first; every third is RINS-B's,
    // every seventh has been accepted.
    const QDateTime first(QDate(2026, 5, 1), QTime(8, 0), Qt::UTC);
    for (int i = 0; i < kSessions; ++i) {
      db::NewSession s;
      s.unitSerial = i % 3 == 0 ? QStringLiteral("RINS-B") : QStringLiteral("RINS-A");
      s.operatorName = QStringLiteral("op");
      s.startedUtc = first.addSecs(60 * i);
      const std::optional<qint64> id = archive_.createSession(s);
      QVERIFY(id);
      if (i % 7 == 0)
        QVERIFY(archive_.storeAcceptance(*id, QStringLiteral("{}"), true, QStringLiteral("{}")));
    }
  }

  void showsTheFirstPageThenMoreOnScroll() {
    ArchiveBrowser browser(&dialogs_);
    browser.resize(900, 600);
    browser.show();
    QVERIFY(QTest::qWaitForWindowExposed(&browser));
    browser.setArchive(&archive_);
    SessionListModel* model = browser.sessions();
    QCOMPARE(model->rowCount(), SessionListModel::kPageSize);
    QVERIFY(model->canFetchMore({}));
    // Newest first: the last session created is the top row read.
    QCOMPARE(model->sessionId(0), static_cast<qint64>(kSessions));
    QCOMPARE(model->index(0, SessionListModel::Verdict).data().toString(), QStringLiteral("\u2014"));
    const int accepted = model->rowOf(449);  // i = 448, a multiple of 7
    QVERIFY(accepted >= 0);
    QCOMPARE(model->index(accepted, SessionListModel::Verdict).data().toString(), QStringLiteral("accepted"));

    scrollToEnd(browser);
    QTRY_COMPARE(model->rowCount(), 2 * SessionListModel::kPageSize);
    scrollToEnd(browser);
    QTRY_COMPARE(model->rowCount(), kSessions);
    QVERIFY(!model->canFetchMore({}));
    scrollToEnd(browser);
    QCOMPARE(model->rowCount(), kSessions);

    // Every session once, newest first, as the archive lists them.
    QList<qint64> listed;
    for (const db::SessionRecord& r : archive_.listSessions()) listed << r.id;
    const QList<qint64> shown = ids(*model);
    QCOMPARE(shown, listed);
    QCOMPARE(QSet<qint64>(shown.begin(), shown.end()).size(), kSessions);
    QCOMPARE(browser.proxy()->rowCount(), kSessions);
  }

  void unitFilterStartsFromItsFirstPage() {
    ArchiveBrowser browser(&dialogs_);
    browser.resize(900, 600);
    browser.show();
    QVERIFY(QTest::qWaitForWindowExposed(&browser));
    browser.setArchive(&archive_);
    scrollToEnd(browser);
    QComboBox* unit = browser.unitFilter();
    unit->setCurrentIndex(unit->findData(QStringLiteral("RINS-B")));
    browser.refresh();
    SessionListModel* model = browser.sessions();
    QCOMPARE(model->rowCount(), 150);  // RINS-B has every third session: one page holds them all
    QVERIFY(!model->canFetchMore({}));
    for (int r = 0; r < model->rowCount(); ++r)
      QCOMPARE(model->index(r, SessionListModel::Unit).data().toString(), QStringLiteral("RINS-B"));
  }

  void unitHistoryIsReadWhenItsTabIsShown() {
    ArchiveBrowser browser(&dialogs_);
    browser.resize(900, 600);
    browser.show();
    QVERIFY(QTest::qWaitForWindowExposed(&browser));
    browser.setArchive(&archive_);
    QVERIFY(!browser.unitHistory()->history());
    auto* tabs = browser.findChild<QTabWidget*>(QStringLiteral("archiveTabs"));
    tabs->setCurrentWidget(browser.unitHistory());
    QVERIFY(browser.unitHistory()->history());
    QCOMPARE(browser.unitHistory()->unitCombo()->currentText(), QStringLiteral("RINS-A"));
  }

  // LOT-1..LOT-9 of model RINS-A, each an accepted session whose every
  // parameter is N(0, sigma), sigma 1 user unit; LOT-7's gyro x bias 10 sigma
  // off; LOT-10 of model RINS-B.
  void fleetNamesThePlantedOutlier() {
    db::Archive lot;
    QCOMPARE(lot.open(dir_.filePath(QStringLiteral("lot.sqlite"))), QString());
    std::mt19937_64 rng(33);
    std::normal_distribution<double> noise;
    const int gx = 6;  // gyro.bias.x in state order
    QCOMPARE(QString::fromLatin1(calib_param_names()[gx]), QStringLiteral("gyro.bias.x"));
    for (int u = 1; u <= 10; ++u) {
      const QString serial = QStringLiteral("LOT-%1").arg(u);
      QVERIFY(lot.ensureUnit(serial, u == 10 ? QStringLiteral("RINS-B") : QStringLiteral("RINS-A")));
      db::NewSession s;
      s.unitSerial = serial;
      const std::optional<qint64> id = lot.createSession(s);
      QVERIFY(id);
      CalibVector value, sigma;
      for (int p = 0; p < kNumCalibParams; ++p) {
        sigma[p] = calib_param_units()[p].si_per_unit;
        value[p] = noise(rng) * sigma[p];
      }
      if (u == 7) value[gx] += 10.0 * sigma[gx];
      QVERIFY(lot.addParameterSet(*id, db::ParameterKind::Estimate,
                                  {ImuErrors::from_vector(value), ImuErrors::from_vector(sigma)}, true));
      QVERIFY(lot.storeAcceptance(*id, QStringLiteral("{}"), true, QStringLiteral("{}")));
      QVERIFY(lot.finishSession(*id, db::SessionState::Complete));
    }
    ArchiveBrowser browser(&dialogs_);
    browser.resize(900, 1000);
    browser.show();
    QVERIFY(QTest::qWaitForWindowExposed(&browser));
    browser.setArchive(&lot);
    FleetView* fleet = browser.fleet();
    QVERIFY(!fleet->fleet());  // read when its tab is shown
    auto* tabs = browser.findChild<QTabWidget*>(QStringLiteral("archiveTabs"));
    tabs->setCurrentWidget(fleet);
    QVERIFY(fleet->fleet());
    QCOMPARE(fleet->fleet()->units.size(), 10);
    const QString row = fleet->table()->item(gx, FleetView::StandOut)->text();
    QVERIFY2(row.startsWith(QStringLiteral("LOT-7 (+")), qPrintable(row));
    QVERIFY2(fleet->summary()->text().contains(QStringLiteral("1 unit(s) stand out: LOT-7 (gyro.bias.x)")),
             qPrintable(fleet->summary()->text()));
    for (int p = 0; p < kNumCalibParams; ++p)
      if (p != gx) QCOMPARE(fleet->table()->item(p, FleetView::StandOut)->text(), QString());
    QCOMPARE(fleet->parameter(), gx);  // the first row where a unit stands out is plotted
    QVERIFY(fleet->plot());
    // The plot: LOT-7 apart (red), the other nine within the band.
    const auto points = [&](const QString& title) {
      for (QwtPlotItem* item : fleet->plot()->itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == title)
          return static_cast<int>(static_cast<QwtPlotCurve*>(item)->dataSize());
      return 0;
    };
    QCOMPARE(points(QStringLiteral("stands out")), 1);
    QCOMPARE(points(QStringLiteral("unit \u00b1 1\u03c3")), 9);
    QTest::qWait(50);  // the plot laid out before the screenshot
    browser.grab().save(test::screenshotPath(QStringLiteral("archive_fleet")));

    QComboBox* model = fleet->modelCombo();
    QCOMPARE(model->count(), 3);  // all, RINS-A, RINS-B
    model->setCurrentIndex(model->findData(QStringLiteral("RINS-B")));
    QVERIFY(fleet->showFleet());
    QCOMPARE(fleet->fleet()->units.size(), 1);
    QVERIFY2(fleet->summary()->text().contains(QStringLiteral("No unit stands out.")),
             qPrintable(fleet->summary()->text()));
  }
};

QTEST_MAIN(TestArchiveBrowser)
#include "test_archive_browser.moc"
