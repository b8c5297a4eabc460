#include "conbe/hw_dynamixel/protocol1.hpp"

#include <numeric>

namespace conbe::hw {

bool is_known_instruction(uint8_t code) {
  switch (static_cast<Instruction>(code)) {
    case Instruction::Ping:
    case Instruction::Read:
    case Instruction::Write:
    case Instruction::RegWrite:
    case Instruction::Action:
    case Instruction::Reset:
    case Instruction::SyncWrite:
      return true;
  }
  return false;
}

const char* to_string(EncodeResult r) {
  switch (r) {
    case EncodeResult::Ok: return "ok";
    case EncodeResult::BadId: return "bad id";
    case EncodeResult::TooManyParams: return "too many parameters";
    case EncodeResult::BadLength: return "bad length";
    case EncodeResult::Unsupported: return "not in this protocol";
  }
  return "?";
}

uint8_t checksum(std::span<const uint8_t> bytes) {
  const unsigned sum = std::accumulate(bytes.begin(), bytes.end(), 0u);
  return static_cast<uint8_t>(~sum & 0xFFu);
}

namespace {
EncodeResult encode_frame(uint8_t id, uint8_t code, std::span<const uint8_t> params, Bytes& out) {
  if (params.size() > kMaxParams) return EncodeResult::TooManyParams;
  out.clear();
  out.reserve(params.size() + kStatusOverheadBytes);
  out.push_back(0xFF);
  out.push_back(0xFF);
  out.push_back(id);
  out.push_back(static_cast<uint8_t>(params.size() + 2));
  out.push_back(code);
  out.insert(out.end(), params.begin(), params.end());
  out.push_back(checksum(std::span<const uint8_t>(out).subspan(2)));
  return EncodeResult::Ok;
}
bool valid_target(uint8_t id) { return id <= kMaxId || id == kBroadcastId; }
}  // namespace

EncodeResult encode_instruction(uint8_t id, Instruction inst, std::span<const uint8_t> params, Bytes& out) {
  if (!valid_target(id)) return EncodeResult::BadId;
  return encode_frame(id, static_cast<uint8_t>(inst), params, out);
}

EncodeResult encode_ping(uint8_t id, Bytes& out) {
  return encode_instruction(id, Instruction::Ping, {}, out);
}

EncodeResult encode_read(uint8_t id, uint8_t address, uint8_t length, Bytes& out) {
  if (id > kMaxId) return EncodeResult::BadId;  // a broadcast READ has no meaning
  if (length == 0 || length > kMaxParams) return EncodeResult::BadLength;
  const uint8_t params[] = {address, length};
  return encode_instruction(id, Instruction::Read, params, out);
}

namespace {
EncodeResult encode_addr_data(uint8_t id, Instruction inst, uint8_t address, std::span<const uint8_t> data,
                              Bytes& out) {
  if (data.empty()) return EncodeResult::BadLength;
  if (data.size() + 1 > kMaxParams) return EncodeResult::TooManyParams;
  Bytes params;
  params.reserve(data.size() + 1);
  params.push_back(address);
  params.insert(params.end(), data.begin(), data.end());
  return encode_instruction(id, inst, params, out);
}
}  // namespace

EncodeResult encode_write(uint8_t id, uint8_t address, std::span<const uint8_t> data, Bytes& out) {
  return encode_addr_data(id, Instruction::Write, address, data, out);
}

EncodeResult encode_reg_write(uint8_t id, uint8_t address, std::span<const uint8_t> data, Bytes& out) {
  return encode_addr_data(id, Instruction::RegWrite, address, data, out);
}

EncodeResult encode_action(uint8_t id, Bytes& out) {
  return encode_instruction(id, Instruction::Action, {}, out);
}

EncodeResult encode_reset(uint8_t id, Bytes& out) {
  return encode_instruction(id, Instruction::Reset, {}, out);
}

EncodeResult encode_sync_write(uint8_t address, uint8_t length, std::span<const SyncWriteEntry> entries,
                               Bytes& out) {
  if (length == 0 || entries.empty()) return EncodeResult::BadLength;
  if ((static_cast<size_t>(length) + 1) * entries.size() + 2 > kMaxParams) return EncodeResult::TooManyParams;
  Bytes params;
  params.reserve((length + 1u) * entries.size() + 2);
  params.push_back(address);
  params.push_back(length);
  for (const SyncWriteEntry& e : entries) {
    if (e.id > kMaxId) return EncodeResult::BadId;
    if (e.data.size() != length) return EncodeResult::BadLength;
    params.push_back(e.id);
    params.insert(params.end(), e.data.begin(), e.data.end());
  }
  return encode_instruction(kBroadcastId, Instruction::SyncWrite, params, out);
}

EncodeResult encode_status(uint8_t id, uint8_t error, std::span<const uint8_t> params, Bytes& out) {
  if (id > kMaxId) return EncodeResult::BadId;
  return encode_frame(id, static_cast<uint8_t>(error & 0x7F), params, out);
}

}  // namespace conbe::hw
