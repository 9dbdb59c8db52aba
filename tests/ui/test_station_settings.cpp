// Session > Station settings...: the station dialog filled in by its form
// (a bad record names its field and keeps OK disabled), saved in the
// settings, and the next run from the window archives the stand and judges
// its certificate: an overdue one is flagged in the Results verdict, and the
// reopened session from the archive says the same. Screenshots of the dialog
// (station_settings_offscreen.png) and the flagged verdict, and the report
// of the run as PDF beside them (its last page is the traceability chain).

#include <QAction>
#include <QDate>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "gui_test_support.h"
#include "rinscal/db/archive.h"
#include "rinscal/report/calibration_report.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_run.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/station_dialog.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::screenshotPath;

class TestStationSettings : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QueuedDialogProvider* dialogs_ = nullptr;

  template <class W>
  static W* field(QDialog* d, const char* name) {
    W* w = d->findChild<W*>(QString::fromLatin1(name));
    if (!w) qFatal("no %s", name);
    return w;
  }
  static QPushButton* ok(QDialog* d) {
    return d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
  }

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QCoreApplication::setOrganizationName(QStringLiteral("RINScalTest"));
    QCoreApplication::setApplicationName(QStringLiteral("test_station_settings"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
  }
  void init() { QSettings().clear(); }

  void theDialogEditsAndSavesTheStation() {
    auto w = test::makeTestWindow(QDir(dir_.path()).filePath(QStringLiteral("dialog.sqlite")), &dialogs_);
    QVERIFY(!savedStation());
    auto* action = w->findChild<QAction*>(QStringLiteral("actionStationSettings"));
    QVERIFY(action);
    StationDialog* d = w->editStation();
    QVERIFY(d->isVisible());
    auto* stand = field<QGroupBox>(d, "stationStand");
    QVERIFY(!stand->isChecked());  // nothing saved yet
    QVERIFY(ok(d)->isEnabled());   // no record is a valid choice
    stand->setChecked(true);
    QVERIFY(!ok(d)->isEnabled());
    QCOMPARE(d->problem(), QStringLiteral("gimbal.make: expected a text"));
    QTest::keyClicks(field<QLineEdit>(d, "stationMake"), QStringLiteral("Acutronic"));
    QTest::keyClicks(field<QLineEdit>(d, "stationModel"), QStringLiteral("AC2247"));
    QTest::keyClicks(field<QLineEdit>(d, "stationSerial"), QStringLiteral("T-0815"));
    QCOMPARE(d->problem(), QStringLiteral("encoder_resolution_arcsec: expected a number > 0 (arcsec)"));
    field<QDoubleSpinBox>(d, "stationResolution")->setValue(0.36);
    QTest::keyClicks(field<QLineEdit>(d, "stationCertificate"), QStringLiteral("DKD-K-12345"));
    field<QDateEdit>(d, "stationIssued")->setDate(QDate(2025, 1, 15));
    field<QDateEdit>(d, "stationDue")->setDate(QDate(2024, 1, 14));
    QCOMPARE(d->problem(), QStringLiteral("certificate.due: 2024-01-14 is before its issue date 2025-01-15"));
    QVERIFY(!ok(d)->isEnabled());
    field<QDateEdit>(d, "stationDue")->setDate(QDate(2026, 1, 14));
    QVERIFY(d->problem().isEmpty());
    QVERIFY(ok(d)->isEnabled());
    const QString status = field<QLabel>(d, "stationStatus")->text();
    QCOMPARE(status, QStringLiteral("Certificate DKD-K-12345: overdue on %1 (due 2026-01-14)")
                         .arg(QDate::currentDate().toString(Qt::ISODate)));
    d->adjustSize();
    QVERIFY(d->grab().save(screenshotPath(QStringLiteral("station_settings"))));
    QTest::mouseClick(ok(d), Qt::LeftButton);
    const std::optional<StationRecord> saved = savedStation();
    QVERIFY(saved);
    QCOMPARE(QString::fromStdString(saved->gimbal.make), QStringLiteral("Acutronic"));
    QCOMPARE(QString::fromStdString(saved->gimbal.serial), QStringLiteral("T-0815"));
    QCOMPARE(saved->encoder_resolution_arcsec, 0.36);
    QCOMPARE(QString::fromStdString(saved->certificate.number), QStringLiteral("DKD-K-12345"));
    QCOMPARE(QString::fromStdString(saved->certificate.issued), QStringLiteral("2025-01-15"));
    QCOMPARE(QString::fromStdString(saved->certificate.due), QStringLiteral("2026-01-14"));

    // Opened again, it shows the saved record; unchecked and OK, none is recorded.
    StationDialog* again = w->editStation();
    QCOMPARE(field<QLineEdit>(again, "stationModel")->text(), QStringLiteral("AC2247"));
    QCOMPARE(field<QDateEdit>(again, "stationDue")->date(), QDate(2026, 1, 14));
    field<QGroupBox>(again, "stationStand")->setChecked(false);
    QTest::mouseClick(ok(again), Qt::LeftButton);
    QVERIFY(!savedStation());
  }

  // A run from the window on a stand whose certificate is overdue: flagged
  // and not rejected on it (the default limits do not reject on a
  // certificate; they reject this 10-minute session on its sigma), archived
  // with the session.
  void aRunArchivesTheStandAndFlagsAnOverdueCertificate() {
    StationRecord stand;
    stand.gimbal = {"Acutronic", "AC2247", "T-0815"};
    stand.encoder_resolution_arcsec = 0.36;
    stand.certificate = {"DKD-K-12345", "2024-01-15", "2025-01-14"};
    saveStation(stand);
    const QString db = QDir(dir_.path()).filePath(QStringLiteral("run.sqlite"));
    auto w = test::makeTestWindow(db, &dialogs_);
    w->pathModel()->resetPath(path_from_json(test::kShortPath));
    CalibrationWorkbench* wb = w->calibration();
    CalibrationPanel* panel = wb->panel();
    panel->findChild<QDoubleSpinBox*>(QStringLiteral("rate"))->setValue(100.0);
    panel->findChild<QSpinBox*>(QStringLiteral("seed"))->setValue(7);
    panel->setUnitSerial(QStringLiteral("RINS-0042"));
    panel->setOperatorName(QStringLiteral("tester"));
    QSignalSpy done(wb->controller(), &CalibrationController::finished);
    QVERIFY(wb->run());
    QVERIFY(done.count() > 0 || done.wait(90000));
    const auto o = done.first().first().value<CalibrationOutcome>();
    QVERIFY(o.result->ok);
    const CertificateVerdict& c = o.acceptance.certificate;
    QVERIFY(c.judged);
    QCOMPARE(int(c.state), int(CertificateState::Overdue));
    QVERIFY(!c.rejects);
    QCOMPARE(QString::fromStdString(c.session_date), o.startedUtc.date().toString(Qt::ISODate));
    const QString verdict = wb->results()->verdictLabel()->text();
    QVERIFY2(verdict.contains(QStringLiteral("Stand certificate DKD-K-12345 OVERDUE on %1 (due 2025-01-14): "
                                             "flagged, not rejected by these limits")
                                  .arg(QString::fromStdString(c.session_date))),
             qPrintable(verdict));
    QVERIFY(
        wb->results()->model()->toText().contains(QStringLiteral("Stand certificate DKD-K-12345 OVERDUE")));
    QVERIFY(wb->results()->grab().save(screenshotPath(QStringLiteral("station_verdict_flagged"))));

    // The archive keeps the stand and the hashes; the reopened session is judged the same.
    db::Archive* archive = wb->archive();
    const std::optional<db::SessionRecord> s = archive->session(*o.sessionId);
    QVERIFY(s);
    QVERIFY(station_from_json(s->stationJson.toStdString()) == stand);
    QVERIFY(!s->softwareBuild.isEmpty());
    QCOMPARE(s->limitsSha256, o.limitsSha256);
    QCOMPARE(s->settingsSha256, o.settingsSha256);
    QCOMPARE(s->limitsSha256.size(), 64);
    QString error;
    const std::optional<CalibrationOutcome> reopened = outcomeFromArchive(*archive, *o.sessionId, &error);
    QVERIFY2(reopened, qPrintable(error));
    QVERIFY(reopened->stand && *reopened->stand == stand);
    QCOMPARE(int(reopened->acceptance.certificate.state), int(CertificateState::Overdue));
    QCOMPARE(reopened->station, s->station);

    // The report's traceability page.
    const QString pdf = QDir(qEnvironmentVariable("RINSCAL_SCREENSHOT_DIR", QDir::tempPath()))
                            .filePath(QStringLiteral("station_report.pdf"));
    QCOMPARE(report::writeCalibrationPdf(reportData(*reopened), pdf), QString());
  }
};

int main(int argc, char** argv) {
  rinscal::ui::prepareApplication();  // the window's icons and fonts, as the program has them
  QApplication app(argc, argv);
  TestStationSettings t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_station_settings.moc"
