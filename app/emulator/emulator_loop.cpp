#include "emulator_loop.h"

#include <algorithm>
#include <cstdio>

namespace rinscal::emulator {

EmulatorLoop::EmulatorLoop(const EmulatorOptions& options, EmulatedUnit& unit, Transmission& transmission,
                           Transport& transport, PtyTransport* pty)
    : options_(options),
      unit_(unit),
      transmission_(transmission),
      transport_(transport),
      pty_(pty),
      schedule_(options.disconnect, options.stall, options.hangup) {
  idle_wall_.start();
  status_wall_.start();
  sync_wall_.start();
}

bool EmulatorLoop::tick() {
  if (unit_.bytes_received() != rx_seen_) {
    rx_seen_ = unit_.bytes_received();
    idle_wall_.restart();
  } else if (options_.idle_exit_s > 0.0 &&
             static_cast<double>(idle_wall_.elapsed()) > 1000.0 * options_.idle_exit_s) {
    std::printf("rins-emulator: nothing received for %g s, exiting\n", options_.idle_exit_s);
    return false;
  }
  if (!clock_running_ && unit_.stream_started()) {
    clock_running_ = true;
    wall_.start();
  }
  if (!clock_running_) return true;
  const double t = options_.speed * static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
  for (const FaultSchedule::Event e : schedule_.advance(t)) act(e);
  // Samples up to t, at most 0.25 emulated s per tick so that received
  // commands are taken up promptly.
  unit_.advance(std::min(t, unit_.time_s() + 0.25));
  if (status_wall_.elapsed() >= 500) {
    status_wall_.restart();
    unit_.send_status();
  }
  transmission_.settle(false);
  if (sync_wall_.elapsed() >= 1000 || (unit_.stopped_by_host() && !stop_synced_)) {
    sync_wall_.restart();
    stop_synced_ = unit_.stopped_by_host();
    transmission_.sync_sent();
  }
  return true;
}

void EmulatorLoop::act(FaultSchedule::Event event) {
  using Event = FaultSchedule::Event;
  switch (event) {
    case Event::LinkDown:
      std::printf("rins-emulator: link down at t = %.3f s until %.3f s\n", unit_.time_s(),
                  options_.disconnect->at_s + options_.disconnect->for_s);
      std::fflush(stdout);
      transport_.disconnect_for_outage();
      return;
    case Event::LinkUp:
      transport_.end_outage();
      return;
    case Event::PtyClosed:
      transmission_.settle(true);
      pty_->hang_up();
      std::printf("rins-emulator: pty closed at t = %.3f s%s\n", unit_.time_s(),
                  options_.hangup->for_s > 0.0 ? "" : " for good");
      std::fflush(stdout);
      return;
    case Event::PtyReopened:
      pty_->reopen();
      std::printf("rins-emulator: pty %s reopened at t = %.3f s\n", pty_->path().c_str(), unit_.time_s());
      std::fflush(stdout);
      return;
    case Event::StallStarted:
      transmission_.hold();
      return;
    case Event::StallEnded:
      transmission_.release();
      return;
  }
}

}  // namespace rinscal::emulator
