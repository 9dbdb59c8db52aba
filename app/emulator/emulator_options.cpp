#include "emulator_options.h"

#include <QCommandLineParser>
#include <stdexcept>

#include "die.h"
#include "rinscal/simulation/scenario.h"
#include "rinscal/simulation/simulated_session.h"

namespace rinscal::emulator {

EmulatorOptions parse_options(const QCoreApplication& app) {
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
  auto window = [&](const QCommandLineOption& o, double default_for_s) -> std::optional<FaultWindow> {
    if (!p.isSet(o)) return std::nullopt;
    try {
      return parse_fault_window(p.value(o).toStdString(), default_for_s,
                                "--" + o.names().constFirst().toStdString());
    } catch (const std::invalid_argument& e) {
      die(e.what());
    }
  };

  EmulatorOptions e;
  try {
    e.scenario =
        p.isSet(scenarioFile) ? load_scenario(p.value(scenarioFile).toStdString()) : default_scenario();
  } catch (const std::exception& error) {
    die(error.what());
  }
  e.scenario.rate_hz = number(rate, 10.0, 10000.0, e.scenario.rate_hz);
  const auto base_seed = static_cast<std::uint64_t>(number(seed, 0.0, 1e15, 1.0));
  if (p.isSet(seed)) e.scenario.seeds = seeds_from_base(base_seed);
  if (p.isSet(serial)) e.scenario.unit_serial = p.value(serial).toStdString();
  e.scenario.duration_s = 1e7;  // streams until stopped
  e.speed = number(speed, 0.01, 10000.0, 1.0);
  e.faults.drop_probability = number(drop, 0.0, 1.0, 0.0);
  e.faults.corrupt_probability = number(corrupt, 0.0, 1.0, 0.0);
  e.faults.seed = 0x9E3779B97F4A7C15ull ^ base_seed;
  e.disconnect = window(disconnectAt, 2.0);
  e.stall = window(stallAt, 1.0);
  e.hangup = window(hangupAt, 0.0);
  e.pty = p.isSet(pty);
  e.pty_link = p.value(ptyLink).toStdString();
  if ((e.hangup || p.isSet(ptyLink)) && !e.pty) die("--hangup-at and --pty-link go with --pty");
  e.bind = p.isSet(bind) ? p.value(bind) : QStringLiteral("127.0.0.1");
  if (!e.pty) e.port = static_cast<quint16>(number(port, 0.0, 65535.0, 0.0));
  e.save_truth = p.value(saveTruth).toStdString();
  e.save_sent = p.value(saveSent).toStdString();
  e.once = p.isSet(once);
  e.idle_exit_s = number(idleExit, 0.0, 1e6, 0.0);
  return e;
}

}  // namespace rinscal::emulator
