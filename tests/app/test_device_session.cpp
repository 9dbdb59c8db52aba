// End to end, headless: rins-emulator on 127.0.0.1 (a free port it picks and
// prints) or a pseudo-terminal, a DeviceSession recording and calibrating
// online, the recording compared with what the emulator sent, the result
// scored against the emulator's truth. Every emulator started here is killed
// when the test ends (also on failure), and exits by itself when no host has
// talked to it for 20 s.

#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <csignal>
#include <cstring>
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include "calibration_targets.h"
#include "rinscal/db/archive.h"
#include "rinscal/db/sha256.h"
#include "rinscal/device/device_session.h"
#include "rinscal/io/document/embedded.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/log/native_log.h"

using namespace rinscal;
using namespace rinscal::device;

namespace {

// check_targets() (tests/support/calibration_targets.h) at `factor` x the
// targets: the failures, empty when it passes.
QStringList check(const CalibrationResult& r, const ImuErrors& truth, double factor) {
  QStringList bad;
  for (const std::string& failure : test::check_targets(r, truth, factor).failures)
    bad << QString::fromStdString(failure);
  return bad;
}

// What these tests check is the link, the recording and the threads around
// the calibration, and its accuracy only at 3x the targets: one backtracking
// round (reverse, forward) does that (it beats the traditional single pass,
// which is within 3x, test_calibrator), in a third of the time of the default 3.
DeviceSessionSettings sessionSettings() {
  DeviceSessionSettings s;
  s.calibration.rounds = 1;
  return s;
}

// The emulator as a child process, killed when this goes out of scope.
class Emulator {
 public:
  explicit Emulator(const QStringList& args) {
    proc_.setProgram(QStringLiteral(RINS_EMULATOR));
    proc_.setArguments(args + QStringList{QStringLiteral("--idle-exit"), QStringLiteral("20")});
    proc_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    proc_.start();
  }
  ~Emulator() {
    if (proc_.state() != QProcess::NotRunning) {
      proc_.kill();
      proc_.waitForFinished(5000);
    }
  }
  // The first line of stdout matching `re` (capture group 1), within 10 s.
  QString waitFor(const QRegularExpression& re) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 10000) {
      while (proc_.canReadLine()) {
        const QString line = QString::fromLocal8Bit(proc_.readLine());
        output_ += line;
        const auto m = re.match(line);
        if (m.hasMatch()) return m.captured(1);
      }
      if (!proc_.waitForReadyRead(200) && proc_.state() == QProcess::NotRunning) break;
    }
    return {};
  }
  // Its TCP endpoint, from the port it printed; empty when it did not start.
  std::optional<LinkEndpoint> tcpEndpoint() {
    const QString port =
        waitFor(QRegularExpression(QStringLiteral("listening on tcp://127\\.0\\.0\\.1:(\\d+)")));
    if (port.isEmpty()) return std::nullopt;
    return parseEndpoint(QStringLiteral("tcp://127.0.0.1:%1").arg(port));
  }
  // Lets it finish (it exits with --once after the session), then its output.
  QString finish() {
    proc_.waitForFinished(10000);
    output_ += QString::fromLocal8Bit(proc_.readAll());
    return output_;
  }
  void kill() {
    proc_.kill();
    proc_.waitForFinished(5000);
  }
  // Ends it with SIGTERM (it closes its logs), then its output.
  QString stop() {
    proc_.terminate();
    proc_.waitForFinished(10000);
    output_ += QString::fromLocal8Bit(proc_.readAll());
    return output_;
  }

 private:
  QProcess proc_;
  QString output_;
};

struct Run {
  DeviceSessionProgress progress;
  CalibrationResult result;
  std::vector<LogGap> gaps;
  QStringList messages;
  double mostBehindS = 0.0;
  std::optional<qint64> archiveId;
  QString endReason;
};

// ThreadSanitizer slows the calibration 5-15x: the time bounds grow with it.
#ifdef __SANITIZE_THREAD__
constexpr int kSlowdown = 6;
#else
constexpr int kSlowdown = 1;
#endif

// Runs a session to its end (at most timeoutMs, times kSlowdown), optionally
// calling `during` once when the data reach t_during.
Run runSession(DeviceSessionSettings s, int timeoutMs, double t_during = -1.0,
               const std::function<void()>& during = {}) {
  s.autoStart = true;
  DeviceSession session(s);
  Run run;
  bool called = false;
  QObject::connect(&session, &DeviceSession::message, &session, [&](const QString& m) { run.messages << m; });
  QObject::connect(&session, &DeviceSession::progressChanged, &session, [&](const DeviceSessionProgress& p) {
    if (p.calibration.phase == Phase::Forward)
      run.mostBehindS = std::max(run.mostBehindS, p.calibration.behind_s);
    if (during && !called && t_during >= 0.0 && p.dataTimeS >= t_during) {
      called = true;
      during();
    }
  });
  QEventLoop loop;
  QObject::connect(&session, &DeviceSession::finished, &loop, &QEventLoop::quit);
  QTimer::singleShot(timeoutMs * kSlowdown, &loop,
                     [&] { session.abort(QStringLiteral("test time bound reached")); });
  session.connectDevice();
  loop.exec();
  run.progress = session.progress();
  run.result = session.result();
  run.gaps = session.gaps();
  run.archiveId = session.archiveSessionId();
  run.endReason = session.endReason();
  return run;
}

bool same(const ImuSample& a, const ImuSample& b) {
  return a.t_s == b.t_s && a.dtheta_rad == b.dtheta_rad && a.dv_m_s == b.dv_m_s &&
         a.outer_rad == b.outer_rad && a.inner_rad == b.inner_rad &&
         std::memcmp(&a.temperature_c, &b.temperature_c, sizeof(double)) == 0;
}

// How many of the first n samples of a and b differ in any field.
std::size_t differing(const std::vector<ImuSample>& a, const std::vector<ImuSample>& b, std::size_t n) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += !same(a[i], b[i]);
  return count;
}

// What a closed pseudo-terminal still held for the client is lost with it, as
// the bytes in a pulled adapter's FIFO: at most a tty flip buffer (64 KiB) and
// the line discipline's read buffer (4 KiB), in 94-byte sample frames.
constexpr std::size_t kPtyInFlight = (65536 + 4096) / 94;

// The samples recorded equal those the emulator sent intact, up to the end of
// the path, in order and none altered; at most `lost` of those sent may be
// missing from the recording (kPtyInFlight at a hang-up, else none).
void compareLogs(const QString& recorded, const QString& sent, double end_s, std::size_t* compared,
                 std::size_t lost = 0) {
  RecoveryReport rr, sr;
  const ImuLog rec = read_native_log(recorded.toStdString(), &rr);
  const ImuLog snt = read_native_log(sent.toStdString(), &sr);
  QVERIFY(rr.clean());  // no damaged block: the gaps are in time, not in the file
  QVERIFY(sr.clean());
  std::vector<ImuSample> want;
  for (const ImuSample& s : snt.samples)
    if (s.t_s <= end_s + 1e-9) want.push_back(s);
  std::size_t j = 0, missing = 0, wrong = 0;
  for (const ImuSample& r : rec.samples) {
    for (; j < want.size() && want[j].t_s < r.t_s; ++j) ++missing;
    if (j < want.size() && same(r, want[j]))
      ++j;
    else
      ++wrong;
  }
  missing += want.size() - j;
  QCOMPARE(wrong, std::size_t{0});
  QVERIFY2(
      missing <= lost,
      qPrintable(
          QStringLiteral("%1 of %2 samples sent are not in the recording").arg(missing).arg(want.size())));
  *compared = rec.samples.size();
}

// Files this process writes are limited to `bytes` while it lives, as on a
// full disk: write() fails with EFBIG instead of SIGXFSZ killing the process.
// Children started before keep their limit.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    previousHandler_ = std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{bytes, saved_.rlim_max};
    ok_ = ::setrlimit(RLIMIT_FSIZE, &limit) == 0;
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previousHandler_);
  }
  bool ok() const { return ok_; }

 private:
  rlimit saved_{};
  void (*previousHandler_)(int) = SIG_DFL;
  bool ok_ = false;
};

}  // namespace

class TestDeviceSession : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  // The whole Table 2 session (1800 s) at 200 Hz, 100x real time over TCP:
  // the online scheme with t_c = 1000 s, so the forward pass follows live data.
  void tcpTable2Online() {
    const QString truth = dir_.filePath(QStringLiteral("tcp-truth.json")),
                  sent = dir_.filePath(QStringLiteral("tcp-sent.rlog"));
    // The host must keep up with the unit: a command goes out when the data
    // reach its start, so a host lagging behind a fast emulator starts the
    // rotations late and one would cover t_c. Under a sanitizer the unit
    // runs kSlowdown times slower.
    Emulator emu({QStringLiteral("--speed"), QString::number(100 / kSlowdown), QStringLiteral("--rate"),
                  QStringLiteral("200"), QStringLiteral("--once"), QStringLiteral("--save-truth"), truth,
                  QStringLiteral("--save-sent"), sent});
    const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
    QVERIFY(endpoint);
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *endpoint;
    s.logFile = dir_.filePath(QStringLiteral("tcp.rlog"));
    s.archivePath = dir_.filePath(QStringLiteral("archive.sqlite"));
    s.operatorName = QStringLiteral("test");
    s.tcS = 1000.0;
    const Run r = runSession(s, 100000);
    emu.finish();
    QCOMPARE(toString(r.progress.state), QStringLiteral("complete"));
    QCOMPARE(r.progress.samples, quint64{360000});
    QCOMPARE(r.progress.timeGaps, 0);
    QCOMPARE(r.progress.link.crcErrors, quint64{0});
    QCOMPARE(r.progress.stepsSent, 18);
    std::size_t n = 0;
    compareLogs(s.logFile, sent, 1800.0, &n);
    QCOMPARE(n, std::size_t{360000});
    // The unit's temperature (25.00 degC + 0.5 degC/h in 0.01 degC steps) is recorded as it came.
    const ImuLog recorded = read_native_log(s.logFile.toStdString());
    QVERIFY(recorded.header.has_temperature);
    QCOMPARE(recorded.samples.front().temperature_c, 25.0);
    QCOMPARE(recorded.samples.back().temperature_c, 25.25);
    // Reverse over the 1000 s there were at t_c, then forward over all 1800 s (10 Hz measurements).
    QCOMPARE(r.result.passes.size(), std::size_t{2});
    QCOMPARE(r.result.passes[0].measurements, 10000L);
    QCOMPARE(r.result.passes[1].measurements, 18000L);
    qInfo("forward pass at most %.1f s behind the live data", r.mostBehindS);
    QVERIFY(r.mostBehindS > 0.0);
    const QStringList bad = check(r.result, load_params(truth.toStdString()).value, 3.0);
    QVERIFY2(bad.isEmpty(), qPrintable(bad.join(QLatin1Char('\n'))));
    db::Archive a;
    QVERIFY(a.open(s.archivePath).isEmpty());
    QVERIFY(r.archiveId);
    const auto rec = a.session(*r.archiveId);
    QVERIFY(rec);
    QVERIFY(rec->state == db::SessionState::Complete);
    QVERIFY(rec->source == db::SessionSource::Device);
    QCOMPARE(a.parameterSets(*r.archiveId).size(), 1);
  }

  // The same session over a pseudo-terminal with the serial transport; t_c at the end.
  void ptyTable2() {
    const QString truth = dir_.filePath(QStringLiteral("pty-truth.json")),
                  sent = dir_.filePath(QStringLiteral("pty-sent.rlog"));
    Emulator emu({QStringLiteral("--pty"), QStringLiteral("--speed"), QStringLiteral("100"),
                  QStringLiteral("--rate"), QStringLiteral("200"), QStringLiteral("--save-truth"), truth,
                  QStringLiteral("--save-sent"), sent});
    const QString pty = emu.waitFor(QRegularExpression(QStringLiteral("pty (/dev/\\S+)")));
    QVERIFY(!pty.isEmpty());
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *parseEndpoint(QStringLiteral("serial://%1?baud=921600&parity=none").arg(pty));
    QVERIFY(s.endpoint.kind == LinkEndpoint::Kind::Serial);
    s.logFile = dir_.filePath(QStringLiteral("pty.rlog"));
    const Run r = runSession(s, 100000);
    QCOMPARE(toString(r.progress.state), QStringLiteral("complete"));
    QCOMPARE(r.progress.timeGaps, 0);
    QCOMPARE(r.progress.samples, quint64{360000});
    emu.kill();  // a pty has no hang-up for --once; the sent log is synced at the stream stop
    std::size_t n = 0;
    compareLogs(s.logFile, sent, 1800.0, &n);
    QCOMPARE(n, std::size_t{360000});
    const QStringList bad = check(r.result, load_params(truth.toStdString()).value, 3.0);
    QVERIFY2(bad.isEmpty(), qPrintable(bad.join(QLatin1Char('\n'))));
  }

  // The serial link lost mid-session: the emulator closes its pseudo-terminal
  // at 600 s (the adapter pulled out: the host's reads fail) and opens a new
  // one behind the same name 20 s later. The session resumes on it, the
  // interruption a gap in the recording, which holds every sample the
  // emulator sent but what the closed pty still held (kPtyInFlight).
  void ptyHangupResumes() {
    const QString sent = dir_.filePath(QStringLiteral("hangup-sent.rlog"));
    Emulator emu(hangupEmulator(QStringLiteral("100"), QStringLiteral("600:20"), sent));
    DeviceSessionSettings s = serialSession(emu, QStringLiteral("hangup.rlog"));
    const Run r = runSession(s, 100000);
    const QString out = emu.stop();
    // The emulator prints the last sample it wrote to the pseudo-terminal
    // when it closes it and the last it produced when it opens the new one:
    // the samples in between were never sent. The client also loses what the
    // closed pty still held (at most kPtyInFlight samples), so its gap, from
    // the last sample received to the first after, is the time away plus one
    // interval, and at most kPtyInFlight intervals longer. On the samples'
    // clock, so whatever the load.
    const auto closed = QRegularExpression(QStringLiteral("pty closed at t = ([0-9.]+) s")).match(out);
    const auto reopened = QRegularExpression(QStringLiteral("reopened at t = ([0-9.]+) s")).match(out);
    QVERIFY2(closed.hasMatch() && reopened.hasMatch(), qPrintable(out));
    const double dt = 1.0 / 200.0, closedS = closed.captured(1).toDouble(),
                 reopenedS = reopened.captured(1).toDouble(), awayS = reopenedS - closedS;
    QCOMPARE(toString(r.progress.state), QStringLiteral("complete"));
    QVERIFY(r.progress.link.connects >= 2);
    QVERIFY(std::any_of(r.messages.begin(), r.messages.end(), [](const QString& m) {
      return m.startsWith(QLatin1String("reconnected; resuming"));
    }));
    // Closed after the sample nearest 600 s (or before, what a slow reader
    // had not taken), reopened after the one nearest 620 s.
    QVERIFY2(closedS <= 600.0 + dt && std::abs(reopenedS - 620.0) <= dt, qPrintable(out));
    const QString gap = QStringLiteral("gap %1 s, away %2 s").arg(r.progress.largestGapS).arg(awayS);
    QVERIFY2(r.progress.largestGapS >= awayS + dt - 1e-6, qPrintable(gap));
    QVERIFY2(r.progress.largestGapS <= awayS + dt + static_cast<double>(kPtyInFlight) * dt + 1e-6,
             qPrintable(gap));
    QCOMPARE(r.progress.samples + r.progress.missingSamples, quint64{360000});
    std::size_t n = 0;
    compareLogs(s.logFile, sent, 1800.0, &n, kPtyInFlight);
    QCOMPARE(n, static_cast<std::size_t>(r.progress.samples));
    qInfo("hang-up: %llu samples recorded, largest gap %.1f s, %d connection(s)",
          static_cast<unsigned long long>(r.progress.samples), r.progress.largestGapS,
          r.progress.link.connects);
  }

  // The serial link lost for good: the pseudo-terminal closes at 300 s and
  // never comes back. The session ends aborted after the give-up time with
  // the reason archived, and the recording holds every sample it received
  // before the loss.
  void ptyClosedForGoodAborts() {
    const QString sent = dir_.filePath(QStringLiteral("gone-sent.rlog"));
    Emulator emu(hangupEmulator(QStringLiteral("50"), QStringLiteral("300:0"), sent));
    DeviceSessionSettings s = serialSession(emu, QStringLiteral("gone.rlog"));
    s.archivePath = dir_.filePath(QStringLiteral("gone.sqlite"));
    s.giveUpMs = 1500;
    const Run r = runSession(s, 60000);
    const QString out = emu.stop();
    QVERIFY2(out.contains(QStringLiteral("pty closed at t = ")), qPrintable(out));
    QCOMPARE(toString(r.progress.state), QStringLiteral("aborted"));
    QVERIFY2(r.endReason.contains(QStringLiteral("link")), qPrintable(r.endReason));
    // Every sample received is recorded, in order; what the pty held when it closed is lost.
    std::size_t n = 0;
    compareLogs(s.logFile, sent, 1800.0, &n, kPtyInFlight);
    QCOMPARE(n, static_cast<std::size_t>(r.progress.samples));
    QVERIFY(n >= 290 * 200);  // up to about 300 s
    db::Archive a;
    QVERIFY(a.open(s.archivePath).isEmpty());
    QVERIFY(r.archiveId);
    const auto session = a.session(*r.archiveId);
    QVERIFY(session);
    QVERIFY(session->state == db::SessionState::Aborted);
    QCOMPARE(session->endReason, r.endReason);
    QCOMPARE(session->logPath, QFileInfo(s.logFile).absoluteFilePath());
    QCOMPARE(session->logSha256, db::sha256Of(s.logFile));
  }

  // Corrupted and dropped frames, a disconnection at 900 s and a 30 s stall
  // (held back, then sent in a burst) at 1200 s: the session
  // completes on the reconnected link, the log holds every frame that arrived
  // intact, the gaps are reported and the result still meets 3x the targets.
  void tcpFaults() {
    const QString truth = dir_.filePath(QStringLiteral("faults-truth.json")),
                  sent = dir_.filePath(QStringLiteral("faults-sent.rlog"));
    Emulator emu({QStringLiteral("--speed"), QStringLiteral("100"), QStringLiteral("--rate"),
                  QStringLiteral("200"), QStringLiteral("--once"), QStringLiteral("--corrupt"),
                  QStringLiteral("0.01"), QStringLiteral("--drop"), QStringLiteral("0.005"),
                  QStringLiteral("--disconnect-at"), QStringLiteral("900:3"), QStringLiteral("--stall-at"),
                  QStringLiteral("1200:30"), QStringLiteral("--seed"), QStringLiteral("3"),
                  QStringLiteral("--save-truth"), truth, QStringLiteral("--save-sent"), sent});
    const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
    QVERIFY(endpoint);
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *endpoint;
    s.logFile = dir_.filePath(QStringLiteral("faults.rlog"));
    const Run r = runSession(s, 100000);
    const QString out = emu.finish();
    QCOMPARE(toString(r.progress.state), QStringLiteral("complete"));
    QVERIFY(r.progress.link.connects >=
            2);  // the forced disconnection (more only if the host saw 3 s of silence)
    QVERIFY(r.progress.link.crcErrors > 0);
    QVERIFY(r.progress.link.sequenceGaps > 0);
    QVERIFY(r.progress.link.missingFrames > 0);
    QVERIFY(r.progress.timeGaps > 100);
    // The outage: at least the 3 s the emulator refused connections.
    QVERIFY2(r.progress.largestGapS >= 3.0, qPrintable(QString::number(r.progress.largestGapS)));
    QCOMPARE(r.progress.samples + r.progress.missingSamples, quint64{360000});
    QVERIFY(std::any_of(r.messages.begin(), r.messages.end(), [](const QString& m) {
      return m.startsWith(QLatin1String("reconnected; resuming"));
    }));
    std::size_t n = 0;
    compareLogs(s.logFile, sent, 1800.0, &n);
    QCOMPARE(n, static_cast<std::size_t>(r.progress.samples));
    qInfo("faults: %llu samples recorded, %d gaps, %llu missing, %llu CRC errors, %llu sequence gaps",
          static_cast<unsigned long long>(r.progress.samples), r.progress.timeGaps,
          static_cast<unsigned long long>(r.progress.missingSamples),
          static_cast<unsigned long long>(r.progress.link.crcErrors),
          static_cast<unsigned long long>(r.progress.link.sequenceGaps));
    const QStringList bad = check(r.result, load_params(truth.toStdString()).value, 3.0);
    QVERIFY2(bad.isEmpty(), qPrintable(bad.join(QLatin1Char('\n'))));
    Q_UNUSED(out);
  }

  // The unit vanishes mid-session and does not come back: the session ends
  // aborted after the give-up time, archived as aborted with its log, which
  // holds everything received.
  void unitLostIsArchivedAsAborted() {
    Emulator emu(
        {QStringLiteral("--speed"), QStringLiteral("50"), QStringLiteral("--rate"), QStringLiteral("200")});
    const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
    QVERIFY(endpoint);
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *endpoint;
    s.logFile = dir_.filePath(QStringLiteral("lost.rlog"));
    s.archivePath = dir_.filePath(QStringLiteral("lost.sqlite"));
    s.giveUpMs = 1500;
    const Run r = runSession(s, 30000, 60.0, [&] { emu.kill(); });
    QCOMPARE(toString(r.progress.state), QStringLiteral("aborted"));
    QVERIFY(r.progress.samples > 60 * 200);
    const ImuLog log = read_native_log(s.logFile.toStdString());
    QCOMPARE(log.samples.size(), static_cast<std::size_t>(r.progress.samples));
    db::Archive a;
    QVERIFY(a.open(s.archivePath).isEmpty());
    QVERIFY(r.archiveId);
    const auto rec = a.session(*r.archiveId);
    QVERIFY(rec);
    QVERIFY(rec->state == db::SessionState::Aborted);
    QCOMPARE(rec->logPath, QFileInfo(s.logFile).absoluteFilePath());
    QVERIFY(!rec->logSha256.isEmpty());
  }

  // The disk fills while recording: the session ends aborted with the file
  // named, the archive keeps that reason, and the recording reads back up to
  // its last complete block, each sample as the unit sent it.
  void diskFullAbortsTheSessionAndKeepsTheRecording() {
    const QString sent = dir_.filePath(QStringLiteral("full-sent.rlog"));
    Emulator emu({QStringLiteral("--speed"), QStringLiteral("50"), QStringLiteral("--rate"),
                  QStringLiteral("200"), QStringLiteral("--once"), QStringLiteral("--save-sent"), sent});
    const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
    QVERIFY(endpoint);
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *endpoint;
    s.logFile = dir_.filePath(QStringLiteral("full.rlog"));
    s.archivePath = dir_.filePath(QStringLiteral("full.sqlite"));
    {
      db::Archive created;  // the schema is written before the disk fills
      QVERIFY(created.open(s.archivePath).isEmpty());
    }
    constexpr rlim_t kLimit = 256 * 1024;
    Run r;
    {
      const FileSizeLimit full(kLimit);
      QVERIFY(full.ok());
      r = runSession(s, 30000);
    }
    emu.finish();  // the aborted session stops the stream: --once exits, its log closed
    QCOMPARE(toString(r.progress.state), QStringLiteral("aborted"));
    const QString why = QStringLiteral("recording: %1: cannot write: File too large").arg(s.logFile);
    QCOMPARE(r.endReason, why);
    QVERIFY(r.messages.contains(why));

    RecoveryReport report;
    const ImuLog back = read_native_log(s.logFile.toStdString(), &report);
    QVERIFY(QFileInfo(s.logFile).size() <= static_cast<qint64>(kLimit));
    // Whole one-second blocks; only the block being written when the disk
    // filled is lost.
    constexpr std::size_t kBlock = 200;
    QVERIFY(back.samples.size() >= kBlock);
    QCOMPARE(back.samples.size() % kBlock, std::size_t{0});
    QVERIFY(back.samples.size() <= r.progress.samples);
    QVERIFY(r.progress.samples < back.samples.size() + kBlock);
    const ImuLog unit = read_native_log(sent.toStdString(), &report);
    QVERIFY(report.clean());
    QVERIFY(unit.samples.size() >= back.samples.size());
    QCOMPARE(differing(back.samples, unit.samples, back.samples.size()), std::size_t{0});
    qInfo("disk full after %llu samples recorded; %zu read back",
          static_cast<unsigned long long>(r.progress.samples), back.samples.size());

    db::Archive a;
    QVERIFY(a.open(s.archivePath).isEmpty());
    QVERIFY(r.archiveId);
    const auto rec = a.session(*r.archiveId);
    QVERIFY(rec);
    QVERIFY(rec->state == db::SessionState::Aborted);
    QCOMPARE(rec->endReason, why);
    QCOMPARE(a.parameterSets(*r.archiveId).size(), 0);
    // rinscal --list-sessions shows the state and why.
    QProcess list;
    list.start(QStringLiteral(RINSCAL_EXECUTABLE),
               {QStringLiteral("--batch"), QStringLiteral("--list-sessions"), QStringLiteral("--db"),
                s.archivePath});
    QVERIFY(list.waitForFinished(30000));
    QCOMPARE(list.exitCode(), 0);
    const QString listing = QString::fromLocal8Bit(list.readAllStandardOutput());
    QVERIFY2(
        listing.contains(QStringLiteral(" aborted ")) &&
            listing.contains(QStringLiteral("%1 (%2)").arg(QFileInfo(s.logFile).absoluteFilePath(), why)),
        qPrintable(listing));
  }

  // t_c in the middle of a rotation: the online calibration finds no static
  // dwell there and ends while the unit is still streaming. The recording
  // goes on to the end of the path, then the session fails with the reason
  // (it used to wait for ever in "calibrating").
  void calibrationFailingMidRecordingFailsTheSessionAtTheEnd() {
    Emulator emu({QStringLiteral("--speed"), QStringLiteral("100"), QStringLiteral("--rate"),
                  QStringLiteral("200"), QStringLiteral("--once")});
    const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
    QVERIFY(endpoint);
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *endpoint;
    s.path.name = "short";
    s.path.end_s = 200.0;
    s.path.steps = {{60.0, GimbalAxis::Outer, 90.0, 20.0, 20.0},
                    {100.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
    s.tcS = 62.0;  // the outer rotation runs from 60 s to 65.5 s
    s.logFile = dir_.filePath(QStringLiteral("midfail.rlog"));
    s.archivePath = dir_.filePath(QStringLiteral("midfail.sqlite"));
    const Run r = runSession(s, 30000);
    QCOMPARE(toString(r.progress.state), QStringLiteral("failed"));
    QVERIFY2(r.endReason.startsWith(QStringLiteral("calibration failed: no static dwell at the end")),
             qPrintable(r.endReason));
    QCOMPARE(r.progress.samples, quint64{40000});
    QCOMPARE(read_native_log(s.logFile.toStdString()).samples.size(), std::size_t{40000});
    db::Archive a;
    QVERIFY(a.open(s.archivePath).isEmpty());
    QVERIFY(r.archiveId);
    QVERIFY(a.session(*r.archiveId)->state == db::SessionState::Failed);
    QCOMPARE(a.session(*r.archiveId)->endReason, r.endReason);
  }

  // Seeded faults hit the same samples in every run, whatever the timing of
  // commands and heartbeats: two runs record the same sample times (and, up
  // to the first command, the same values; a command starts when it arrives,
  // so the rotations may start a sample apart); another seed does not.
  void faultsAreReproducible() {
    RotationPath path;
    path.name = "short";
    path.end_s = 200.0;
    path.steps = {{60.0, GimbalAxis::Outer, 90.0, 20.0, 20.0}, {100.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
    std::vector<std::vector<ImuSample>> logs;
    for (const char* seed : {"5", "5", "6"}) {
      Emulator emu({QStringLiteral("--speed"), QStringLiteral("100"), QStringLiteral("--rate"),
                    QStringLiteral("200"), QStringLiteral("--once"), QStringLiteral("--corrupt"),
                    QStringLiteral("0.01"), QStringLiteral("--drop"), QStringLiteral("0.005"),
                    QStringLiteral("--seed"), QLatin1String(seed)});
      const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
      QVERIFY(endpoint);
      DeviceSessionSettings s = sessionSettings();
      s.endpoint = *endpoint;
      s.path = path;
      s.logFile = dir_.filePath(QStringLiteral("repro-%1.rlog").arg(logs.size()));
      const Run r = runSession(s, 30000);
      QCOMPARE(toString(r.progress.state), QStringLiteral("complete"));
      QVERIFY(r.progress.timeGaps > 10);
      logs.push_back(read_native_log(s.logFile.toStdString()).samples);
    }
    auto same = [](const std::vector<ImuSample>& a, const std::vector<ImuSample>& b) {
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].t_s != b[i].t_s ||
            (a[i].t_s < 59.0 && (a[i].dtheta_rad != b[i].dtheta_rad || a[i].dv_m_s != b[i].dv_m_s)))
          return false;
      return true;
    };
    QVERIFY(same(logs[0], logs[1]));
    QVERIFY(!same(logs[0], logs[2]));
  }

  // The emulator follows its scenario's temperature profile: a ramp from
  // -10 degC at 20 s to +30 degC at 180 s is in the recording, each sample
  // at the ramp's temperature at its time, to the frame's 0.01 degC.
  void temperatureFollowsTheScenariosRamp() {
    nlohmann::json scenario = nlohmann::json::parse(std::string(embedded_resource("scenarios/default.json")));
    scenario["temperature"] = {
        {"profile", "ramp"}, {"start_c", -10}, {"end_c", 30}, {"start_s", 20}, {"end_s", 180}};
    const QString file = dir_.filePath(QStringLiteral("ramp-scenario.json"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(scenario.dump()));
    f.close();
    Emulator emu({QStringLiteral("--speed"), QStringLiteral("100"), QStringLiteral("--rate"),
                  QStringLiteral("200"), QStringLiteral("--once"), QStringLiteral("--scenario"), file});
    const std::optional<LinkEndpoint> endpoint = emu.tcpEndpoint();
    QVERIFY(endpoint);
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *endpoint;
    s.path.name = "short";
    s.path.end_s = 200.0;
    s.path.steps = {{60.0, GimbalAxis::Outer, 90.0, 20.0, 20.0},
                    {100.0, GimbalAxis::Inner, 90.0, 20.0, 20.0}};
    s.logFile = dir_.filePath(QStringLiteral("ramp.rlog"));
    const Run r = runSession(s, 30000);
    QCOMPARE(toString(r.progress.state), QStringLiteral("complete"));
    const ImuLog recorded = read_native_log(s.logFile.toStdString());
    QVERIFY(recorded.header.has_temperature);
    QCOMPARE(recorded.samples.size(), std::size_t{40000});
    // Within half the frame's 0.01 degC step (and the round-off of a
    // half-way case, which may round either way).
    std::size_t wrong = 0;
    for (const ImuSample& x : recorded.samples) {
      const double ramp = std::clamp(-10.0 + 40.0 * (x.t_s - 20.0) / 160.0, -10.0, 30.0);
      wrong += !(std::abs(x.temperature_c - ramp) <= 0.005 + 1e-12);
    }
    QCOMPARE(wrong, std::size_t{0});
    QCOMPARE(recorded.samples.front().temperature_c, -10.0);
    QCOMPARE(recorded.samples[19999].temperature_c, 10.0);  // at 100 s: -10 + 40 x 80 / 160
    QCOMPARE(recorded.samples.back().temperature_c, 30.0);
  }

  void endpointUrls() {
    QString err;
    auto e = parseEndpoint(QStringLiteral("serial:///dev/ttyUSB0?baud=57600&parity=even"), &err);
    QVERIFY(e);
    QCOMPARE(e->device, QStringLiteral("/dev/ttyUSB0"));
    QCOMPARE(e->baud, 57600);
    QCOMPARE(e->parity, QStringLiteral("even"));
    e = parseEndpoint(QStringLiteral("tcp://127.0.0.1:4001"), &err);
    QVERIFY(e);
    QCOMPARE(e->port, quint16{4001});
    QVERIFY(!parseEndpoint(QStringLiteral("tcp://127.0.0.1"), &err));
    QVERIFY(err.contains(QLatin1String("tcp://HOST:PORT")));
    QVERIFY(!parseEndpoint(QStringLiteral("serial:///dev/ttyS0?parity=mark"), &err));
    QVERIFY(!parseEndpoint(QStringLiteral("udp://x:1"), &err));
  }

 private:
  // rins-emulator on a pseudo-terminal behind the name ptyLink() that it
  // closes at --hangup-at T:S, at 200 Hz, the samples it sent saved to `sent`.
  QStringList hangupEmulator(const QString& speed, const QString& hangup, const QString& sent) {
    return {QStringLiteral("--pty"),
            QStringLiteral("--pty-link"),
            ptyLink(),
            QStringLiteral("--speed"),
            speed,
            QStringLiteral("--rate"),
            QStringLiteral("200"),
            QStringLiteral("--hangup-at"),
            hangup,
            QStringLiteral("--save-sent"),
            sent};
  }
  QString ptyLink() const { return dir_.filePath(QStringLiteral("rins-tty")); }
  // A session over the serial transport on ptyLink(), once `emu` has opened it.
  DeviceSessionSettings serialSession(Emulator& emu, const QString& logName) {
    [&] { QVERIFY(!emu.waitFor(QRegularExpression(QStringLiteral("pty (/dev/\\S+)"))).isEmpty()); }();
    DeviceSessionSettings s = sessionSettings();
    s.endpoint = *parseEndpoint(QStringLiteral("serial://%1?baud=921600&parity=none").arg(ptyLink()));
    s.logFile = dir_.filePath(logName);
    return s;
  }

  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestDeviceSession)
#include "test_device_session.moc"
