// rins-emulator: an emulated dual-axis RINS on TCP (127.0.0.1 by default) or
// a pseudo-terminal, streaming the project's simulator in real time or
// faster, executing gimbal commands, with seeded fault injection.
// Protocol: docs/protocol.md; options: --help.

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSocketNotifier>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <optional>

#include "emulated_unit.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/simulation/scenario.h"

namespace {

using rinscal::emulator::EmulatedUnit;
using Bytes = EmulatedUnit::Bytes;

std::atomic<bool> g_quit{false};
extern "C" void on_signal(int) { g_quit.store(true); }

[[noreturn]] void die(const std::string& msg) {
  std::fprintf(stderr, "rins-emulator: %s\n", msg.c_str());
  std::exit(2);
}

// "T" or "T:S" (emulated seconds).
std::pair<double, double> time_pair(const QString& text, double default_second, const char* option) {
  const QStringList parts = text.split(QLatin1Char(':'));
  bool ok1 = false, ok2 = true;
  const double a = parts.value(0).toDouble(&ok1);
  const double b = parts.size() > 1 ? parts[1].toDouble(&ok2) : default_second;
  if (!ok1 || !ok2 || parts.size() > 2 || a < 0.0 || b < 0.0)
    die(std::string(option) + ": expected T or T:S (seconds), got \"" + text.toStdString() + "\"");
  return {a, b};
}

// The transport the unit talks over: one TCP client or a pty master.
class Transport {
 public:
  virtual ~Transport() = default;
  virtual bool connected() const = 0;
  virtual void write(const Bytes& b) = 0;
  virtual void disconnect_for_outage() = 0;  // TCP: close the client and refuse new ones
  virtual void end_outage() = 0;
  // Outbound bytes waiting in the transport.
  virtual qint64 backlog() const = 0;
};

class TcpTransport : public Transport {
 public:
  TcpTransport(QTcpServer* server, EmulatedUnit* unit, std::function<void()> on_disconnect)
      : server_(server), unit_(unit), on_disconnect_(std::move(on_disconnect)) {
    QObject::connect(server_, &QTcpServer::newConnection, server_, [this] { accept(); });
  }
  bool connected() const override { return client_ && client_->state() == QAbstractSocket::ConnectedState; }
  void write(const Bytes& b) override {
    if (connected()) client_->write(reinterpret_cast<const char*>(b.data()), static_cast<qint64>(b.size()));
  }
  void disconnect_for_outage() override {
    server_->pauseAccepting();
    if (client_) client_->disconnectFromHost();
  }
  void end_outage() override { server_->resumeAccepting(); }
  qint64 backlog() const override { return client_ ? client_->bytesToWrite() : 0; }

 private:
  void accept() {
    while (QTcpSocket* s = server_->nextPendingConnection()) {
      if (client_) {  // one client at a time
        s->abort();
        s->deleteLater();
        continue;
      }
      client_ = s;
      s->setSocketOption(QAbstractSocket::LowDelayOption, 1);
      unit_->connection_opened();
      std::printf("rins-emulator: client %s:%u connected\n", qPrintable(s->peerAddress().toString()),
                  s->peerPort());
      std::fflush(stdout);
      QObject::connect(s, &QTcpSocket::readyRead, s, [this, s] {
        const QByteArray in = s->readAll();
        unit_->receive(reinterpret_cast<const std::uint8_t*>(in.constData()),
                       static_cast<std::size_t>(in.size()));
      });
      QObject::connect(s, &QTcpSocket::disconnected, s, [this, s] {
        if (client_ == s) client_ = nullptr;
        s->deleteLater();
        std::printf("rins-emulator: client disconnected at t = %.3f s\n", unit_->time_s());
        std::fflush(stdout);
        on_disconnect_();
      });
    }
  }
  QTcpServer* server_;
  EmulatedUnit* unit_;
  std::function<void()> on_disconnect_;
  QTcpSocket* client_ = nullptr;
};

// A pseudo-terminal: the client opens the slave as a serial port. The
// emulator keeps a slave descriptor open in raw mode so that the line
// discipline never echoes or translates and a client closing it is no hang-up.
class PtyTransport : public Transport {
 public:
  // `link`, when not empty, is kept a symbolic link to the current slave, as
  // a udev name is to a serial adapter: a client reopens it after a hang-up.
  PtyTransport(EmulatedUnit* unit, std::string link) : unit_(unit), link_(std::move(link)) { open_pty(); }
  ~PtyTransport() override { close_pty(); }
  const std::string& path() const { return path_; }
  bool connected() const override { return !outage_ && master_ >= 0; }
  void write(const Bytes& b) override {
    if (!connected()) return;
    out_.insert(out_.end(), b.begin(), b.end());
    drain();
  }
  void disconnect_for_outage() override {
    outage_ = true;
    out_.clear();
    write_->setEnabled(false);
  }
  void end_outage() override { outage_ = false; }
  qint64 backlog() const override { return static_cast<qint64>(out_.size()); }
  // Closes the pseudo-terminal: the client's reads fail (EIO), as when a
  // serial adapter is pulled out.
  void hang_up() {
    close_pty();
    out_.clear();
  }
  // A new pseudo-terminal behind the link (plugged in again).
  void reopen() {
    open_pty();
    unit_->connection_opened();
  }

 private:
  void open_pty() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
      die("cannot create a pseudo-terminal");
    const char* name = ptsname(master_);
    if (!name) die("ptsname failed");
    path_ = name;
    slave_ = ::open(name, O_RDWR | O_NOCTTY);
    if (slave_ < 0) die("cannot open " + path_);
    termios t{};
    tcgetattr(slave_, &t);
    cfmakeraw(&t);
    tcsetattr(slave_, TCSANOW, &t);
    fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
    read_ = new QSocketNotifier(master_, QSocketNotifier::Read);
    write_ = new QSocketNotifier(master_, QSocketNotifier::Write);
    write_->setEnabled(false);
    QObject::connect(read_, &QSocketNotifier::activated, read_, [this] { on_read(); });
    QObject::connect(write_, &QSocketNotifier::activated, write_, [this] { drain(); });
    if (!link_.empty()) {
      // Replaced atomically: a client never sees the link missing.
      const std::string tmp = link_ + ".new";
      ::unlink(tmp.c_str());
      if (::symlink(path_.c_str(), tmp.c_str()) != 0 || ::rename(tmp.c_str(), link_.c_str()) != 0)
        die("cannot link " + link_ + " to " + path_);
    }
  }
  void close_pty() {
    if (master_ < 0) return;
    delete read_;
    delete write_;
    read_ = write_ = nullptr;
    ::close(slave_);
    ::close(master_);
    master_ = slave_ = -1;
  }
  void on_read() {
    std::uint8_t buf[4096];
    for (;;) {
      const ssize_t n = ::read(master_, buf, sizeof buf);
      if (n <= 0) break;
      if (!outage_) unit_->receive(buf, static_cast<std::size_t>(n));
    }
  }
  void drain() {
    std::size_t done = 0;
    while (done < out_.size()) {
      const ssize_t n = ::write(master_, out_.data() + done, out_.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    out_.erase(out_.begin(), out_.begin() + static_cast<std::ptrdiff_t>(done));
    write_->setEnabled(!out_.empty());
  }
  EmulatedUnit* unit_;
  std::string link_;
  int master_ = -1, slave_ = -1;
  std::string path_;
  QSocketNotifier* read_ = nullptr;
  QSocketNotifier* write_ = nullptr;
  std::vector<std::uint8_t> out_;
  bool outage_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("rins-emulator"));
  QCommandLineParser p;
  p.setApplicationDescription(QStringLiteral(
      "Emulated dual-axis RINS speaking rinscal-link/1 (docs/protocol.md). Serves one client over TCP\n"
      "or a pseudo-terminal; the IMU samples come from the RINScal simulator, the gimbal turns only\n"
      "when commanded. Times of fault options are emulated seconds since the stream started."));
  p.addHelpOption();
  auto opt = [&](const char* name, const char* help, const char* value = nullptr) {
    QCommandLineOption o(QString::fromLatin1(name), QString::fromLatin1(help),
                         value ? QString::fromLatin1(value) : QString());
    p.addOption(o);
    return o;
  };
  const auto port = opt("port", "TCP port (0: any free port, printed). Default 0.", "N");
  const auto bind = opt("bind", "Address to listen on (default 127.0.0.1).", "ADDR");
  const auto pty = opt("pty", "Serve on a pseudo-terminal instead of TCP (its path is printed).");
  const auto speed = opt("speed", "Emulated seconds per wall-clock second (default 1).", "N");
  const auto scenarioFile =
      opt("scenario", "Scenario (rinscal-scenario/1); default the embedded one.", "FILE");
  const auto rate = opt("rate", "IMU output rate (Hz), overrides the scenario's.", "HZ");
  const auto seed = opt("seed", "Base seed of the sensor noise and of the fault injection (default 1).", "N");
  const auto serial = opt("serial", "Unit serial number (default the scenario's).", "SERIAL");
  const auto saveTruth = opt("save-truth", "Write the unit's true parameters (rinscal-params/1).", "FILE");
  const auto saveSent =
      opt("save-sent", "Write every sample sent intact to the client as a native log (.rlog).", "FILE");
  const auto drop = opt("drop", "Probability that a frame is not sent.", "P");
  const auto corrupt = opt("corrupt", "Probability that a frame has one byte changed.", "P");
  const auto disconnectAt =
      opt("disconnect-at", "At emulated T, drop the client (TCP) or go silent (pty) for S s (default 2).",
          "T[:S]");
  const auto stallAt =
      opt("stall-at", "At emulated T, hold transmission for S s, then send the backlog.", "T:S");
  const auto ptyLink = opt("pty-link",
                           "With --pty: keep PATH a symbolic link to the current pseudo-terminal, which a "
                           "hang-up replaces.",
                           "PATH");
  const auto hangupAt = opt("hangup-at",
                            "With --pty: at emulated T close the pseudo-terminal (the client's reads fail); "
                            "after S s open a new one behind --pty-link; S 0: closed for good.",
                            "T:S");
  const auto once = opt("once", "Exit when the client disconnects after stopping the stream.");
  const auto idleExit = opt(
      "idle-exit", "Exit when nothing has been received from a host for S wall-clock seconds (tests).", "S");
  p.process(app);

  auto number = [&](const QCommandLineOption& o, double lo, double hi, double def) {
    if (!p.isSet(o)) return def;
    bool ok = false;
    const double v = p.value(o).toDouble(&ok);
    if (!ok || !(v >= lo && v <= hi))
      die("--" + o.names().constFirst().toStdString() + ": expected a number in [" + std::to_string(lo) +
          ", " + std::to_string(hi) + "], got \"" + p.value(o).toStdString() + "\"");
    return v;
  };

  rinscal::Scenario sc;
  try {
    sc = p.isSet(scenarioFile) ? rinscal::load_scenario(p.value(scenarioFile).toStdString())
                               : rinscal::default_scenario();
  } catch (const std::exception& e) {
    die(e.what());
  }
  sc.rate_hz = number(rate, 10.0, 10000.0, sc.rate_hz);
  const auto base_seed = static_cast<std::uint64_t>(number(seed, 0.0, 1e15, 1.0));
  if (p.isSet(seed)) sc.seeds = {4 * base_seed + 1, 4 * base_seed + 2, 4 * base_seed + 3, 4 * base_seed + 4};
  if (p.isSet(serial)) sc.unit_serial = p.value(serial).toStdString();
  sc.duration_s = 1e7;  // streams until stopped
  const double speed_factor = number(speed, 0.01, 10000.0, 1.0);
  rinscal::emulator::Faults faults;
  faults.drop_probability = number(drop, 0.0, 1.0, 0.0);
  faults.corrupt_probability = number(corrupt, 0.0, 1.0, 0.0);
  faults.seed = 0x9E3779B97F4A7C15ull ^ base_seed;
  std::optional<std::pair<double, double>> disconnect, stall;
  if (p.isSet(disconnectAt)) disconnect = time_pair(p.value(disconnectAt), 2.0, "--disconnect-at");
  if (p.isSet(stallAt)) stall = time_pair(p.value(stallAt), 1.0, "--stall-at");
  std::optional<std::pair<double, double>> hangup;
  if (p.isSet(hangupAt)) hangup = time_pair(p.value(hangupAt), 0.0, "--hangup-at");
  if ((hangup || p.isSet(ptyLink)) && !p.isSet(pty)) die("--hangup-at and --pty-link go with --pty");

  try {
    if (p.isSet(saveTruth)) rinscal::save_params({sc.truth, std::nullopt}, p.value(saveTruth).toStdString());
  } catch (const std::exception& e) {
    die(e.what());
  }
  std::unique_ptr<rinscal::NativeLogWriter> sent;
  if (p.isSet(saveSent)) {
    rinscal::LogHeader h;
    h.rate_hz = sc.rate_hz;
    h.site = sc.site;
    h.unit_serial = sc.unit_serial;
    h.has_gimbal = true;
    h.metadata.push_back({"source", "rins-emulator-sent-intact"});
    try {
      sent = std::make_unique<rinscal::NativeLogWriter>(p.value(saveSent).toStdString(), h);
    } catch (const std::exception& e) {
      die(e.what());
    }
  }

  // Transmission: the unit's frames go to the transport unless the link is
  // down; during a stall they are held and sent when it ends.
  std::unique_ptr<Transport> transport;
  bool stalled = false;
  std::vector<std::pair<Bytes, std::optional<rinscal::ImuSample>>> held;
  // A sample counts as sent once its frame's bytes have left the transport's
  // buffer for the operating system; a hang-up discards what is still
  // buffered (a slow client leaves a backlog), and those were never sent.
  std::uint64_t sent_intact = 0, handed = 0;                        // bytes given to the transport
  std::deque<std::pair<std::uint64_t, rinscal::ImuSample>> unsent;  // (end of its frame in `handed`, sample)
  auto settle = [&](bool discard_buffered) {
    const std::uint64_t written = handed - static_cast<std::uint64_t>(transport ? transport->backlog() : 0);
    for (; !unsent.empty() && unsent.front().first <= written; unsent.pop_front()) {
      ++sent_intact;
      if (sent) sent->append(unsent.front().second);
    }
    if (discard_buffered) unsent.clear();
  };
  auto transmit = [&](const Bytes& frame, const rinscal::ImuSample* sample, bool intact) {
    if (!transport || !transport->connected()) return;
    transport->write(frame);
    handed += frame.size();
    if (sample && intact) unsent.emplace_back(handed, *sample);
  };
  EmulatedUnit unit(sc, faults, [&](const Bytes& frame, const rinscal::ImuSample* sample, bool intact) {
    if (stalled) {
      held.emplace_back(frame, sample && intact ? std::optional(*sample) : std::nullopt);
      return;
    }
    transmit(frame, sample, intact);
  });

  QTcpServer server;
  PtyTransport* pty_transport = nullptr;
  if (p.isSet(pty)) {
    auto t = std::make_unique<PtyTransport>(&unit, p.value(ptyLink).toStdString());
    std::printf("rins-emulator: pty %s\n", t->path().c_str());
    pty_transport = t.get();
    transport = std::move(t);
  } else {
    const QString addr = p.isSet(bind) ? p.value(bind) : QStringLiteral("127.0.0.1");
    const auto port_number = static_cast<quint16>(number(port, 0.0, 65535.0, 0.0));
    if (!server.listen(QHostAddress(addr), port_number))
      die("cannot listen on " + addr.toStdString() + ":" + std::to_string(port_number) + ": " +
          server.errorString().toStdString());
    transport = std::make_unique<TcpTransport>(&server, &unit, [&] {
      if (p.isSet(once) && unit.stopped_by_host()) g_quit.store(true);
    });
    std::printf("rins-emulator: listening on tcp://%s:%u\n", qPrintable(addr), server.serverPort());
  }
  std::printf("rins-emulator: unit %s, %.0f Hz, speed %g\n", sc.unit_serial.c_str(), sc.rate_hz,
              speed_factor);
  std::fflush(stdout);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  // The emulated clock starts with the first stream start and runs at
  // speed x wall time from then on, also while the client is away.
  const double idle_exit_s = number(idleExit, 0.0, 1e6, 0.0);
  QElapsedTimer wall, status_wall, sync_wall, idle_wall;
  std::uint64_t rx_seen = 0;
  idle_wall.start();
  status_wall.start();
  sync_wall.start();
  bool clock_running = false, disconnect_done = false, outage = false, stall_done = false,
       stop_synced = false, hangup_done = false, hung_up = false;
  double stall_until = 0.0, outage_until = 0.0;
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  QObject::connect(&tick, &QTimer::timeout, &app, [&] {
    if (g_quit.load()) {
      QCoreApplication::quit();
      return;
    }
    if (unit.bytes_received() != rx_seen) {
      rx_seen = unit.bytes_received();
      idle_wall.restart();
    } else if (idle_exit_s > 0.0 && static_cast<double>(idle_wall.elapsed()) > 1000.0 * idle_exit_s) {
      std::printf("rins-emulator: nothing received for %g s, exiting\n", idle_exit_s);
      QCoreApplication::quit();
      return;
    }
    if (!clock_running && unit.stream_started()) {
      clock_running = true;
      wall.start();
    }
    if (!clock_running) return;
    const double t = speed_factor * static_cast<double>(wall.nsecsElapsed()) * 1e-9;
    if (disconnect && !disconnect_done && t >= disconnect->first) {
      disconnect_done = outage = true;
      outage_until = disconnect->first + disconnect->second;
      std::printf("rins-emulator: link down at t = %.3f s until %.3f s\n", unit.time_s(), outage_until);
      std::fflush(stdout);
      transport->disconnect_for_outage();
    }
    if (outage && t >= outage_until) {
      outage = false;
      transport->end_outage();
    }
    if (hangup && !hangup_done && t >= hangup->first) {
      hangup_done = hung_up = true;
      settle(true);
      pty_transport->hang_up();
      std::printf("rins-emulator: pty closed at t = %.3f s%s\n", unit.time_s(),
                  hangup->second > 0.0 ? "" : " for good");
      std::fflush(stdout);
    }
    if (hung_up && hangup->second > 0.0 && t >= hangup->first + hangup->second) {
      hung_up = false;
      pty_transport->reopen();
      std::printf("rins-emulator: pty %s reopened at t = %.3f s\n", pty_transport->path().c_str(),
                  unit.time_s());
      std::fflush(stdout);
    }
    if (stall && !stall_done && !stalled && t >= stall->first) {
      stalled = true;
      stall_until = stall->first + stall->second;
    }
    // Samples up to t (or the stall's end), at most 0.25 emulated s per tick
    // so that received commands are taken up promptly.
    unit.advance(std::min(t, unit.time_s() + 0.25));
    if (stalled && t >= stall_until) {
      stalled = false;
      stall_done = true;
      for (auto& [frame, sample] : held) transmit(frame, sample ? &*sample : nullptr, sample.has_value());
      held.clear();
    }
    if (status_wall.elapsed() >= 500) {
      status_wall.restart();
      unit.send_status();
    }
    settle(false);
    if (sent && (sync_wall.elapsed() >= 1000 || (unit.stopped_by_host() && !stop_synced))) {
      sync_wall.restart();
      stop_synced = unit.stopped_by_host();
      sent->sync();
    }
  });
  tick.start(2);
  const int rc = QCoreApplication::exec();
  settle(true);
  if (sent) sent->close();
  std::printf("rins-emulator: %llu samples produced, %llu sent intact, %llu frames\n",
              static_cast<unsigned long long>(unit.samples_produced()),
              static_cast<unsigned long long>(sent_intact),
              static_cast<unsigned long long>(unit.frames_produced()));
  return rc;
}
