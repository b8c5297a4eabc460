// libFuzzer target: the status parsers (Protocol 1.0 FrameParser, Protocol 2.0 FrameParser2) must
// never crash, hang or read out of bounds on any byte stream, and every frame they return must be
// well formed. The first input byte picks the options (bit 7: protocol 2, bit 0: instruction frames,
// bit 1: an awaited echo, bits 2..6: chunk size), the rest is the stream.
#include "conbe/hw_dynamixel/frame_parser.hpp"
#include "conbe/hw_dynamixel/protocol2.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace {
int fuzz_protocol2(uint8_t mode, std::span<const uint8_t> stream) {
  conbe::hw::p2::FrameParser2 parser((mode & 1) ? conbe::hw::FrameKind::Instruction : conbe::hw::FrameKind::Status);
  if (mode & 2) {
    conbe::hw::Bytes echo;
    if (conbe::hw::p2::encode_read(1, 132, 4, echo) == conbe::hw::EncodeResult::Ok) parser.expect_echo(echo);
  }
  const size_t chunk = 1 + ((mode >> 2) & 0x1F);
  conbe::hw::Frame frame;
  for (size_t pushed = 0; pushed < stream.size();) {
    const size_t n = std::min(chunk, stream.size() - pushed);
    parser.push(stream.subspan(pushed, n));
    pushed += n;
    while (parser.next(frame) != conbe::hw::ParseResult::NeedMore) {
      if (frame.params.size() > stream.size()) std::abort();
    }
    if (parser.buffered() > pushed) std::abort();
  }
  return 0;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  const std::span<const uint8_t> stream(data + 1, size - 1);
  if (mode & 0x80) return fuzz_protocol2(mode, stream);
  conbe::hw::FrameParser parser((mode & 1) ? conbe::hw::FrameKind::Instruction : conbe::hw::FrameKind::Status);
  if (mode & 2) {
    conbe::hw::Bytes echo;
    if (conbe::hw::encode_read(1, 36, 8, echo) == conbe::hw::EncodeResult::Ok) parser.expect_echo(echo);
  }
  const size_t chunk = 1 + ((mode >> 2) & 0x1F);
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
