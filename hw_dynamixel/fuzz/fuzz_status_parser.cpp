// libFuzzer target: the status parser must never crash, hang or read out of bounds on any byte
// stream, and every frame it returns must be well formed. The first input byte picks the options
// (echo, split points), the rest is the stream.
#include "conbe/hw_dynamixel/frame_parser.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  const std::span<const uint8_t> stream(data + 1, size - 1);
  conbe::hw::FrameParser parser((mode & 1) ? conbe::hw::FrameKind::Instruction : conbe::hw::FrameKind::Status);
  if (mode & 2) {
    conbe::hw::Bytes echo;
    if (conbe::hw::encode_read(1, 36, 8, echo) == conbe::hw::EncodeResult::Ok) parser.expect_echo(echo);
  }
  const size_t chunk = 1 + (mode >> 2);
  conbe::hw::Frame frame;
  size_t pushed = 0;
  size_t frames_bytes = 0;
  while (pushed < stream.size()) {
    const size_t n = std::min(chunk, stream.size() - pushed);
    parser.push(stream.subspan(pushed, n));
    pushed += n;
    for (;;) {
      const conbe::hw::ParseResult r = parser.next(frame);
      if (r == conbe::hw::ParseResult::NeedMore) break;
      if (r == conbe::hw::ParseResult::Frame) {
        if (frame.params.size() > conbe::hw::kMaxParams) std::abort();
        if (!(mode & 1) && frame.code > 0x7F) std::abort();
        frames_bytes += frame.params.size() + conbe::hw::kStatusOverheadBytes;
      }
    }
    if (parser.buffered() > pushed) std::abort();
  }
  if (frames_bytes > stream.size()) std::abort();
  return 0;
}
