#pragma once
// Dynamixel Protocol 1.0 instruction packets: FF FF ID LEN INST P1..Pn CHK, with
// LEN = n + 2 and CHK = ~(ID + LEN + INST + sum(P)) & 0xFF (shared/reference/dynamixel.md).
// Encoding is pure: bytes in, bytes out. Status packets are parsed by FrameParser.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace conbe::hw {

using Bytes = std::vector<uint8_t>;

inline constexpr uint8_t kBroadcastId = 0xFE;
inline constexpr uint8_t kMaxId = 0xFD;            // 0..253 are servo ids
inline constexpr size_t kMaxParams = 248;          // LEN <= 250 (the SDK's resync bound)
inline constexpr size_t kHeaderBytes = 4;          // FF FF ID LEN
inline constexpr size_t kStatusOverheadBytes = 6;  // FF FF ID LEN ERR ... CHK

enum class Instruction : uint8_t {
  Ping = 0x01,
  Read = 0x02,
  Write = 0x03,
  RegWrite = 0x04,
  Action = 0x05,
  Reset = 0x06,  // factory reset: encoded for completeness, never sent by conbe-hw-dynamixel
  SyncWrite = 0x83,
};

/// True for the instruction codes above.
[[nodiscard]] bool is_known_instruction(uint8_t code);

enum class EncodeResult : uint8_t {
  Ok,
  BadId,           // not 0..253 (or broadcast where broadcast is allowed)
  TooManyParams,   // LEN would exceed 250
  BadLength,       // READ of 0 bytes, SYNC_WRITE entry of the wrong size, ...
  Unsupported,     // the protocol has no such instruction (SYNC_READ on Protocol 1.0)
};
[[nodiscard]] const char* to_string(EncodeResult r);

/// ~(sum of bytes) & 0xFF over ID, LEN, INST/ERR and the parameters.
[[nodiscard]] uint8_t checksum(std::span<const uint8_t> id_to_last_param);

/// Any instruction: header, id, length, instruction, params, checksum. `id` may be kBroadcastId.
[[nodiscard]] EncodeResult encode_instruction(uint8_t id, Instruction inst, std::span<const uint8_t> params,
                                              Bytes& out);

[[nodiscard]] EncodeResult encode_ping(uint8_t id, Bytes& out);
[[nodiscard]] EncodeResult encode_read(uint8_t id, uint8_t address, uint8_t length, Bytes& out);
[[nodiscard]] EncodeResult encode_write(uint8_t id, uint8_t address, std::span<const uint8_t> data, Bytes& out);
[[nodiscard]] EncodeResult encode_reg_write(uint8_t id, uint8_t address, std::span<const uint8_t> data, Bytes& out);
[[nodiscard]] EncodeResult encode_action(uint8_t id, Bytes& out);
[[nodiscard]] EncodeResult encode_reset(uint8_t id, Bytes& out);

/// One servo's slice of a SYNC_WRITE: its id and exactly `length` data bytes.
struct SyncWriteEntry {
  uint8_t id = 0;
  std::vector<uint8_t> data;
};
/// SYNC_WRITE to 0xFE: addr, L, then [ID, L bytes] x N; LEN = (L + 1) * N + 4.
[[nodiscard]] EncodeResult encode_sync_write(uint8_t address, uint8_t length, std::span<const SyncWriteEntry> entries,
                                             Bytes& out);

/// A status packet as a servo would send it (used by the simulator and by tests).
[[nodiscard]] EncodeResult encode_status(uint8_t id, uint8_t error, std::span<const uint8_t> params, Bytes& out);

/// Little-endian 16-bit helpers (the control table's word order).
[[nodiscard]] constexpr uint8_t lo_byte(uint16_t v) { return static_cast<uint8_t>(v & 0xFF); }
[[nodiscard]] constexpr uint8_t hi_byte(uint16_t v) { return static_cast<uint8_t>(v >> 8); }
[[nodiscard]] constexpr uint16_t make_word(uint8_t lo, uint8_t hi) {
  return static_cast<uint16_t>(lo | (hi << 8));
}

}  // namespace conbe::hw
