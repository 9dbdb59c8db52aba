#include "rinscal/io/store/sample_store.h"

#include <algorithm>
#include <cstdlib>
#include <future>
#include <limits>
#include <memory>
#include <stdexcept>
#include <type_traits>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace rinscal {

namespace {
constexpr std::size_t kPage = std::size_t{2} << 20;
}

void SampleStore::allocate(std::size_t c) {
  // 4 MB chunks on 2 MB pages where Linux offers them (transparent huge
  // pages in madvise mode): with 4 kB pages the faults of a 30-minute
  // 1000 Hz log took a third of reading it. Not zeroed: every slot is
  // written before it is published.
  static_assert(kChunkBytes % kPage == 0 && std::is_trivially_destructible_v<Stored>);
  void* p = std::aligned_alloc(kPage, kChunkBytes);
  if (!p) throw std::bad_alloc();
#if defined(__linux__)
  madvise(p, kChunkBytes, MADV_HUGEPAGE);  // advice only: without it the chunk works the same
#endif
  chunks_[c].reset(std::uninitialized_default_construct_n(static_cast<Stored*>(p), kChunk) - kChunk);
}

void SampleStore::prepare_next(std::size_t c) {
  if (c >= kMaxChunks) return;
  allocate(c);
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  // The kernel zeroes each page it maps in, and the first write of a page
  // waits for that: about half of reading a 1000 Hz log on a virtual machine.
  // The next chunk's pages are mapped in on another thread meanwhile (the
  // second core is idle while a log is read). Populating writes no data, so
  // it races with nothing; a kernel without it (before 5.14) refuses the
  // advice, and the writer's faults map the pages as before.
  if (populating_.valid()) populating_.wait();
  void* p = chunks_[c].get();
  populating_ = std::async(std::launch::async, [p] { madvise(p, kChunkBytes, MADV_POPULATE_WRITE); });
#endif
}

void SampleStore::push(const ImuSample& s) {
  const std::size_t n = size_.load(std::memory_order_relaxed);
  if (n >= kCapacity)
    throw std::length_error("sample store full (" + std::to_string(kCapacity) + " samples)");
  auto& chunk = chunks_[n / kChunk];
  if (!chunk) allocate(n / kChunk);
  // From the second chunk on (a store that needs more than one), the one
  // after is made ready ahead.
  if (n % kChunk == 0 && n > 0) prepare_next(n / kChunk + 1);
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
  if (populating_.valid()) populating_.wait();
  for (std::atomic<float*>& t : temperatures_) delete[] t.load(std::memory_order_relaxed);
}

void SampleStore::Free::operator()(Stored* p) const { std::free(p); }

}  // namespace rinscal
