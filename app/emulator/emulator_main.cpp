// rins-emulator: an emulated dual-axis RINS on TCP (127.0.0.1 by default) or
// a pseudo-terminal, streaming the project's simulator in real time or
// faster, executing gimbal commands, with seeded fault injection.
// Protocol: docs/protocol.md; options: --help (emulator_options.cpp).

#include <QCoreApplication>
#include <QTcpServer>
#include <QTimer>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "die.h"
#include "emulated_unit.h"
#include "emulator_loop.h"
#include "emulator_options.h"
#include "rinscal/io/document/params_json.h"
#include "rinscal/io/log/native_log.h"
#include "rinscal/simulation/simulated_session.h"
#include "transmission.h"
#include "transport/pty_transport.h"
#include "transport/tcp_transport.h"

namespace {

std::atomic<bool> g_quit{false};
extern "C" void on_signal(int) { g_quit.store(true); }

// --save-sent: what the unit sent, as a recording of it holds it; the unit
// declares no base attitude, so the scenario's is left out.
std::unique_ptr<rinscal::NativeLogWriter> open_sent_log(const rinscal::emulator::EmulatorOptions& o) {
  if (o.save_sent.empty()) return nullptr;
  rinscal::LogHeader h = rinscal::simulated_header(o.scenario);
  h.metadata = {{"source", "rins-emulator-sent-intact"}};
  h.has_temperature = true;
  return std::make_unique<rinscal::NativeLogWriter>(o.save_sent, h);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rinscal::emulator;
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("rins-emulator"));
  const EmulatorOptions o = parse_options(app);
  std::unique_ptr<rinscal::NativeLogWriter> sent;
  try {
    if (!o.save_truth.empty()) rinscal::save_params({o.scenario.truth, std::nullopt}, o.save_truth);
    sent = open_sent_log(o);
  } catch (const std::exception& e) {
    die(e.what());
  }

  // Declared before the unit and the server, which they outlive (a socket the
  // server deletes still reports its disconnection to the transport).
  Transmission transmission(std::move(sent));
  std::unique_ptr<Transport> transport;
  EmulatedUnit unit(o.scenario, o.faults,
                    [&](const EmulatedUnit::Bytes& frame, const rinscal::ImuSample* sample, bool intact) {
                      transmission.send(frame, sample, intact);
                    });
  QTcpServer server;
  PtyTransport* pty = nullptr;
  if (o.pty) {
    auto t = std::make_unique<PtyTransport>(&unit, o.pty_link);
    std::printf("rins-emulator: pty %s\n", t->path().c_str());
    pty = t.get();
    transport = std::move(t);
  } else {
    if (!server.listen(QHostAddress(o.bind), o.port))
      die("cannot listen on " + o.bind.toStdString() + ":" + std::to_string(o.port) + ": " +
          server.errorString().toStdString());
    transport = std::make_unique<TcpTransport>(&server, &unit, [&] {
      if (o.once && unit.stopped_by_host()) g_quit.store(true);
    });
    std::printf("rins-emulator: listening on tcp://%s:%u\n", qPrintable(o.bind), server.serverPort());
  }
  transmission.set_transport(transport.get());
  std::printf("rins-emulator: unit %s, %.0f Hz, speed %g\n", o.scenario.unit_serial.c_str(),
              o.scenario.rate_hz, o.speed);
  std::fflush(stdout);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  EmulatorLoop loop(o, unit, transmission, *transport, pty);
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  QObject::connect(&tick, &QTimer::timeout, &app, [&] {
    if (g_quit.load() || !loop.tick()) QCoreApplication::quit();
  });
  tick.start(2);
  const int rc = QCoreApplication::exec();
  transmission.finish();
  std::printf("rins-emulator: %llu samples produced, %llu sent intact, %llu frames\n",
              static_cast<unsigned long long>(unit.samples_produced()),
              static_cast<unsigned long long>(transmission.sent_intact()),
              static_cast<unsigned long long>(unit.frames_produced()));
  return rc;
}
