#include "rinscal/io/store/sample_store.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rinscal {

void SampleStore::push(const ImuSample& s) {
  const std::size_t n = size_.load(std::memory_order_relaxed);
  if (n >= kCapacity)
    throw std::length_error("sample store full (" + std::to_string(kCapacity) + " samples)");
  auto& chunk = chunks_[n / kChunk];
  if (!chunk) {
    // 4 MB chunks on 2 MB pages where Linux offers them (transparent huge
    // pages in madvise mode): with 4 kB pages the faults of a 30-minute
    // 1000 Hz log took a third of reading it. Not zeroed: every slot is
    // written before it is published.
    constexpr std::size_t kPage = std::size_t{2} << 20, kBytes = kChunk * sizeof(Stored);
    static_assert(kBytes % kPage == 0 && std::is_trivially_destructible_v<Stored>);
    void* p = std::aligned_alloc(kPage, kBytes);
    if (!p) throw std::bad_alloc();
#if defined(__linux__)
    madvise(p, kBytes, MADV_HUGEPAGE);  // advice only: without it the chunk works the same
#endif
    chunk.reset(std::uninitialized_default_construct_n(static_cast<Stored*>(p), kChunk) - kChunk);
  }
  if (s.has_temperature()) {
    std::atomic<float*>& t = temperatures_[n / kChunk];
    float* p = t.load(std::memory_order_relaxed);
    if (!p) {
      p = new float[kChunk];
      std::fill_n(p, kChunk, std::numeric_limits<float>::quiet_NaN());
      t.store(p, std::memory_order_release);
    }
    p[n % kChunk] = static_cast<float>(s.temperature_c);
  }
  chunk[n % kChunk] = {s.t_s, s.dtheta_rad, s.dv_m_s, static_cast<float>(s.outer_rad),
                       static_cast<float>(s.inner_rad)};
  size_.store(n + 1, std::memory_order_release);
}

SampleStore::~SampleStore() {
  for (std::atomic<float*>& t : temperatures_) delete[] t.load(std::memory_order_relaxed);
}

void SampleStore::Free::operator()(Stored* p) const { std::free(p); }

}  // namespace rinscal
