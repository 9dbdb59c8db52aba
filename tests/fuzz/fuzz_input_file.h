#pragma once
// The log readers take file names: each input is written to one file in
// /dev/shm (memory), named after the process so parallel fuzzers do not meet.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

inline std::string fuzz_input_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::string name = "/dev/shm/rinscal-fuzz-" + std::to_string(getpid()) + suffix;
  std::FILE* f = std::fopen(name.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return name;
}
