#pragma once
// Buffered output of the log writers (private to core): a writer appends its
// bytes to a string, which goes to the file in one fwrite when it is large
// and at the close, so a full disk is reported where it happened.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "rinscal/io/log/imu_log.h"

namespace rinscal::detail {

inline constexpr std::size_t kWriteChunk = std::size_t{1} << 18;  // bytes buffered before a write

inline std::FILE* create_file(const std::string& filename) {
  std::FILE* f = std::fopen(filename.c_str(), "wb");
  if (!f) throw LogError(filename + ": cannot create: " + std::strerror(errno));
  return f;
}

// Writes the buffer when it has reached kWriteChunk; LogError when the bytes do not reach the file.
inline void write_when_full(std::FILE* f, std::string& buffer, const std::string& filename) {
  if (buffer.size() < kWriteChunk) return;
  if (std::fwrite(buffer.data(), 1, buffer.size(), f) != buffer.size())
    throw LogError(filename + ": cannot write: " + std::strerror(errno));
  buffer.clear();
}

// Writes the rest and closes (f is then nullptr); LogError when the data did not reach the file.
inline void close_file(std::FILE*& f, std::string& buffer, const std::string& filename) {
  if (!f) return;
  const bool written = std::fwrite(buffer.data(), 1, buffer.size(), f) == buffer.size();
  buffer.clear();
  std::FILE* closing = f;
  f = nullptr;
  if (std::fclose(closing) != 0 || !written)
    throw LogError(filename + ": cannot write: " + std::strerror(errno));
}

// For a destructor: the same without reporting, as it cannot throw.
inline void close_file_quietly(std::FILE*& f, std::string& buffer) {
  if (!f) return;
  std::fwrite(buffer.data(), 1, buffer.size(), f);
  std::fclose(f);
  f = nullptr;
}

}  // namespace rinscal::detail
