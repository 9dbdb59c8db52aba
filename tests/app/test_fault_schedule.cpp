// The emulator's timed faults (app/emulator/fault_schedule.h): the options'
// "T[:S]" and which fault fires at which emulated time, on a clock sampled
// as the emulator's tick samples it.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fault_schedule.h"

namespace rinscal::emulator {
namespace {

using Event = FaultSchedule::Event;
using Fired = std::vector<std::pair<Event, double>>;

// Every event with the clock time at which it came due, the clock read at
// rate_hz from 0 to end_s (exact multiples: sample i at i / rate_hz).
Fired run(FaultSchedule schedule, double end_s, double rate_hz) {
  Fired fired;
  for (long i = 0; static_cast<double>(i) <= end_s * rate_hz; ++i) {
    const double t = static_cast<double>(i) / rate_hz;
    for (const Event e : schedule.advance(t)) fired.emplace_back(e, t);
  }
  return fired;
}

TEST(FaultWindow, ParsesTimeAndDuration) {
  const FaultWindow w = parse_fault_window("900:3", 2.0, "--disconnect-at");
  EXPECT_EQ(w.at_s, 900.0);
  EXPECT_EQ(w.for_s, 3.0);
  const FaultWindow fractional = parse_fault_window(" 12.5:0.25 ", 2.0, "--stall-at");
  EXPECT_EQ(fractional.at_s, 12.5);
  EXPECT_EQ(fractional.for_s, 0.25);
}

TEST(FaultWindow, DurationDefaultsWhenOnlyTheTimeIsGiven) {
  const FaultWindow w = parse_fault_window("900", 2.0, "--disconnect-at");
  EXPECT_EQ(w.at_s, 900.0);
  EXPECT_EQ(w.for_s, 2.0);
}

TEST(FaultWindow, RefusesWhatIsNotTOrTS) {
  for (const char* bad : {"", "x", "900:", ":3", "1:2:3", "-1", "5:-1", "5s", "5,5"}) {
    try {
      parse_fault_window(bad, 1.0, "--stall-at");
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("--stall-at: expected T or T:S (seconds), got \"") + bad + "\"");
    }
  }
}

TEST(FaultSchedule, NoOptionsNoFaults) {
  EXPECT_TRUE(run(FaultSchedule(std::nullopt, std::nullopt, std::nullopt), 2000.0, 10.0).empty());
}

// The device test's options: --disconnect-at 900:3 --stall-at 1200:30, at 200 Hz.
TEST(FaultSchedule, DisconnectAndStallFireOnceEachAtTheirTimes) {
  const FaultSchedule schedule(FaultWindow{900.0, 3.0}, FaultWindow{1200.0, 30.0}, std::nullopt);
  const Fired want = {{Event::LinkDown, 900.0},
                      {Event::LinkUp, 903.0},
                      {Event::StallStarted, 1200.0},
                      {Event::StallEnded, 1230.0}};
  EXPECT_EQ(run(schedule, 1800.0, 200.0), want);
}

TEST(FaultSchedule, HangupWithADurationReopens) {
  const FaultSchedule schedule(std::nullopt, std::nullopt, FaultWindow{600.0, 20.0});
  const Fired want = {{Event::PtyClosed, 600.0}, {Event::PtyReopened, 620.0}};
  EXPECT_EQ(run(schedule, 1800.0, 100.0), want);
}

TEST(FaultSchedule, HangupOfZeroSecondsIsForGood) {
  const FaultSchedule schedule(std::nullopt, std::nullopt, FaultWindow{300.0, 0.0});
  const Fired want = {{Event::PtyClosed, 300.0}};
  EXPECT_EQ(run(schedule, 1800.0, 100.0), want);
}

// Between two readings of the clock a fault may begin and end: both fire at
// the later reading, the start first, and the faults in the emulator's order.
TEST(FaultSchedule, AClockThatJumpsGetsEveryEventDueInOrder) {
  FaultSchedule schedule(FaultWindow{10.0, 2.0}, FaultWindow{11.0, 0.0}, FaultWindow{10.5, 1.0});
  EXPECT_TRUE(schedule.advance(9.99).empty());
  const std::vector<Event> want = {Event::LinkDown,    Event::LinkUp,       Event::PtyClosed,
                                   Event::PtyReopened, Event::StallStarted, Event::StallEnded};
  EXPECT_EQ(schedule.advance(20.0), want);
  EXPECT_TRUE(schedule.advance(30.0).empty());
}

TEST(FaultSchedule, AFaultInProgressEndsOnlyAtItsEnd) {
  FaultSchedule schedule(FaultWindow{5.0, 2.0}, std::nullopt, std::nullopt);
  EXPECT_EQ(schedule.advance(5.0), std::vector<Event>{Event::LinkDown});
  EXPECT_TRUE(schedule.advance(6.999).empty());
  EXPECT_EQ(schedule.advance(7.0), std::vector<Event>{Event::LinkUp});
  EXPECT_TRUE(schedule.advance(100.0).empty());
}

}  // namespace
}  // namespace rinscal::emulator
