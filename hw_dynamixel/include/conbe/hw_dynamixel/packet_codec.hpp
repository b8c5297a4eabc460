#pragma once
// One bus's protocol, chosen at run time (hw_dynamixel.yaml `protocol: 1 | 2`, issue 16 item 1):
// the instruction encoders, the status framing and what an error byte means, behind one value so
// the bus and the simulator are written once for both protocols.

#include "conbe/hw_dynamixel/control_table.hpp"
#include "conbe/hw_dynamixel/protocol1.hpp"
#include "conbe/hw_dynamixel/protocol2.hpp"
#include "conbe/hw_dynamixel/stream_scanner.hpp"

#include <cstdint>
#include <span>

namespace conbe::hw {

class PacketCodec {
 public:
  explicit PacketCodec(Protocol protocol = Protocol::V1) : protocol_(protocol) {}
  [[nodiscard]] Protocol protocol() const { return protocol_; }

  [[nodiscard]] EncodeResult ping(uint8_t id, Bytes& out) const;
  /// 1.0 takes 8-bit addresses and lengths (BadLength above 255).
  [[nodiscard]] EncodeResult read(uint8_t id, uint16_t address, uint16_t length, Bytes& out) const;
  [[nodiscard]] EncodeResult write(uint8_t id, uint16_t address, std::span<const uint8_t> data, Bytes& out) const;
  [[nodiscard]] EncodeResult sync_write(uint16_t address, uint16_t length, std::span<const SyncWriteEntry> entries,
                                        Bytes& out) const;
  /// 2.0 only (Unsupported on 1.0, whose DX/RX servos have no SYNC_READ).
  [[nodiscard]] EncodeResult sync_read(uint16_t address, uint16_t length, std::span<const uint8_t> ids, Bytes& out) const;
  /// Any instruction code as a host sends it (the simulator's echo, tests).
  [[nodiscard]] EncodeResult instruction(uint8_t id, uint8_t code, std::span<const uint8_t> params, Bytes& out) const;
  [[nodiscard]] EncodeResult status(uint8_t id, uint8_t error, std::span<const uint8_t> params, Bytes& out) const;

  /// The framing for a StreamScanner of this protocol.
  [[nodiscard]] FrameFormat format() const;
  /// Bytes of a status packet around its parameters (1.0: FF FF ID LEN ERR .. CHK = 6; 2.0:
  /// FF FF FD 00 ID LEN LEN 55 ERR .. CRC CRC = 11), before any byte stuffing.
  [[nodiscard]] size_t status_overhead_bytes() const { return protocol_ == Protocol::V1 ? 6 : 11; }
  /// Bytes of an instruction packet around its parameters (1.0: 6; 2.0: 10).
  [[nodiscard]] size_t instruction_overhead_bytes() const { return protocol_ == Protocol::V1 ? 6 : 10; }
  /// The servo did not take the instruction (checksum/CRC or instruction error): retry.
  [[nodiscard]] bool worth_retry(uint8_t error) const;
  /// The instruction codes both protocols share (PING, READ, WRITE, SYNC_WRITE) are equal; these
  /// differ.
  [[nodiscard]] uint8_t sync_write_code() const { return 0x83; }
  [[nodiscard]] uint8_t sync_read_code() const { return 0x82; }
  /// The error byte a servo answers a broken checksum/CRC with.
  [[nodiscard]] uint8_t checksum_error() const;
  /// The error byte of an unknown instruction.
  [[nodiscard]] uint8_t instruction_error() const;

 private:
  Protocol protocol_;
};

}  // namespace conbe::hw
