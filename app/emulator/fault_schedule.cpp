#include "fault_schedule.h"

#include <charconv>
#include <stdexcept>

namespace rinscal::emulator {
namespace {

// A number of seconds and nothing else but white space around it. from_chars
// reads it whatever the locale (QCoreApplication sets the user's, whose
// decimal comma strtod would expect).
bool seconds(const std::string& text, double* out) {
  const std::size_t first = text.find_first_not_of(" \t"), last = text.find_last_not_of(" \t");
  if (first == std::string::npos) return false;
  const char *begin = text.data() + first, *end = text.data() + last + 1;
  const std::from_chars_result r = std::from_chars(begin, end, *out);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

FaultWindow parse_fault_window(const std::string& text, double default_for_s, const std::string& option) {
  const std::size_t colon = text.find(':');
  FaultWindow w{0.0, default_for_s};
  const bool ok = seconds(text.substr(0, colon), &w.at_s) &&
                  (colon == std::string::npos || seconds(text.substr(colon + 1), &w.for_s));
  if (!ok || w.at_s < 0.0 || w.for_s < 0.0)
    throw std::invalid_argument(option + ": expected T or T:S (seconds), got \"" + text + "\"");
  return w;
}

FaultSchedule::FaultSchedule(std::optional<FaultWindow> disconnect, std::optional<FaultWindow> stall,
                             std::optional<FaultWindow> hangup) {
  if (disconnect) faults_.push_back({*disconnect, Event::LinkDown, Event::LinkUp, true});
  if (hangup) faults_.push_back({*hangup, Event::PtyClosed, Event::PtyReopened, hangup->for_s > 0.0});
  if (stall) faults_.push_back({*stall, Event::StallStarted, Event::StallEnded, true});
}

std::vector<FaultSchedule::Event> FaultSchedule::advance(double t_s) {
  std::vector<Event> due;
  for (Fault& f : faults_) {
    if (f.phase == Fault::Phase::Pending && t_s >= f.window.at_s) {
      f.phase = Fault::Phase::Active;
      due.push_back(f.start);
    }
    if (f.phase == Fault::Phase::Active && f.ends && t_s >= f.window.at_s + f.window.for_s) {
      f.phase = Fault::Phase::Over;
      due.push_back(f.end);
    }
  }
  return due;
}

}  // namespace rinscal::emulator
