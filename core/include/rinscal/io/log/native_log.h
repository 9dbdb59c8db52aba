#pragma once
// The native recording format .rlog (byte layout in docs/formats.md): a
// checksummed header, then append-only checksummed blocks of samples, so that
// a crash loses at most the block being written and a damaged block costs
// only itself.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "rinscal/io/log/imu_log.h"

namespace rinscal {

inline constexpr char kNativeLogMagic[8] = {'R', 'I', 'N', 'S', 'L', 'O', 'G', '\0'};
// Version 2 adds the optional temperature column; version 1 files still read.
inline constexpr std::uint16_t kNativeLogVersion = 2;
// Limits a reader enforces before allocating anything: a header or block
// declaring more is damaged, not big.
inline constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;
inline constexpr std::uint32_t kMaxBlockSamples = 1u << 16;

// Bytes a reader could not use: [offset, offset + length).
struct SkippedRange {
  std::uint64_t offset = 0;
  std::uint64_t length = 0;
  // Samples lost: the counts declared by the block headers in the range, or,
  // when no plausible block header was there, an estimate from its length.
  std::size_t samples = 0;
  bool samples_estimated = false;
  std::string reason;  // of the first bad block, e.g. "checksum mismatch"
};

struct RecoveryReport {
  std::vector<SkippedRange> skipped;
  std::size_t blocks = 0;       // valid blocks read
  std::size_t samples = 0;      // samples in them
  std::uint64_t valid_end = 0;  // byte after the last valid block
  std::uint64_t file_size = 0;  // when reading started
  bool clean() const { return skipped.empty(); }
};

// Streams a log block by block; a 30-minute 1000 Hz log never has to be in
// memory for it. Damaged or incomplete blocks are skipped: the reader scans
// forward for the next block magic and records what it skipped.
class NativeLogReader {
 public:
  // Opens the file and checks the header; throws LogError ("FILE: byte N: ...").
  explicit NativeLogReader(const std::string& filename);
  ~NativeLogReader();
  NativeLogReader(const NativeLogReader&) = delete;
  NativeLogReader& operator=(const NativeLogReader&) = delete;

  const LogHeader& header() const { return header_; }
  // The samples of the next valid block (replacing the contents of `samples`);
  // false when the file has no more.
  bool next_block(std::vector<ImuSample>& samples);
  const RecoveryReport& report() const { return report_; }
  std::uint32_t max_block_samples() const { return max_block_samples_; }

 private:
  void read_header();
  enum class BlockStatus { Valid, Bad };
  BlockStatus try_block(std::uint64_t offset, std::vector<ImuSample>& samples, std::uint32_t& count,
                        std::string& reason);
  std::uint64_t find_block_magic(std::uint64_t from);
  bool read_at(std::uint64_t offset, void* data, std::size_t size);
  [[noreturn]] void fail(std::uint64_t offset, const std::string& msg) const;

  std::string filename_;
  std::FILE* file_ = nullptr;
  LogHeader header_;
  std::uint32_t max_block_samples_ = 0;
  std::size_t doubles_per_sample_ = 0;
  std::uint64_t pos_ = 0;
  std::vector<unsigned char> buffer_;
  RecoveryReport report_;
};

// Reads every valid block (through LogReader). Skipped ranges go to
// ImuLog::warnings (with their offsets and sample counts) and, in full, to
// *report when given.
ImuLog read_native_log(const std::string& filename, RecoveryReport* report = nullptr);

// Writes the log in one go (blocks of block_samples), synced to disk.
void write_native_log(const ImuLog& log, const std::string& filename, std::size_t block_samples = 1000);

// Append-only writer for a recorder: append() buffers, every block_samples
// samples a block goes to the file in one write, flush() writes a partial
// block, sync() also fsyncs (a recorder calls it about once a second).
class NativeLogWriter {
 public:
  // Creates (truncates) the file and writes the header, synced to disk.
  NativeLogWriter(const std::string& filename, const LogHeader& header, std::size_t block_samples = 1000);
  // Continues an existing log after its last valid block, cutting off a torn
  // tail left by a crash; what was cut is in *report.
  static NativeLogWriter append_to(const std::string& filename, std::size_t block_samples = 1000,
                                   RecoveryReport* report = nullptr);
  ~NativeLogWriter();  // flushes and closes; errors are lost, call close() to see them
  NativeLogWriter(NativeLogWriter&& other) noexcept;
  NativeLogWriter(const NativeLogWriter&) = delete;
  NativeLogWriter& operator=(const NativeLogWriter&) = delete;

  const LogHeader& header() const { return header_; }
  std::size_t samples_in_file() const { return samples_in_file_; }  // written blocks, this and earlier runs

  void append(const ImuSample& sample);
  void flush();
  void sync();
  void close();

 private:
  NativeLogWriter(int fd, std::string filename, LogHeader header, std::size_t block_samples,
                  std::size_t samples_in_file);
  void write_all(const unsigned char* data, std::size_t size);

  std::string filename_;
  LogHeader header_;
  std::size_t block_samples_;
  int fd_ = -1;
  std::vector<ImuSample> pending_;
  std::vector<unsigned char> bytes_;
  std::size_t samples_in_file_ = 0;
};

}  // namespace rinscal
