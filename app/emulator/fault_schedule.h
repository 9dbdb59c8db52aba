#pragma once
// The timed faults of rins-emulator (--disconnect-at, --stall-at,
// --hangup-at) on the emulated clock: what happens to the link when. The
// emulator acts on the events; the schedule only says which are due.

#include <optional>
#include <string>
#include <vector>

namespace rinscal::emulator {

// A fault from emulated time at_s, for for_s seconds.
struct FaultWindow {
  double at_s = 0.0;
  double for_s = 0.0;
};

// An option's "T" or "T:S" (emulated seconds; S default_for_s when not
// given); std::invalid_argument naming the option for anything else.
FaultWindow parse_fault_window(const std::string& text, double default_for_s, const std::string& option);

class FaultSchedule {
 public:
  // In the order the emulator acts on those due at once.
  enum class Event {
    LinkDown,      // --disconnect-at T:S: the client dropped (TCP) or the pty silent, for S
    LinkUp,        // ... and back
    PtyClosed,     // --hangup-at T:S: the pseudo-terminal closed
    PtyReopened,   // ... and a new one opened after S (never for S = 0: closed for good)
    StallStarted,  // --stall-at T:S: transmission held for S
    StallEnded,    // ... and the backlog sent
  };

  FaultSchedule(std::optional<FaultWindow> disconnect, std::optional<FaultWindow> stall,
                std::optional<FaultWindow> hangup);

  // The events due once the emulated clock has reached t_s (not less than
  // at the call before): each fault starts once, when the clock first
  // reaches its time, and ends once, when it reaches its end; a clock that
  // jumps past both gets both.
  std::vector<Event> advance(double t_s);

 private:
  struct Fault {
    FaultWindow window;
    Event start, end;
    bool ends;
    enum class Phase { Pending, Active, Over } phase = Phase::Pending;
  };
  std::vector<Fault> faults_;  // in Event order
};

}  // namespace rinscal::emulator
