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
  // The faults fall on the samples' time, not the wall clock's, which a
  // loaded machine runs ahead of the unit: a fault at T acts after the
  // sample nearest T and before the next. (The half and three quarter
  // intervals keep that so whatever the rounding of the sample times; a cap
  // at T itself could stop the unit one rounding short of it for good.)
  const double dt = 1.0 / unit_.scenario().rate_hz;
  for (const FaultSchedule::Event e : schedule_.advance(unit_.time_s() + 0.5 * dt)) act(e);
  // Samples up to the clock, at most 0.25 emulated s per tick so that
  // received commands are taken up promptly, and none past the next fault.
  const double t = options_.speed * static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
  unit_.advance(std::min({t, unit_.time_s() + 0.25, schedule_.next_s() + 0.75 * dt}));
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
      // What the client can have had: the samples written to the pseudo-terminal,
      // not those still queued for a slow reader, which the hang-up discards.
      transmission_.settle(true);
      pty_->hang_up();
      std::printf("rins-emulator: pty closed at t = %.3f s%s (last sample written)\n",
                  transmission_.last_sent_s(), options_.hangup->for_s > 0.0 ? "" : " for good");
      std::fflush(stdout);
      return;
    case Event::PtyReopened:
      pty_->reopen();
      // The next sample produced is the first the new pseudo-terminal carries.
      std::printf("rins-emulator: pty %s reopened at t = %.3f s (last sample produced)\n",
                  pty_->path().c_str(), unit_.time_s());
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
