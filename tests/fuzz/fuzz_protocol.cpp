// Fuzz target: the device protocol's streaming parser and message decoders.
// The input is fed in pieces (its first byte sets the piece size) like a
// socket delivers it; every frame found is decoded as every message type.
// Nothing may crash, leak or throw, and the buffer stays bounded.
#include <cstdint>
#include <cstdlib>

#include "rinscal/io/link/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rinscal::link;
  if (size == 0) return 0;
  const std::size_t piece = 1 + data[0] % 64;
  Parser parser;
  Frame f;
  for (std::size_t at = 1; at < size; at += piece) {
    parser.feed(data + at, std::min(piece, size - at));
    // At most one maximal frame (header + 512-byte payload + CRC) is kept.
    if (parser.buffered() > 4096) std::abort();
    while (parser.next(f)) {
      (void)decode_hello(f);
      (void)decode_identify(f);
      (void)decode_stream(f);
      (void)decode_sample(f);
      (void)decode_command(f);
      (void)decode_ack(f);
      (void)decode_status(f);
      (void)decode_error(f);
    }
  }
  (void)parser.take_gaps();
  return 0;
}
