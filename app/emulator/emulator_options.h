#pragma once
// rins-emulator's command line (--help; docs/protocol.md, The emulator),
// parsed and checked: a bad option exits with 2 and says which.

#include <QCoreApplication>
#include <QString>
#include <optional>
#include <string>

#include "emulated_unit.h"
#include "fault_schedule.h"

namespace rinscal::emulator {

struct EmulatorOptions {
  // --scenario or the embedded default, with --rate, --seed and --serial;
  // it streams until the host stops it.
  Scenario scenario;
  double speed = 1.0;  // emulated seconds per wall-clock second
  Faults faults;       // --drop, --corrupt, drawn from --seed
  std::optional<FaultWindow> disconnect, stall, hangup;
  bool pty = false;
  std::string pty_link;               // with --pty: kept a symbolic link to the current pseudo-terminal
  QString bind;                       // TCP: the address listened on
  quint16 port = 0;                   // 0: any free port
  std::string save_truth, save_sent;  // empty: not written
  bool once = false;                  // exit when the client disconnects after stopping the stream
  double idle_exit_s = 0.0;           // 0: never
};

EmulatorOptions parse_options(const QCoreApplication& app);

}  // namespace rinscal::emulator
