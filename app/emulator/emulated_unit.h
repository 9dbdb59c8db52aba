#pragma once
// The emulated RINS behind rins-emulator: the project's simulator driven by
// a gimbal trajectory that grows as commands arrive, speaking rinscal-link/1
// (docs/protocol.md). No I/O: the transport feeds received bytes in and takes
// the frames to send out, and calls advance() with the emulated time.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "rinscal/io/link/protocol.h"
#include "rinscal/simulation/simulator.h"

namespace rinscal::emulator {

struct Faults {
  double drop_probability = 0.0;     // a frame is not sent (its sequence number is used)
  double corrupt_probability = 0.0;  // one random byte of the frame is changed
  std::uint64_t seed = 1;
};

class EmulatedUnit {
 public:
  using Bytes = std::vector<std::uint8_t>;
  // Receives each frame to transmit and the sample it carries (null for
  // other frames); `intact` is false when fault injection damaged it.
  using Sink = std::function<void(const Bytes& frame, const ImuSample* sample, bool intact)>;

  EmulatedUnit(Scenario scenario, Faults faults, Sink sink);

  // A new client connection: drop partial input, keep the unit's state.
  void connection_opened();
  void receive(const std::uint8_t* data, std::size_t size);
  // Produces the samples due up to emulated time t_s (when streaming) and
  // executes the command queue at sample resolution.
  void advance(double t_s);
  void send_status();

  bool streaming() const { return streaming_; }
  bool stream_started() const { return stream_started_; }
  bool stopped_by_host() const { return stopped_by_host_; }
  double time_s() const { return sim_.time_s(); }
  const Scenario& scenario() const { return sim_.scenario(); }
  link::Identify identity() const;
  // Frames the sink received / samples produced.
  std::uint64_t frames_produced() const { return sequence_; }
  std::uint64_t samples_produced() const { return samples_; }
  std::uint64_t bytes_received() const { return bytes_received_; }

 private:
  struct Queued {
    link::GimbalCommand command;
  };
  void handle(const link::Frame& f);
  void emit(Bytes frame, const ImuSample* sample = nullptr);
  void ack(std::uint32_t id, link::AckState state, const std::string& reason = {});
  void run_queue();
  std::uint16_t status_bits() const;

  Simulator sim_;
  Faults faults_;
  Sink sink_;
  std::mt19937_64 fault_rng_;
  link::Parser parser_;
  std::uint32_t sequence_ = 0;
  std::uint64_t samples_ = 0, bytes_received_ = 0;
  bool streaming_ = false, stream_started_ = false, stopped_by_host_ = false;
  std::deque<link::GimbalCommand> queue_;
  std::optional<link::GimbalCommand> active_;
  double busy_until_s_ = 0.0;
};

}  // namespace rinscal::emulator
