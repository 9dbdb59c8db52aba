#pragma once
// What rins-emulator does on every tick of its timer: the emulated clock,
// which starts with the first stream start and runs at --speed times wall
// time from then on, also while the client is away; the fault schedule acted
// on; the unit advanced to the clock; its status twice a second; --save-sent
// synced every second and when the host stops the stream; --idle-exit.

#include <QElapsedTimer>
#include <cstdint>

#include "emulated_unit.h"
#include "emulator_options.h"
#include "fault_schedule.h"
#include "transmission.h"
#include "transport/pty_transport.h"
#include "transport/transport.h"

namespace rinscal::emulator {

class EmulatorLoop {
 public:
  // pty: the transport when it is a pseudo-terminal (--hangup-at), else nullptr.
  EmulatorLoop(const EmulatorOptions& options, EmulatedUnit& unit, Transmission& transmission,
               Transport& transport, PtyTransport* pty);
  // False when the emulator is to exit (--idle-exit).
  bool tick();

 private:
  void act(FaultSchedule::Event event);

  const EmulatorOptions& options_;
  EmulatedUnit& unit_;
  Transmission& transmission_;
  Transport& transport_;
  PtyTransport* pty_;
  FaultSchedule schedule_;
  QElapsedTimer wall_, status_wall_, sync_wall_, idle_wall_;
  std::uint64_t rx_seen_ = 0;
  bool clock_running_ = false;
  bool stop_synced_ = false;  // --save-sent synced since the host stopped the stream
};

}  // namespace rinscal::emulator
