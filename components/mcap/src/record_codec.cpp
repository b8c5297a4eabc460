#include "record_codec.hpp"

namespace conbe::mcap::codec {

void Encoder::string_map(const std::map<std::string, std::string>& m) {
  uint64_t n = 0;
  for (const auto& [k, v] : m) n += 8 + k.size() + v.size();
  u32(static_cast<uint32_t>(n));
  for (const auto& [k, v] : m) {
    string(k);
    string(v);
  }
}

void Encoder::id_count_map(const std::map<uint16_t, uint64_t>& m) {
  u32(static_cast<uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    u16(k);
    u64(v);
  }
}

std::map<std::string, std::string> Decoder::string_map(const char* field) {
  const uint32_t n = u32(field);
  Decoder inner(bytes(n, field));
  std::map<std::string, std::string> m;
  while (inner.remaining() > 0) {
    std::string k = inner.string(field);
    m[std::move(k)] = inner.string(field);
  }
  return m;
}

std::map<uint16_t, uint64_t> Decoder::id_count_map(const char* field) {
  const uint32_t n = u32(field);
  if (n % 10 != 0) throw FieldError(std::string("field ") + field + ": " + std::to_string(n) + " bytes is no whole number of (uint16, uint64) entries");
  Decoder inner(bytes(n, field));
  std::map<uint16_t, uint64_t> m;
  while (inner.remaining() > 0) {
    const uint16_t k = inner.u16(field);
    m[k] = inner.u64(field);
  }
  return m;
}

void encode(Encoder& e, const Header& r) {
  e.string(r.profile);
  e.string(r.library);
}
void encode(Encoder& e, const Footer& r) {
  e.u64(r.summary_start);
  e.u64(r.summary_offset_start);
  e.u32(r.summary_crc);
}
void encode(Encoder& e, const Schema& r) {
  e.u16(r.id);
  e.string(r.name);
  e.string(r.encoding);
  e.string(r.data);  // uint32 length-prefixed bytes: the same layout as a string
}
void encode(Encoder& e, const Channel& r) {
  e.u16(r.id);
  e.u16(r.schema_id);
  e.string(r.topic);
  e.string(r.message_encoding);
  e.string_map(r.metadata);
}
void encode(Encoder& e, const ChunkIndex& r) {
  e.u64(r.message_start_time_ns);
  e.u64(r.message_end_time_ns);
  e.u64(r.chunk_start_offset);
  e.u64(r.chunk_length);
  e.id_count_map(r.message_index_offsets);
  e.u64(r.message_index_length);
  e.string(r.compression);
  e.u64(r.compressed_size);
  e.u64(r.uncompressed_size);
}
void encode(Encoder& e, const Statistics& r) {
  e.u64(r.message_count);
  e.u16(r.schema_count);
  e.u32(r.channel_count);
  e.u32(r.attachment_count);
  e.u32(r.metadata_count);
  e.u32(r.chunk_count);
  e.u64(r.message_start_time_ns);
  e.u64(r.message_end_time_ns);
  e.id_count_map(r.channel_message_counts);
}
void encode(Encoder& e, const Metadata& r) {
  e.string(r.name);
  e.string_map(r.metadata);
}
void encode(Encoder& e, const MetadataIndex& r) {
  e.u64(r.offset);
  e.u64(r.length);
  e.string(r.name);
}
void encode(Encoder& e, const SummaryOffset& r) {
  e.u8(r.group_opcode);
  e.u64(r.group_start);
  e.u64(r.group_length);
}

Header decode_header(Decoder& d) {
  Header r;
  r.profile = d.string("profile");
  r.library = d.string("library");
  return r;
}
Footer decode_footer(Decoder& d) {
  Footer r;
  r.summary_start = d.u64("summary_start");
  r.summary_offset_start = d.u64("summary_offset_start");
  r.summary_crc = d.u32("summary_crc");
  return r;
}
Schema decode_schema(Decoder& d) {
  Schema r;
  r.id = d.u16("id");
  r.name = d.string("name");
  r.encoding = d.string("encoding");
  r.data = d.string("data");
  return r;
}
Channel decode_channel(Decoder& d) {
  Channel r;
  r.id = d.u16("id");
  r.schema_id = d.u16("schema_id");
  r.topic = d.string("topic");
  r.message_encoding = d.string("message_encoding");
  r.metadata = d.string_map("metadata");
  return r;
}
MessageHeader decode_message_header(Decoder& d) {
  MessageHeader r;
  r.channel_id = d.u16("channel_id");
  r.sequence = d.u32("sequence");
  r.log_time_ns = d.u64("log_time");
  r.publish_time_ns = d.u64("publish_time");
  return r;
}
ChunkIndex decode_chunk_index(Decoder& d) {
  ChunkIndex r;
  r.message_start_time_ns = d.u64("message_start_time");
  r.message_end_time_ns = d.u64("message_end_time");
  r.chunk_start_offset = d.u64("chunk_start_offset");
  r.chunk_length = d.u64("chunk_length");
  r.message_index_offsets = d.id_count_map("message_index_offsets");
  r.message_index_length = d.u64("message_index_length");
  r.compression = d.string("compression");
  r.compressed_size = d.u64("compressed_size");
  r.uncompressed_size = d.u64("uncompressed_size");
  return r;
}
Statistics decode_statistics(Decoder& d) {
  Statistics r;
  r.message_count = d.u64("message_count");
  r.schema_count = d.u16("schema_count");
  r.channel_count = d.u32("channel_count");
  r.attachment_count = d.u32("attachment_count");
  r.metadata_count = d.u32("metadata_count");
  r.chunk_count = d.u32("chunk_count");
  r.message_start_time_ns = d.u64("message_start_time");
  r.message_end_time_ns = d.u64("message_end_time");
  r.channel_message_counts = d.id_count_map("channel_message_counts");
  return r;
}
Metadata decode_metadata(Decoder& d) {
  Metadata r;
  r.name = d.string("name");
  r.metadata = d.string_map("metadata");
  return r;
}
MetadataIndex decode_metadata_index(Decoder& d) {
  MetadataIndex r;
  r.offset = d.u64("offset");
  r.length = d.u64("length");
  r.name = d.string("name");
  return r;
}
SummaryOffset decode_summary_offset(Decoder& d) {
  SummaryOffset r;
  r.group_opcode = d.u8("group_opcode");
  r.group_start = d.u64("group_start");
  r.group_length = d.u64("group_length");
  return r;
}
ChunkHeader decode_chunk_header(Decoder& d) {
  ChunkHeader r;
  r.message_start_time_ns = d.u64("message_start_time");
  r.message_end_time_ns = d.u64("message_end_time");
  r.uncompressed_size = d.u64("uncompressed_size");
  r.uncompressed_crc = d.u32("uncompressed_crc");
  r.compression = d.string("compression");
  return r;
}
MessageIndexRecord decode_message_index(Decoder& d) {
  MessageIndexRecord r;
  r.channel_id = d.u16("channel_id");
  const uint32_t n = d.u32("records");
  if (n % 16 != 0) throw FieldError("field records: " + std::to_string(n) + " bytes is no whole number of (log_time, offset) pairs");
  Decoder inner(d.bytes(n, "records"));
  while (inner.remaining() > 0) {
    const uint64_t t = inner.u64("records");
    r.entries.emplace_back(t, inner.u64("records"));
  }
  return r;
}

}  // namespace conbe::mcap::codec

namespace conbe::mcap {

std::string opcode_name(uint8_t opcode) {
  switch (static_cast<Opcode>(opcode)) {
    case Opcode::Header: return "Header";
    case Opcode::Footer: return "Footer";
    case Opcode::Schema: return "Schema";
    case Opcode::Channel: return "Channel";
    case Opcode::Message: return "Message";
    case Opcode::Chunk: return "Chunk";
    case Opcode::MessageIndex: return "MessageIndex";
    case Opcode::ChunkIndex: return "ChunkIndex";
    case Opcode::Attachment: return "Attachment";
    case Opcode::AttachmentIndex: return "AttachmentIndex";
    case Opcode::Statistics: return "Statistics";
    case Opcode::Metadata: return "Metadata";
    case Opcode::MetadataIndex: return "MetadataIndex";
    case Opcode::SummaryOffset: return "SummaryOffset";
    case Opcode::DataEnd: return "DataEnd";
  }
  static const char* hex = "0123456789abcdef";
  return std::string("opcode 0x") + hex[opcode >> 4] + hex[opcode & 15];
}

}  // namespace conbe::mcap
