#include "transmission.h"

namespace rinscal::emulator {

Transmission::Transmission(std::unique_ptr<NativeLogWriter> sent) : sent_(std::move(sent)) {}

void Transmission::send(const EmulatedUnit::Bytes& frame, const ImuSample* sample, bool intact) {
  if (held_) {
    backlog_.emplace_back(frame, sample && intact ? std::optional(*sample) : std::nullopt);
    return;
  }
  transmit(frame, sample, intact);
}

void Transmission::release() {
  held_ = false;
  for (auto& [frame, sample] : backlog_) transmit(frame, sample ? &*sample : nullptr, sample.has_value());
  backlog_.clear();
}

void Transmission::transmit(const EmulatedUnit::Bytes& frame, const ImuSample* sample, bool intact) {
  if (!transport_ || !transport_->connected()) return;
  transport_->write(frame);
  handed_ += frame.size();
  if (sample && intact) unsent_.emplace_back(handed_, *sample);
}

void Transmission::settle(bool discard_buffered) {
  const std::uint64_t written = handed_ - static_cast<std::uint64_t>(transport_ ? transport_->backlog() : 0);
  for (; !unsent_.empty() && unsent_.front().first <= written; unsent_.pop_front()) {
    ++sent_intact_;
    if (sent_) sent_->append(unsent_.front().second);
  }
  if (discard_buffered) unsent_.clear();
}

void Transmission::sync_sent() {
  if (sent_) sent_->sync();
}

void Transmission::finish() {
  settle(true);
  if (sent_) sent_->close();
}

}  // namespace rinscal::emulator
