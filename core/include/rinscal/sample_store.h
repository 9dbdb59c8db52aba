#pragma once
// Append-only storage of a session's samples. One writer (the recorder, or a
// file reader) appends while readers (the calibrator's passes) read what has
// been published: chunks are never moved, so there is no lock and no copy,
// and memory grows in 4.7 MB steps instead of doubling on reallocation.

#include <array>
#include <atomic>
#include <cstddef>
#include <memory>

#include "rinscal/imu.h"

namespace rinscal {

class SampleStore {
 public:
  static constexpr std::size_t kChunk = std::size_t{1} << 16;
  static constexpr std::size_t kMaxChunks = std::size_t{1} << 12;  // 268 M samples: 74 h at 1000 Hz
  static constexpr std::size_t kCapacity = kChunk * kMaxChunks;

  SampleStore() = default;
  SampleStore(const SampleStore&) = delete;
  SampleStore& operator=(const SampleStore&) = delete;

  // Writer only. Throws std::length_error beyond kCapacity.
  void push(const ImuSample& s);
  // Samples published so far; every index below is readable from any thread.
  std::size_t size() const { return size_.load(std::memory_order_acquire); }
  const ImuSample& operator[](std::size_t k) const { return chunks_[k / kChunk][k % kChunk]; }
  const ImuSample& back() const { return (*this)[size() - 1]; }

 private:
  std::array<std::unique_ptr<ImuSample[]>, kMaxChunks> chunks_;
  std::atomic<std::size_t> size_{0};
};

}  // namespace rinscal
