#include "rinscal/io/sample_store.h"

#include <stdexcept>

namespace rinscal {

void SampleStore::push(const ImuSample& s) {
  const std::size_t n = size_.load(std::memory_order_relaxed);
  if (n >= kCapacity)
    throw std::length_error("sample store full (" + std::to_string(kCapacity) + " samples)");
  auto& chunk = chunks_[n / kChunk];
  // Not value-initialised: every slot is written before it is published,
  // and zeroing 4 MB per chunk was a tenth of reading a log.
  if (!chunk) chunk.reset(new Stored[kChunk]);
  chunk[n % kChunk] = {s.t_s, s.dtheta_rad, s.dv_m_s, static_cast<float>(s.outer_rad),
                       static_cast<float>(s.inner_rad)};
  size_.store(n + 1, std::memory_order_release);
}

}  // namespace rinscal
