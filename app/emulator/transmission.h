#pragma once
// The unit's frames on their way to the client: to the transport while it is
// connected, held during a stall and sent when it ends. A sample counts as
// sent once its frame's bytes have left the transport's buffer for the
// operating system; a hang-up discards what is still buffered (a slow client
// leaves a backlog), and those were never sent. --save-sent records the
// samples sent intact.

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "emulated_unit.h"
#include "rinscal/io/log/native_log.h"
#include "transport/transport.h"

namespace rinscal::emulator {

class Transmission {
 public:
  // sent: where the samples sent intact go (--save-sent), or nullptr.
  explicit Transmission(std::unique_ptr<NativeLogWriter> sent);
  void set_transport(Transport* transport) { transport_ = transport; }

  // The unit's sink (EmulatedUnit::Sink).
  void send(const EmulatedUnit::Bytes& frame, const ImuSample* sample, bool intact);
  // A stall: frames are held from now on, and sent, in order, by release().
  void hold() { held_ = true; }
  void release();

  // Counts the samples whose frames the transport has written since; with
  // discard_buffered, those still in its buffer are given up (a hang-up).
  void settle(bool discard_buffered);
  // Flushes --save-sent to the disk.
  void sync_sent();
  // The last settle, and --save-sent closed.
  void finish();
  std::uint64_t sent_intact() const { return sent_intact_; }

 private:
  void transmit(const EmulatedUnit::Bytes& frame, const ImuSample* sample, bool intact);

  std::unique_ptr<NativeLogWriter> sent_;
  Transport* transport_ = nullptr;
  bool held_ = false;
  std::vector<std::pair<EmulatedUnit::Bytes, std::optional<ImuSample>>> backlog_;  // while held
  std::uint64_t sent_intact_ = 0;
  std::uint64_t handed_ = 0;  // bytes given to the transport
  // The samples not yet written: the end of each one's frame in handed_, and the sample.
  std::deque<std::pair<std::uint64_t, ImuSample>> unsent_;
};

}  // namespace rinscal::emulator
