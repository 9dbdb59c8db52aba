#pragma once
// Line-oriented logs (private to core): the bounded line reader and the field
// helpers that the IMU CSV reader and the import reader (import_reader.cpp) share.

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

#include "rinscal/io/log/imu_log.h"

namespace rinscal::detail {

inline constexpr std::size_t kMaxLine = std::size_t{1} << 20;  // 1 MiB: a data row is ~200 bytes
inline constexpr std::size_t kLineChunk = std::size_t{1} << 18;

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

inline std::string quoted(std::string_view s) {
  // Long garbage is cut so that the message stays one readable line.
  const std::size_t n = std::min<std::size_t>(s.size(), 40);
  return "\"" + std::string(s.substr(0, n)) + (n < s.size() ? "...\"" : "\"");
}

// Reads lines through a fixed-size buffer so that a file without line breaks
// is refused at 1 MiB instead of being read into memory. `what` names the
// expected content in that refusal ("a rinscal-imu-csv file").
class LineReader {
 public:
  LineReader(const std::string& filename, const char* what)
      : name_(filename), what_(what), file_(std::fopen(filename.c_str(), "rb")) {
    if (!file_) throw LogError(filename + ": cannot open: " + std::strerror(errno));
  }
  ~LineReader() { std::fclose(file_); }
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // The next line without its terminator, valid until the next call; false at the end.
  bool next(std::string_view& line) {
    for (;;) {
      const std::size_t nl = buf_.find('\n', scan_);
      if (nl != std::string::npos) return take(nl, nl + 1, line);
      scan_ = buf_.size();
      if (scan_ - pos_ > kMaxLine) too_long();
      if (eof_) return pos_ < buf_.size() && take(buf_.size(), buf_.size(), line);
      buf_.erase(0, pos_);
      scan_ -= pos_;
      pos_ = 0;
      const std::size_t old = buf_.size();
      buf_.resize(old + kLineChunk);
      const std::size_t got = std::fread(&buf_[old], 1, kLineChunk, file_);
      buf_.resize(old + got);
      if (got < kLineChunk) {
        if (std::ferror(file_)) throw LogError(name_ + ": read error: " + std::strerror(errno));
        eof_ = true;
      }
    }
  }

  const std::string& filename() const { return name_; }
  std::size_t line() const { return line_; }
  [[noreturn]] void error(std::size_t line, const std::string& msg) const {
    throw LogError(name_ + ":" + std::to_string(line) + ": " + msg);
  }

 private:
  [[noreturn]] void too_long() const {
    error(line_ + 1, std::string("line longer than 1 MiB (not ") + what_ + "?)");
  }
  bool take(std::size_t end, std::size_t next, std::string_view& line) {
    // The scan above stops within a chunk past 1 MiB; this makes the limit exact.
    if (end - pos_ > kMaxLine) too_long();
    line = std::string_view(buf_).substr(pos_, end - pos_);
    pos_ = scan_ = next;
    ++line_;
    return true;
  }

  std::string name_;
  const char* what_;
  std::FILE* file_;
  std::string buf_;
  std::size_t pos_ = 0, scan_ = 0, line_ = 0;
  bool eof_ = false;
};

}  // namespace rinscal::detail
