#include "conbe/hw_dynamixel/frame_parser.hpp"

#include <algorithm>

namespace conbe::hw {

void FrameParser::push(std::span<const uint8_t> bytes) { buf_.insert(buf_.end(), bytes.begin(), bytes.end()); }

void FrameParser::expect_echo(std::span<const uint8_t> sent) { echo_.assign(sent.begin(), sent.end()); }

void FrameParser::reset() {
  buf_.clear();
  echo_.clear();
}

void FrameParser::drop(size_t n, bool garbage) {
  n = std::min(n, buf_.size());
  buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(n));
  if (garbage) counters_.garbage_bytes += n;
}

ParseResult FrameParser::next(Frame& out) {
  for (;;) {
    // 1. Align on FF FF.
    size_t skip = 0;
    while (skip + 1 < buf_.size() && !(buf_[skip] == 0xFF && buf_[skip + 1] == 0xFF)) ++skip;
    if (skip + 1 >= buf_.size()) {
      // No header: keep a trailing FF, it may start one.
      const bool keep_last = !buf_.empty() && buf_.back() == 0xFF;
      drop(buf_.size() - (keep_last ? 1 : 0), true);
      return ParseResult::NeedMore;
    }
    drop(skip, true);

    // 2. Our own echo, byte for byte.
    if (!echo_.empty()) {
      const size_t n = std::min(echo_.size(), buf_.size());
      if (std::equal(echo_.begin(), echo_.begin() + static_cast<std::ptrdiff_t>(n), buf_.begin())) {
        if (n < echo_.size()) return ParseResult::NeedMore;
        drop(n, false);
        echo_.clear();
        ++counters_.echoes_discarded;
        continue;
      }
    }

    // 3. Header plausibility: FF FF ID LEN CODE.
    if (buf_.size() < 5) return ParseResult::NeedMore;
    const uint8_t id = buf_[2];
    const uint8_t len = buf_[3];
    const uint8_t code = buf_[4];
    const bool id_ok = id <= kMaxId || (kind_ == FrameKind::Instruction && id == kBroadcastId);
    const bool len_ok = len >= 2 && len <= kMaxParams + 2;
    const bool code_ok = kind_ == FrameKind::Status ? code <= 0x7F : is_known_instruction(code);
    if (!id_ok || !len_ok || !code_ok) {
      drop(1, true);
      continue;
    }
    const size_t total = kHeaderBytes + len;
    if (buf_.size() < total) return ParseResult::NeedMore;

    // 4. Checksum over ID .. last parameter.
    unsigned sum = 0;
    for (size_t i = 2; i + 1 < total; ++i) sum += buf_[i];
    if (static_cast<uint8_t>(~sum & 0xFF) != buf_[total - 1]) {
      ++counters_.checksum_errors;
      drop(1, true);
      return ParseResult::ChecksumError;
    }
    out.id = id;
    out.code = code;
    out.params.assign(buf_.begin() + 5, buf_.begin() + static_cast<std::ptrdiff_t>(total - 1));
    drop(total, false);
    ++counters_.frames;
    return ParseResult::Frame;
  }
}

}  // namespace conbe::hw
