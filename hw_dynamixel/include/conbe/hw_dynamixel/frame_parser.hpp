#pragma once
// A streaming Protocol 1.0 frame parser: bytes go in as they arrive, whole frames come out.
//
// It resynchronises on garbage the way the DynamixelSDK does (scan for FF FF; drop one byte when
// ID > 0xFD, LEN < 2 or LEN > 250, or, for status frames, ERR > 0x7F), and a frame whose checksum
// fails is dropped one byte at a time so a real frame hidden inside it is still found.
//
// Echo: a half-duplex adapter may return our own instruction before the servo's reply. After
// expect_echo(sent), the first frame that is byte-for-byte `sent` is discarded. (A status frame
// identical to its instruction can only be a PING reply with error 0x01; treating it as the echo
// turns it into a timeout and a retry, never a wrong value.)

#include "conbe/hw_dynamixel/protocol1.hpp"

#include <cstdint>
#include <deque>
#include <span>

namespace conbe::hw {

/// Status frames (servo -> host) check ERR <= 0x7F; instruction frames (host -> servo, the
/// simulator's side) check the instruction code.
enum class FrameKind : uint8_t { Status, Instruction };

struct Frame {
  uint8_t id = 0;
  uint8_t code = 0;  // ERR for a status frame, INST for an instruction frame
  Bytes params;
};

enum class ParseResult : uint8_t {
  NeedMore,       // no complete frame buffered
  Frame,          // `out` holds a frame
  ChecksumError,  // a well-formed frame with a bad checksum was dropped (more may follow)
};

struct ParserCounters {
  uint64_t frames = 0;
  uint64_t garbage_bytes = 0;      // bytes skipped while resynchronising
  uint64_t checksum_errors = 0;
  uint64_t echoes_discarded = 0;
};

class FrameParser {
 public:
  explicit FrameParser(FrameKind kind = FrameKind::Status) : kind_(kind) {}

  /// Appends received bytes.
  void push(std::span<const uint8_t> bytes);
  /// Extracts the next frame, if any. Call until NeedMore.
  [[nodiscard]] ParseResult next(Frame& out);
  /// The next frame equal to `sent` is our echo: drop it.
  void expect_echo(std::span<const uint8_t> sent);
  /// Whether an echo is still awaited.
  [[nodiscard]] bool echo_pending() const { return !echo_.empty(); }
  /// Forgets buffered bytes and any awaited echo (a new transaction starts).
  void reset();

  [[nodiscard]] size_t buffered() const { return buf_.size(); }
  [[nodiscard]] const ParserCounters& counters() const { return counters_; }

 private:
  void drop(size_t n, bool garbage);
  FrameKind kind_;
  std::deque<uint8_t> buf_;
  Bytes echo_;
  ParserCounters counters_;
};

}  // namespace conbe::hw
