// The device dock: its texts (pure functions), and a live session from the
// main window against rins-emulator on 127.0.0.1, the gimbal view following
// the encoder angles, judged against limits chosen in the dock and
// archived in the calibration docks' archive; the same session run and
// cancelled from the calibration panel's "connected device" source, its
// result in Results. The emulator is killed when the test ends.

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "gui_test_support.h"
#include "rinscal/db/archive.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/ui/calibration/calibration_panel.h"
#include "rinscal/ui/calibration/calibration_workbench.h"
#include "rinscal/ui/calibration/convergence_view.h"
#include "rinscal/ui/calibration/limits_chooser.h"
#include "rinscal/ui/calibration/results_view.h"
#include "rinscal/ui/device/device_panel.h"
#include "rinscal/ui/gimbal/gimbal_view.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;
using rinscal::test::screenshotPath;

namespace {

// rins-emulator on 127.0.0.1 for one connection, 100 times real time at 100 Hz; killed when it goes.
class Emulator {
 public:
  Emulator() {
    process_.start(
        QStringLiteral(RINS_EMULATOR),
        {QStringLiteral("--speed"), QStringLiteral("100"), QStringLiteral("--rate"), QStringLiteral("100"),
         QStringLiteral("--once"), QStringLiteral("--idle-exit"), QStringLiteral("20")});
    QElapsedTimer t;
    t.start();
    while (port_.isEmpty() && t.elapsed() < 10000 && process_.waitForReadyRead(500))
      while (process_.canReadLine()) {
        const auto m = QRegularExpression(QStringLiteral("tcp://127\\.0\\.0\\.1:(\\d+)"))
                           .match(QString::fromLocal8Bit(process_.readLine()));
        if (m.hasMatch()) port_ = m.captured(1);
      }
  }
  ~Emulator() {
    process_.kill();
    process_.waitForFinished(5000);
  }
  // Empty when it did not come up.
  QString endpoint() const {
    return port_.isEmpty() ? QString() : QStringLiteral("tcp://127.0.0.1:%1").arg(port_);
  }

 private:
  QProcess process_;
  QString port_;
};

// Two rotations in 120 s: about a second of the emulator's time.
RotationPath shortPath() {
  RotationPath path;
  path.name = "panel";
  path.end_s = 120.0;
  path.steps = {{30.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}, {60.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
  return path;
}

}  // namespace

class TestDevicePanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void init() { QSettings().clear(); }

  void textsSayWhatTheSessionDoes() {
    device::LinkStats l;
    l.connected = true;
    l.framesPerSecond = 1000.4;
    l.frames = 12345;
    l.crcErrors = 3;
    l.sequenceGaps = 2;
    l.missingFrames = 7;
    l.connects = 2;
    l.lastError = QStringLiteral("connection closed by the unit");
    QCOMPARE(linkStatsText(l),
             QStringLiteral("up, 1000 frames/s, 12345 frames, 3 CRC errors, 2 sequence gaps (7 "
                            "frames missing), 1 reconnections; last error: connection closed by "
                            "the unit"));
    device::DeviceSessionProgress p;
    QCOMPARE(behindText(p), QStringLiteral("filter: idle"));
    p.calibrating = true;
    p.calibration.phase = Phase::Forward;
    p.calibration.behind_s = 12.34;
    QCOMPARE(behindText(p), QStringLiteral("filter: 12.3 s behind real time"));
    p.state = device::DeviceSessionProgress::State::Recording;
    p.dataTimeS = 100.0;
    p.endS = 1800.0;
    p.samples = 20000;
    p.stepsSent = 1;
    p.steps = 18;
    AcceptanceResult a;
    QCOMPARE(verdictText(a, QStringLiteral("Line B"), true, true, QStringLiteral("RINS-0042")),
             QStringLiteral("ACCEPTED against Line B; now the active parameter set of RINS-0042"));
    QCOMPARE(verdictText(a, QStringLiteral("Line B"), false, false, QStringLiteral("RINS-0042")),
             QStringLiteral("ACCEPTED against Line B; not archived, no active set changed"));
    a.passed = false;
    a.parameters[0].passed = false;
    a.consistency_problems = {"gyro x: optimistic"};
    QCOMPARE(verdictText(a, QStringLiteral("Line B"), true, false, QStringLiteral("RINS-0042")),
             QStringLiteral("REJECTED against Line B (1 of 30 parameters outside the limits, the sigma not "
                            "consistent with the data); the active parameter set of RINS-0042 is unchanged"));
    QCOMPARE(sessionText(p),
             QStringLiteral("recording: t = 100.0 / 1800 s, 20000 samples, step 1 of 18, 0 gap(s), 0 "
                            "sample(s) missing"));
  }

  void liveSessionFromTheMainWindow() {
    QTemporaryDir dir;
    const Emulator emu;
    QVERIFY(!emu.endpoint().isEmpty());

    // Strict limits: a 120 s session cannot reach a gyro bias 1-sigma of 1e-9 deg/h.
    const QByteArray strictText =
        "{\"format\": \"rinscal-limits/1\", \"name\": \"Strict device limits\",\n"
        "  \"groups\": {\"gyro_bias\": {\"max_sigma\": 1e-9}}}\n";
    const QString strict = dir.filePath(QStringLiteral("strict.json"));
    {
      QFile f(strict);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(strictText);
    }
    const QString archivePath = dir.filePath(QStringLiteral("device.sqlite"));
    qputenv("RINSCAL_ARCHIVE", QFile::encodeName(archivePath));
    auto dialogs = std::make_unique<QueuedDialogProvider>();
    QueuedDialogProvider* answers = dialogs.get();
    MainWindow w(nullptr, std::move(dialogs));
    w.pathModel()->resetPath(shortPath());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* connectAction = w.findChild<QAction*>(QStringLiteral("actionConnectDevice"));
    QVERIFY(connectAction && connectAction->isEnabled());
    connectAction->trigger();
    DevicePanel* panel = w.devicePanel();
    QVERIFY(panel);
    QSignalSpy angles(panel, &DevicePanel::gimbalAngles);
    QSignalSpy finished(panel, &DevicePanel::sessionFinished);
    panel->endpointEdit()->setText(emu.endpoint());
    QVERIFY(panel->logFileEdit()->text().isEmpty());  // the archive's recordings folder
    QVERIFY(!panel->startButton()->isEnabled());
    QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
    QVERIFY(panel->session());
    QTRY_VERIFY_WITH_TIMEOUT(panel->startButton()->isEnabled(), 10000);
    QVERIFY(panel->identityLabel()->text().startsWith(QStringLiteral("SIM-0001")));
    // Chosen after connecting: the session takes the limits when it starts.
    answers->queueFileName(strict);
    QComboBox* limits = panel->limitsChooser()->combo();
    limits->setFocus();
    QTest::keyClick(limits, Qt::Key_End);  // "Choose file..."
    QCOMPARE(panel->limitsChooser()->limits().name, QStringLiteral("Strict device limits"));
    QTest::mouseClick(panel->startButton(), Qt::LeftButton);
    QVERIFY(!panel->limitsChooser()->isEnabled());
    QCOMPARE(panel->session()->settings().limitsJson, QString::fromUtf8(strictText));
    QCOMPARE(panel->session()->settings().limitsName, QStringLiteral("Strict device limits"));
    QVERIFY(panel->stopButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
    QVERIFY(panel->session()->state() == device::DeviceSessionProgress::State::Complete);
    // No file named: the recording is in the archive's recordings folder, named after the unit.
    const QString recording = panel->session()->settings().logFile;
    QVERIFY2(QFileInfo(recording).absolutePath() == dir.filePath(QStringLiteral("recordings")) &&
                 QFileInfo(recording).fileName().startsWith(QStringLiteral("SIM-0001-")) &&
                 QFileInfo(recording).size() > 0,
             qPrintable(recording));
    QCOMPARE(panel->findChild<QLineEdit*>(QStringLiteral("deviceLogFile"))->text(), recording);
    QVERIFY(panel->sessionLabel()->text().startsWith(
        QStringLiteral("complete: t = 120.0 / 120 s, 12000 samples")));
    QVERIFY(panel->linkLabel()->text().contains(QStringLiteral("0 CRC errors")));
    QVERIFY(panel->connectButton()->isEnabled());
    // The gyro biases fail; whether so short a session's sigma also fits its data is not at issue here.
    const QString verdict = panel->verdictLabel()->text();
    QVERIFY2(verdict.startsWith(QStringLiteral(
                 "REJECTED against Strict device limits (3 of 30 parameters outside the limits")),
             qPrintable(verdict));
    QVERIFY2(verdict.endsWith(QStringLiteral("; the active parameter set of SIM-0001 is unchanged")),
             qPrintable(verdict));
    {
      db::Archive archive;
      QCOMPARE(archive.open(archivePath), QString());
      const QList<db::AcceptanceRecord> stored =
          archive.acceptanceResults(*panel->session()->archiveSessionId());
      QCOMPARE(stored.size(), 1);
      QCOMPARE(stored[0].limitsJson, QString::fromUtf8(strictText));
      QVERIFY(!stored[0].passed);
      QVERIFY(!archive.activeParameterSet(QStringLiteral("SIM-0001")));
    }
    w.findChild<QDockWidget*>(QStringLiteral("deviceDock"))->raise();
    QApplication::processEvents();
    panel->grab().save(screenshotPath(QStringLiteral("device_panel")));
    // The gimbal view followed the encoders to the end attitude (outer 90, inner 90).
    QVERIFY(angles.count() > 10);
    const QList<QVariant> last = angles.last();
    QVERIFY(std::abs(last.at(1).toDouble() - 90.0) < 1e-6);
    QVERIFY(std::abs(last.at(2).toDouble() - 90.0) < 1e-6);
    QCOMPARE(w.gimbalPanel()->view()->letters(), attitude_letters(dcm_b_I_deg(90.0, 90.0)));
    QCOMPARE(read_native_log(recording.toStdString()).samples.size(), std::size_t{12000});
  }

  void calibrationPanelRunsTheConnectedDevice() {
    QTemporaryDir dir;
    qputenv("RINSCAL_ARCHIVE", QFile::encodeName(dir.filePath(QStringLiteral("device.sqlite"))));
    MainWindow w(nullptr, std::make_unique<QueuedDialogProvider>());
    w.pathModel()->resetPath(shortPath());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    CalibrationWorkbench* wb = w.calibration();
    CalibrationPanel* cal = wb->panel();
    DevicePanel* device = w.devicePanel();
    auto* source = cal->findChild<QRadioButton*>(QStringLiteral("sourceDevice"));
    auto* description = cal->findChild<QLabel*>(QStringLiteral("deviceDescription"));
    auto* note = cal->findChild<QLabel*>(QStringLiteral("deviceNote"));
    auto* scheme = cal->findChild<QComboBox*>(QStringLiteral("scheme"));
    QVERIFY(source && description && note && scheme);
    wb->docks()[0]->raise();  // the calibration panel in front of the path editor
    // No unit yet: not offered, and it says what it needs.
    QVERIFY(!source->isEnabled());
    QCOMPARE(description->text(),
             QStringLiteral("connect to a unit in the Device dock first (Device \u203a Connect to RINS...)"));

    const Emulator emu;
    QVERIFY(!emu.endpoint().isEmpty());
    device->endpointEdit()->setText(emu.endpoint());
    device->connectDevice();
    QTRY_VERIFY_WITH_TIMEOUT(source->isEnabled(), 10000);
    QCOMPARE(description->text(), device->identityLabel()->text());
    QVERIFY2(description->text().startsWith(QStringLiteral("SIM-0001 (")), qPrintable(description->text()));
    QTest::mouseClick(source, Qt::LeftButton);
    QCOMPARE(int(cal->source()), int(db::SessionSource::Device));
    // The settings a device session does not take give way to the note on what it does.
    QVERIFY(note->isVisible());
    QVERIFY(!scheme->isVisible());
    QVERIFY(cal->runButton()->isEnabled());

    QSignalSpy finished(device, &DevicePanel::sessionFinished);
    QSignalSpy progress(cal->progressBar(), &QProgressBar::valueChanged);
    QTest::mouseClick(cal->runButton(), Qt::LeftButton);
    QCOMPARE(int(device->session()->state()), int(device::DeviceSessionProgress::State::Recording));
    QVERIFY(!cal->runButton()->isEnabled());
    QVERIFY(cal->cancelButton()->isEnabled());
    QVERIFY(!source->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
    QCOMPARE(int(device->session()->state()), int(device::DeviceSessionProgress::State::Complete));

    // The panel followed the session and says how it ended; Results show it as the archive has it.
    QVERIFY(progress.count() > 2);
    QCOMPARE(cal->progressBar()->value(), cal->progressBar()->maximum());
    const qint64 id = *device->session()->archiveSessionId();
    const QString verdict =
        device->session()->acceptance().passed ? QStringLiteral("accepted") : QStringLiteral("rejected");
    QCOMPARE(cal->progressBar()->format(),
             QStringLiteral("Complete \u00b7 %1 \u00b7 session %2").arg(verdict).arg(id));
    const auto& shown = wb->results()->model()->outcome();
    QVERIFY(shown);
    QCOMPARE(*shown->sessionId, id);
    QCOMPARE(int(shown->source), int(db::SessionSource::Device));
    QCOMPARE(shown->unitSerial, QStringLiteral("SIM-0001"));
    QCOMPARE(shown->acceptance.passed, device->session()->acceptance().passed);
    QCOMPARE(wb->convergence()->history().size(), device->session()->result().history.size());
    QVERIFY(w.findChild<QAction*>(QStringLiteral("actionExportReport"))->isEnabled());
    // A session is over with its connection: the next needs the unit connected again.
    QVERIFY(!source->isEnabled());
    QCOMPARE(int(cal->source()), int(db::SessionSource::Simulation));
    QVERIFY(cal->runButton()->isEnabled());

    // Cancel stops the session; it is archived as aborted, with why.
    const Emulator second;
    QVERIFY(!second.endpoint().isEmpty());
    device->endpointEdit()->setText(second.endpoint());
    device->connectDevice();
    QTRY_VERIFY_WITH_TIMEOUT(source->isEnabled(), 10000);
    cal->setSource(db::SessionSource::Device);
    QVERIFY(wb->run());
    QTRY_VERIFY_WITH_TIMEOUT(device->session()->progress().samples > 0, 10000);
    QTest::mouseClick(cal->cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 10000);
    QCOMPARE(int(device->session()->state()), int(device::DeviceSessionProgress::State::Aborted));
    QCOMPARE(cal->progressBar()->format(),
             QStringLiteral("Aborted: stopped by the operator \u00b7 session %1")
                 .arg(*device->session()->archiveSessionId()));
    QVERIFY(cal->runButton()->isEnabled());
    QVERIFY(!cal->cancelButton()->isEnabled());
    QCOMPARE(*wb->results()->model()->outcome()->sessionId, id);  // the complete one stays
  }
};

QTEST_MAIN(TestDevicePanel)
#include "test_device_panel.moc"
