#pragma once
// The byte layout of MCAP records (spec "Serialization": little-endian integers, uint32-prefixed
// strings, maps and arrays): an appending encoder and a bounds-checked decoder that throws
// FieldError (what is wrong, relative to the record) instead of reading past its end.

#include "conbe/mcap/records.hpp"

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::mcap::codec {

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Appends fields to a byte buffer.
class Encoder {
 public:
  explicit Encoder(std::vector<uint8_t>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { le(v); }
  void u32(uint32_t v) { le(v); }
  void u64(uint64_t v) { le(v); }
  void bytes(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    out_.insert(out_.end(), p, p + n);
  }
  void string(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void string_map(const std::map<std::string, std::string>& m);
  void id_count_map(const std::map<uint16_t, uint64_t>& m);
  /// Starts a record: opcode and a length placeholder; end_record() fills in the length.
  size_t begin_record(Opcode op) {
    u8(static_cast<uint8_t>(op));
    const size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(size_t length_at) {
    const uint64_t n = out_.size() - length_at - 8;
    for (int i = 0; i < 8; ++i) out_[length_at + i] = static_cast<uint8_t>(n >> (8 * i));
  }

 private:
  template <class T> void le(T v) {
    for (size_t i = 0; i < sizeof(T); ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t>& out_;
};

/// Reads fields from one record's content; every read checks what is left.
class Decoder {
 public:
  explicit Decoder(std::span<const uint8_t> content) : data_(content) {}
  uint8_t u8(const char* field) { return static_cast<uint8_t>(le(1, field)); }
  uint16_t u16(const char* field) { return static_cast<uint16_t>(le(2, field)); }
  uint32_t u32(const char* field) { return static_cast<uint32_t>(le(4, field)); }
  uint64_t u64(const char* field) { return le(8, field); }
  std::span<const uint8_t> bytes(uint64_t n, const char* field) {
    need(n, field);
    auto s = data_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  std::string string(const char* field) {
    const uint32_t n = u32(field);
    const auto b = bytes(n, field);
    return {reinterpret_cast<const char*>(b.data()), b.size()};
  }
  std::map<std::string, std::string> string_map(const char* field);
  std::map<uint16_t, uint64_t> id_count_map(const char* field);
  std::span<const uint8_t> rest() {
    auto s = data_.subspan(pos_);
    pos_ = data_.size();
    return s;
  }
  [[nodiscard]] size_t position() const { return pos_; }
  [[nodiscard]] size_t remaining() const { return data_.size() - pos_; }

 private:
  void need(uint64_t n, const char* field) const {
    if (n > data_.size() - pos_)
      throw FieldError(std::string("field ") + field + " needs " + std::to_string(n) + " bytes at content byte " +
                       std::to_string(pos_) + ", the record has " + std::to_string(data_.size() - pos_) + " left");
  }
  uint64_t le(size_t n, const char* field) {
    need(n, field);
    uint64_t v = 0;
    for (size_t i = 0; i < n; ++i) v |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += n;
    return v;
  }
  std::span<const uint8_t> data_;
  size_t pos_ = 0;
};

// Record contents (without opcode and length), one pair per record type conbe uses.
void encode(Encoder& e, const Header& r);
void encode(Encoder& e, const Footer& r);
void encode(Encoder& e, const Schema& r);
void encode(Encoder& e, const Channel& r);
void encode(Encoder& e, const ChunkIndex& r);
void encode(Encoder& e, const Statistics& r);
void encode(Encoder& e, const Metadata& r);
void encode(Encoder& e, const MetadataIndex& r);
void encode(Encoder& e, const SummaryOffset& r);

Header decode_header(Decoder& d);
Footer decode_footer(Decoder& d);
Schema decode_schema(Decoder& d);
Channel decode_channel(Decoder& d);
MessageHeader decode_message_header(Decoder& d);  // the data is d.rest()
ChunkIndex decode_chunk_index(Decoder& d);
Statistics decode_statistics(Decoder& d);
Metadata decode_metadata(Decoder& d);
MetadataIndex decode_metadata_index(Decoder& d);
SummaryOffset decode_summary_offset(Decoder& d);

/// The Chunk record's fields before its records.
struct ChunkHeader {
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
};
ChunkHeader decode_chunk_header(Decoder& d);  // then d.u64 length and the records
/// MessageIndex: channel id and (log time, offset in the uncompressed chunk) pairs.
struct MessageIndexRecord {
  uint16_t channel_id = 0;
  std::vector<std::pair<uint64_t, uint64_t>> entries;
};
MessageIndexRecord decode_message_index(Decoder& d);

}  // namespace conbe::mcap::codec
