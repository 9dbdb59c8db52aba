#pragma once
// Append-only storage of a session's samples. One writer (the recorder, or a
// file reader) appends while readers (the calibrator's passes) read what has
// been published: chunks are never moved, so there is no lock and no copy,
// and memory grows in 4.2 MB steps instead of doubling on reallocation.
// The gimbal encoder angles are kept as float: 64 bytes a sample instead of
// 72 (a 30-minute 1000 Hz session in 115 MB), at a resolution of 2.4e-7 rad
// (0.05 arcsec) at +-pi, far finer than an encoder's; the increments and the
// time stay double. The temperature, when the source has one, is a float
// in a parallel chunk allocated only for chunks with a reading (0.25 MB
// each, 4 bytes a sample): a log without temperature stays at 64 bytes a
// sample and reads as it did, one pointer test more per sample.

#include <array>
#include <atomic>
#include <cstddef>
#include <future>
#include <memory>

#include "rinscal/nav/imu.h"

namespace rinscal {

class SampleStore {
 public:
  static constexpr std::size_t kChunk = std::size_t{1} << 16;
  static constexpr std::size_t kMaxChunks = std::size_t{1} << 12;  // 268 M samples: 74 h at 1000 Hz
  static constexpr std::size_t kCapacity = kChunk * kMaxChunks;

  SampleStore() = default;
  ~SampleStore();
  SampleStore(const SampleStore&) = delete;
  SampleStore& operator=(const SampleStore&) = delete;

  // Writer only. Throws std::length_error beyond kCapacity.
  void push(const ImuSample& s);
  // Samples published so far; every index below is readable from any thread.
  std::size_t size() const { return size_.load(std::memory_order_acquire); }
  ImuSample operator[](std::size_t k) const {
    const Stored& s = chunks_[k / kChunk][k % kChunk];
    ImuSample out;
    out.t_s = s.t_s;
    out.dtheta_rad = s.dtheta_rad;
    out.dv_m_s = s.dv_m_s;
    out.outer_rad = s.outer_rad;  // NaN (no encoder) stays NaN
    out.inner_rad = s.inner_rad;
    // Acquire: a chunk allocated after sample k was published holds NaN at k,
    // so either pointer gives the same value.
    if (const float* t = temperatures_[k / kChunk].load(std::memory_order_acquire))
      out.temperature_c = t[k % kChunk];
    return out;
  }
  ImuSample back() const { return (*this)[size() - 1]; }

 private:
  struct Stored {
    double t_s;
    Vec3 dtheta_rad;
    Vec3 dv_m_s;
    float outer_rad, inner_rad;
  };
  struct Free {
    void operator()(Stored* p) const;
  };
  static constexpr std::size_t kChunkBytes = kChunk * sizeof(Stored);
  void allocate(std::size_t chunk);
  // Allocates `chunk` and maps its pages in on another thread (Linux).
  void prepare_next(std::size_t chunk);
  std::future<void> populating_;  // the last chunk's mapping in
  std::array<std::unique_ptr<Stored[], Free>, kMaxChunks> chunks_;
  // Owned (freed by the destructor); atomic because a chunk's temperatures
  // may be allocated in its middle, while readers read its first samples.
  std::array<std::atomic<float*>, kMaxChunks> temperatures_{};
  std::atomic<std::size_t> size_{0};
};

}  // namespace rinscal
