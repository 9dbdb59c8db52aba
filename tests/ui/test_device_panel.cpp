// The device dock: its texts (pure functions), and a live session from the
// main window against rins-emulator on 127.0.0.1, the gimbal view following
// the encoder angles. The emulator is killed when the test ends.

#include <QAction>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "rinscal/io/native_log.h"
#include "rinscal/ui/device/device_panel.h"
#include "rinscal/ui/gimbal/gimbal_view.h"
#include "rinscal/ui/path/path_table_model.h"
#include "rinscal/ui/window/dialog_provider.h"
#include "rinscal/ui/window/main_window.h"

using namespace rinscal;
using namespace rinscal::ui;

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
    QCOMPARE(sessionText(p),
             QStringLiteral("recording: t = 100.0 / 1800 s, 20000 samples, step 1 of 18, 0 gap(s), 0 "
                            "sample(s) missing"));
  }

  void liveSessionFromTheMainWindow() {
    QTemporaryDir dir;
    QProcess emu;
    emu.start(
        QStringLiteral(RINS_EMULATOR),
        {QStringLiteral("--speed"), QStringLiteral("100"), QStringLiteral("--rate"), QStringLiteral("100"),
         QStringLiteral("--once"), QStringLiteral("--idle-exit"), QStringLiteral("20")});
    struct Killer {
      QProcess& p;
      ~Killer() {
        p.kill();
        p.waitForFinished(5000);
      }
    } killer{emu};
    QString port;
    QElapsedTimer t;
    t.start();
    while (port.isEmpty() && t.elapsed() < 10000 && emu.waitForReadyRead(500))
      while (emu.canReadLine()) {
        const auto m = QRegularExpression(QStringLiteral("tcp://127\\.0\\.0\\.1:(\\d+)"))
                           .match(QString::fromLocal8Bit(emu.readLine()));
        if (m.hasMatch()) port = m.captured(1);
      }
    QVERIFY(!port.isEmpty());

    MainWindow w(nullptr, std::make_unique<QueuedDialogProvider>());
    RotationPath path;
    path.name = "panel";
    path.end_s = 120.0;
    path.steps = {{30.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}, {60.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
    w.pathModel()->resetPath(path);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* connectAction = w.findChild<QAction*>(QStringLiteral("actionConnectDevice"));
    QVERIFY(connectAction && connectAction->isEnabled());
    connectAction->trigger();
    DevicePanel* panel = w.devicePanel();
    QVERIFY(panel);
    QSignalSpy angles(panel, &DevicePanel::gimbalAngles);
    QSignalSpy finished(panel, &DevicePanel::sessionFinished);
    panel->endpointEdit()->setText(QStringLiteral("tcp://127.0.0.1:%1").arg(port));
    panel->logFileEdit()->setText(dir.filePath(QStringLiteral("panel.rlog")));
    QVERIFY(!panel->startButton()->isEnabled());
    QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
    QVERIFY(panel->session());
    QTRY_VERIFY_WITH_TIMEOUT(panel->startButton()->isEnabled(), 10000);
    QVERIFY(panel->identityLabel()->text().startsWith(QStringLiteral("SIM-0001")));
    QTest::mouseClick(panel->startButton(), Qt::LeftButton);
    QVERIFY(panel->stopButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
    QVERIFY(panel->session()->state() == device::DeviceSessionProgress::State::Complete);
    QVERIFY(panel->sessionLabel()->text().startsWith(
        QStringLiteral("complete: t = 120.0 / 120 s, 12000 samples")));
    QVERIFY(panel->linkLabel()->text().contains(QStringLiteral("0 CRC errors")));
    QVERIFY(panel->connectButton()->isEnabled());
    // The gimbal view followed the encoders to the end attitude (outer 90, inner 90).
    QVERIFY(angles.count() > 10);
    const QList<QVariant> last = angles.last();
    QVERIFY(std::abs(last.at(1).toDouble() - 90.0) < 1e-6);
    QVERIFY(std::abs(last.at(2).toDouble() - 90.0) < 1e-6);
    QCOMPARE(w.gimbalPanel()->view()->letters(), attitude_letters(dcm_b_I_deg(90.0, 90.0)));
    QCOMPARE(read_native_log(dir.filePath(QStringLiteral("panel.rlog")).toStdString()).samples.size(),
             std::size_t{12000});
  }
};

QTEST_MAIN(TestDevicePanel)
#include "test_device_panel.moc"
