#include "conbe/hw_dynamixel/packet_codec.hpp"

#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/frame_parser.hpp"
#include "conbe/hw_dynamixel/status_error2.hpp"

#include <algorithm>

namespace conbe::hw {

EncodeResult PacketCodec::ping(uint8_t id, Bytes& out) const {
  if (id > kMaxId) return EncodeResult::BadId;
  return protocol_ == Protocol::V1 ? encode_ping(id, out) : p2::encode_ping(id, out);
}

EncodeResult PacketCodec::read(uint8_t id, uint16_t address, uint16_t length, Bytes& out) const {
  if (protocol_ == Protocol::V2) return p2::encode_read(id, address, length, out);
  if (address > 0xFF || length > 0xFF) return EncodeResult::BadLength;
  return encode_read(id, static_cast<uint8_t>(address), static_cast<uint8_t>(length), out);
}

EncodeResult PacketCodec::write(uint8_t id, uint16_t address, std::span<const uint8_t> data, Bytes& out) const {
  if (protocol_ == Protocol::V2) return p2::encode_write(id, address, data, out);
  if (address > 0xFF) return EncodeResult::BadLength;
  return encode_write(id, static_cast<uint8_t>(address), data, out);
}

EncodeResult PacketCodec::sync_write(uint16_t address, uint16_t length, std::span<const SyncWriteEntry> entries,
                                     Bytes& out) const {
  if (protocol_ == Protocol::V2) return p2::encode_sync_write(address, length, entries, out);
  if (address > 0xFF || length > 0xFF) return EncodeResult::BadLength;
  return encode_sync_write(static_cast<uint8_t>(address), static_cast<uint8_t>(length), entries, out);
}

EncodeResult PacketCodec::sync_read(uint16_t address, uint16_t length, std::span<const uint8_t> ids, Bytes& out) const {
  if (protocol_ == Protocol::V1) return EncodeResult::Unsupported;
  return p2::encode_sync_read(address, length, ids, out);
}

EncodeResult PacketCodec::instruction(uint8_t id, uint8_t code, std::span<const uint8_t> params, Bytes& out) const {
  if (protocol_ == Protocol::V2) return p2::encode_packet(id, code, params, out);
  // Any code, as encode_instruction checks nothing about it but the frame.
  return encode_instruction(id, static_cast<Instruction>(code), params, out);
}

EncodeResult PacketCodec::status(uint8_t id, uint8_t error, std::span<const uint8_t> params, Bytes& out) const {
  return protocol_ == Protocol::V1 ? encode_status(id, error, params, out) : p2::encode_status(id, error, params, out);
}

FrameFormat PacketCodec::format() const { return protocol_ == Protocol::V1 ? protocol1_format() : p2::protocol2_format(); }

bool PacketCodec::worth_retry(uint8_t error) const {
  return protocol_ == Protocol::V1 ? hw::worth_retry(error) : p2::worth_retry(error);
}

uint8_t PacketCodec::checksum_error() const {
  return protocol_ == Protocol::V1 ? static_cast<uint8_t>(ErrorBit::Checksum) : static_cast<uint8_t>(p2::StatusError::Crc);
}

uint8_t PacketCodec::instruction_error() const {
  return protocol_ == Protocol::V1 ? static_cast<uint8_t>(ErrorBit::Instruction)
                                   : static_cast<uint8_t>(p2::StatusError::Instruction);
}

}  // namespace conbe::hw
