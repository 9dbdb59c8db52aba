#include "emulated_unit.h"

#include <cmath>

#include "rinscal/math/units.h"

namespace rinscal::emulator {

namespace {
// The unit's own rate for go-home moves.
constexpr double kHomeRateDegS = 20.0, kHomeAccelDegS2 = 20.0;

// The unit's temperature at t in the frames' 0.01 degC: the scenario's
// profile (that of its samples); a scenario without one gets a slow,
// deterministic drift, 25.00 degC + 0.5 degC per hour.
std::int16_t temperature_cdeg(const Scenario& scenario, double t_s) {
  return static_cast<std::int16_t>(scenario.temperature.known()
                                       ? std::lround(100.0 * scenario.temperature.temperature_c(t_s))
                                       : 2500 + std::lround(50.0 * t_s / 3600.0));
}
}  // namespace

EmulatedUnit::EmulatedUnit(Scenario scenario, Faults faults, Sink sink)
    : sim_([&] {
        // The unit only rotates when commanded: the path starts empty.
        scenario.path.steps.clear();
        return scenario;
      }()),
      faults_(faults),
      sink_(std::move(sink)),
      fault_rng_(faults.seed) {}

link::Identify EmulatedUnit::identity() const {
  const Scenario& sc = sim_.scenario();
  link::Identify id;
  id.serial = sc.unit_serial;
  id.model = "RINS-E dual-axis emulator";
  id.firmware = "rins-emulator 1";
  id.rate_hz = sc.rate_hz;
  id.raw_units = link::RawUnits::Increments;
  id.has_encoders = true;
  id.latitude_rad = sc.site.latitude_rad;
  id.longitude_rad = sc.site.longitude_rad;
  id.height_m = sc.site.height_m;
  id.gyro_arw_rad_sqrt_s = sc.sensors.gyro_arw_rad_sqrt_s;
  id.accel_vrw_m_s_sqrt_s = sc.sensors.accel_vrw_m_s_sqrt_s;
  id.gyro_quantum_rad = sc.sensors.gyro_quantum_rad;
  id.accel_quantum_m_s = sc.sensors.accel_quantum_m_s;
  return id;
}

void EmulatedUnit::connection_opened() { parser_.reset_stream(); }

void EmulatedUnit::receive(const std::uint8_t* data, std::size_t size) {
  bytes_received_ += size;
  parser_.feed(data, size);
  link::Frame f;
  while (parser_.next(f)) handle(f);
}

namespace {
// splitmix64: a counter-based generator, so that the fault of a sample depends
// only on the seed and the sample's index, not on what else was sent before.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double unit_interval(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }
}  // namespace

// Fault injection: samples by their index (reproducible whatever the timing
// of commands and heartbeats), other frames from their own generator.
void EmulatedUnit::emit(Bytes frame, const ImuSample* sample) {
  std::uint64_t r[4];
  if (sample) {
    const std::uint64_t key = mix(faults_.seed ^ mix(samples_));
    for (int i = 0; i < 4; ++i) r[i] = mix(key + static_cast<std::uint64_t>(i));
  } else {
    for (auto& x : r) x = fault_rng_();
  }
  const std::size_t where = static_cast<std::size_t>(r[2] % frame.size());
  const auto flip = static_cast<std::uint8_t>(1u + r[3] % 255u);
  if (unit_interval(r[0]) < faults_.drop_probability) return;
  bool intact = true;
  if (unit_interval(r[1]) < faults_.corrupt_probability) {
    frame[where] ^= flip;
    intact = false;
  }
  sink_(frame, sample, intact);
}

void EmulatedUnit::ack(std::uint32_t id, link::AckState state, const std::string& reason) {
  emit(link::encode(link::CommandAck{id, state, sim_.time_s(), reason}, sequence_++));
}

void EmulatedUnit::handle(const link::Frame& f) {
  using namespace link;
  switch (f.type) {
    case MessageType::Hello: {
      const auto h = decode_hello(f);
      if (!h) break;
      if (h->min_version > kProtocolVersion || h->max_version < kProtocolVersion) {
        emit(encode(Error{ErrorCode::UnsupportedVersion, "this unit speaks rinscal-link/1 only"},
                    sequence_++));
        break;
      }
      emit(encode(identity(), sequence_++));
      return;
    }
    case MessageType::Stream: {
      const auto s = decode_stream(f);
      if (!s) break;
      streaming_ = s->start;
      stream_started_ = stream_started_ || s->start;
      stopped_by_host_ = !s->start;
      send_status();
      return;
    }
    case MessageType::GimbalCommand: {
      const auto c = decode_command(f);
      if (!c) break;
      if (c->action == CommandAction::Stop) {
        for (const GimbalCommand& q : queue_) ack(q.id, AckState::Rejected, "cancelled by stop");
        queue_.clear();
        ack(c->id, AckState::Completed);
        return;
      }
      if (c->action == CommandAction::Rotate) {
        const GimbalLimits lim = default_gimbal_limits();
        const char* why = nullptr;
        if (!(std::abs(c->angle_deg) > 0.0)) why = "angle must not be zero";
        if (!(c->rate_deg_s > 0.0 && c->rate_deg_s <= lim.max_rate_deg_s)) why = "rate out of range";
        if (!(c->accel_deg_s2 > 0.0 && c->accel_deg_s2 <= lim.max_accel_deg_s2))
          why = "acceleration out of range";
        if (why) {
          ack(c->id, AckState::Rejected, why);
          return;
        }
      }
      queue_.push_back(*c);
      ack(c->id, AckState::Accepted);
      run_queue();
      return;
    }
    case MessageType::Status:
      return;  // the host's keep-alive
    default:
      break;
  }
  emit(encode(Error{ErrorCode::BadMessage, std::string("unexpected or malformed ") + to_string(f.type)},
              sequence_++));
}

std::uint16_t EmulatedUnit::status_bits() const {
  std::uint16_t b = 0;
  if (active_) b |= link::kStatusMoving;
  if (active_ && active_->action == link::CommandAction::Home) b |= link::kStatusHoming;
  if (!queue_.empty()) b |= link::kStatusQueued;
  if (streaming_) b |= link::kStatusStreaming;
  return b;
}

// Starts queued commands at the current sample time once the gimbal is idle:
// commands execute one after the other, each from when it can start.
void EmulatedUnit::run_queue() {
  const double now = sim_.time_s();
  if (active_ && now >= busy_until_s_) {
    ack(active_->id, link::AckState::Completed);
    active_.reset();
  }
  while (!active_ && !queue_.empty()) {
    link::GimbalCommand c = queue_.front();
    queue_.pop_front();
    std::vector<RotationStep> steps;
    if (c.action == link::CommandAction::Rotate) {
      steps.push_back({now, c.axis, c.angle_deg, c.rate_deg_s, c.accel_deg_s2});
    } else {  // Home: outer, then inner, back to 0
      const GimbalMotion m = sim_.gimbal().at(now);
      double t = now;
      for (auto [axis, angle] : {std::pair{GimbalAxis::Outer, m.outer.angle_rad},
                                 std::pair{GimbalAxis::Inner, m.inner.angle_rad}}) {
        const double deg = -angle / units::deg(1.0);
        if (std::abs(deg) < 1e-9) continue;
        steps.push_back({t, axis, deg, kHomeRateDegS, kHomeAccelDegS2});
        t += step_duration_s(steps.back());
      }
    }
    double end = now;
    bool ok = true;
    for (const RotationStep& s : steps) {
      ok = ok && sim_.append_step(s);
      end = s.start_s + step_duration_s(s);
    }
    ack(c.id, ok ? link::AckState::Started : link::AckState::Rejected, ok ? "" : "could not schedule");
    if (ok && !steps.empty()) {
      active_ = c;
      busy_until_s_ = end;
    } else if (ok) {
      ack(c.id, link::AckState::Completed);
    }
  }
}

void EmulatedUnit::advance(double t_s) {
  if (!streaming_) return;
  const double dt = 1.0 / sim_.scenario().rate_hz;
  link::Sample s;
  while (sim_.time_s() + dt <= t_s) {
    run_queue();
    if (!sim_.next(s.sample)) {
      streaming_ = false;
      return;
    }
    s.index = static_cast<std::uint32_t>(samples_++);
    s.status = status_bits();
    s.temperature_cdeg = temperature_cdeg(sim_.scenario(), s.sample.t_s);
    s.sample.temperature_c = s.temperature_cdeg / 100.0;  // for --save-sent, as a recorder keeps it
    emit(link::encode(s, sequence_++), &s.sample);
  }
  run_queue();
}

void EmulatedUnit::send_status() {
  const GimbalMotion m = sim_.gimbal().at(sim_.time_s());
  emit(link::encode(link::Status{sim_.time_s(), status_bits(), m.outer.angle_rad, m.inner.angle_rad,
                                 temperature_cdeg(sim_.scenario(), sim_.time_s()), sequence_},
                    sequence_++));
}

}  // namespace rinscal::emulator
