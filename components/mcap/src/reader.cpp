#include "conbe/mcap/reader.hpp"

#include "conbe/mcap/compression.hpp"
#include "conbe/mcap/crc32.hpp"
#include "conbe/mcap/ros2msg_syntax.hpp"
#include "record_codec.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <set>

namespace conbe::mcap {

using codec::Decoder;
using codec::FieldError;

McapError::McapError(uint64_t offset, std::string record, const std::string& problem)
    : std::runtime_error("offset " + std::to_string(offset) + ", " + record + ": " + problem),
      offset_(offset),
      record_(std::move(record)),
      problem_(problem) {}

namespace {

class FileSource final : public Source {
 public:
  explicit FileSource(const std::string& path) : fd_(path, FileDescriptor::Mode::Read), size_(fd_.size_bytes()) {}
  uint64_t size_bytes() const override { return size_; }
  void read(uint64_t offset, std::span<uint8_t> out) const override { fd_.read_at(offset, out.data(), out.size()); }

 private:
  FileDescriptor fd_;
  uint64_t size_;
};

class MemorySource final : public Source {
 public:
  explicit MemorySource(std::vector<uint8_t> bytes) : bytes_(std::move(bytes)) {}
  uint64_t size_bytes() const override { return bytes_.size(); }
  void read(uint64_t offset, std::span<uint8_t> out) const override {
    std::memcpy(out.data(), bytes_.data() + offset, out.size());
  }

 private:
  std::vector<uint8_t> bytes_;
};

std::string hex32(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::string hex_bytes(std::span<const uint8_t> b) {
  std::string s;
  char buf[4];
  for (const uint8_t c : b) {
    std::snprintf(buf, sizeof buf, "%02x", c);
    s += buf;
  }
  return s;
}

struct Prefix {
  uint8_t opcode = 0;
  uint64_t length = 0;
};

Prefix parse_prefix(std::span<const uint8_t> nine) {
  Decoder d(nine);
  Prefix p;
  p.opcode = d.u8("opcode");
  p.length = d.u64("length");
  return p;
}

void check_schema(uint64_t offset, const Schema& s, const char* record, const std::string& where) {
  if (s.encoding != "ros2msg") return;
  if (const auto problem = ros2msg_problem(s.data))
    throw McapError(offset, record, where + "schema '" + s.name + "' (id " + std::to_string(s.id) + ") does not parse: " + *problem);
}

/// A schema or channel seen again must be the same (spec: records sharing an id are identical).
template <class R> void remember(std::map<uint16_t, R>& known, const R& r, uint64_t offset, const char* record,
                                 const std::string& where) {
  const auto [it, inserted] = known.emplace(r.id, r);
  if (!inserted && !(it->second == r))
    throw McapError(offset, record, where + "id " + std::to_string(r.id) + " differs from the earlier record with that id");
}

bool summary_opcode(uint8_t op) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::Schema:
    case Opcode::Channel:
    case Opcode::ChunkIndex:
    case Opcode::AttachmentIndex:
    case Opcode::MetadataIndex:
    case Opcode::Statistics:
    case Opcode::SummaryOffset:
      return true;
    default:
      return op >= 0x80;  // private records
  }
}

struct PendingMessage {
  MessageHeader header;
  std::span<const uint8_t> data;
  uint64_t chunk_offset;  // of the record in the uncompressed chunk
};

}  // namespace

std::unique_ptr<Source> file_source(const std::string& path) { return std::make_unique<FileSource>(path); }
std::unique_ptr<Source> memory_source(std::vector<uint8_t> bytes) { return std::make_unique<MemorySource>(std::move(bytes)); }

Reader::Reader(std::unique_ptr<Source> source, ReaderOptions options) : source_(std::move(source)), options_(options) {}

Reader Reader::open(const std::string& path, ReaderOptions options) { return Reader(file_source(path), options); }

std::optional<Summary> Reader::read_summary() const {
  const uint64_t size = source_->size_bytes();
  constexpr uint64_t footer_record = record_prefix_bytes + 20;
  if (size < 2 * magic.size() + footer_record)
    throw McapError(0, "Magic", "the file has " + std::to_string(size) + " bytes, too few for an MCAP file with a footer");
  std::vector<uint8_t> head(magic.size());
  source_->read(0, head);
  if (!std::equal(magic.begin(), magic.end(), head.begin()))
    throw McapError(0, "Magic", "not an MCAP file: starts with " + hex_bytes(head) + ", not " + hex_bytes(magic));
  const uint64_t footer_at = size - magic.size() - footer_record;
  std::vector<uint8_t> tail(footer_record + magic.size());
  source_->read(footer_at, tail);
  if (!std::equal(magic.begin(), magic.end(), tail.begin() + footer_record))
    throw McapError(size - magic.size(), "Magic", "no closing magic (the file is truncated or was not closed; conbe-record --recover rewrites it)");
  Footer footer;
  try {
    Decoder d(tail);
    const Prefix p = parse_prefix(d.bytes(record_prefix_bytes, "prefix"));
    if (p.opcode != static_cast<uint8_t>(Opcode::Footer) || p.length != 20)
      throw McapError(footer_at, "Footer", "expected the Footer record (opcode 0x02, 20 bytes) before the closing magic, got " +
                                              opcode_name(p.opcode) + " of " + std::to_string(p.length) + " bytes");
    footer = codec::decode_footer(d);
  } catch (const FieldError& e) {
    throw McapError(footer_at, "Footer", e.what());
  }

  Summary summary;
  summary.file_bytes = size;
  // The header: the first record after the magic.
  {
    std::vector<uint8_t> prefix(record_prefix_bytes);
    source_->read(magic.size(), prefix);
    const Prefix p = parse_prefix(prefix);
    if (p.opcode != static_cast<uint8_t>(Opcode::Header))
      throw McapError(magic.size(), opcode_name(p.opcode), "the first record must be the Header");
    if (p.length > size - magic.size() - record_prefix_bytes)
      throw McapError(magic.size(), "Header", "claims " + std::to_string(p.length) + " bytes, past the end of the file");
    std::vector<uint8_t> content(p.length);
    source_->read(magic.size() + record_prefix_bytes, content);
    try {
      Decoder d(content);
      summary.header = codec::decode_header(d);
    } catch (const FieldError& e) {
      throw McapError(magic.size(), "Header", e.what());
    }
  }
  if (footer.summary_start == 0) return std::nullopt;
  if (footer.summary_start < magic.size() + record_prefix_bytes || footer.summary_start > footer_at)
    throw McapError(footer_at, "Footer", "summary_start " + std::to_string(footer.summary_start) + " is outside the file's records");
  if (footer.summary_offset_start != 0 && (footer.summary_offset_start < footer.summary_start || footer.summary_offset_start > footer_at))
    throw McapError(footer_at, "Footer", "summary_offset_start " + std::to_string(footer.summary_offset_start) + " is outside the summary");
  std::vector<uint8_t> bytes(footer_at - footer.summary_start);
  source_->read(footer.summary_start, bytes);
  if (options_.check_crcs && footer.summary_crc != 0) {
    Crc32 crc;
    crc.update(bytes.data(), bytes.size());
    crc.update(tail.data(), record_prefix_bytes + 16);  // the footer through summary_offset_start
    if (crc.value() != footer.summary_crc)
      throw McapError(footer_at, "Footer", "summary CRC " + hex32(footer.summary_crc) + " but the summary gives " + hex32(crc.value()));
  }
  uint64_t pos = 0;
  while (pos < bytes.size()) {
    const uint64_t at = footer.summary_start + pos;
    std::string name = "record";
    try {
      Decoder d(std::span<const uint8_t>(bytes).subspan(pos));
      const Prefix p = parse_prefix(d.bytes(record_prefix_bytes, "prefix"));
      name = opcode_name(p.opcode);
      Decoder c(d.bytes(p.length, "content"));
      switch (static_cast<Opcode>(p.opcode)) {
        case Opcode::Schema: {
          const Schema s = codec::decode_schema(c);
          check_schema(at, s, "Schema", "");
          if (s.id != 0) remember(summary.schemas, s, at, "Schema", "");
          break;
        }
        case Opcode::Channel: {
          const Channel ch = codec::decode_channel(c);
          if (ch.schema_id != 0 && !summary.schemas.count(ch.schema_id))
            throw McapError(at, "Channel", "channel " + ch.topic + " refers to schema " + std::to_string(ch.schema_id) + ", which the summary lacks");
          remember(summary.channels, ch, at, "Channel", "");
          break;
        }
        case Opcode::ChunkIndex: summary.chunk_indexes.push_back(codec::decode_chunk_index(c)); break;
        case Opcode::Statistics: summary.statistics = codec::decode_statistics(c); break;
        case Opcode::MetadataIndex: summary.metadata_indexes.push_back(codec::decode_metadata_index(c)); break;
        case Opcode::SummaryOffset: summary.summary_offsets.push_back(codec::decode_summary_offset(c)); break;
        default:
          if (!summary_opcode(p.opcode)) throw McapError(at, name, "is not allowed in the summary section");
      }
      pos += record_prefix_bytes + p.length;
    } catch (const FieldError& e) {
      throw McapError(at, name, e.what());
    }
  }
  return summary;
}

ScanResult Reader::scan(const std::function<void(const MessageView&)>& on_message, ScanMode mode) const {
  ScanResult result;
  const uint64_t size = source_->size_bytes();
  Crc32 data_crc, summary_crc;
  bool in_summary = false;
  uint64_t summary_start = 0;
  // The messages of the last chunk, per channel (their offsets), for the message indexes after it.
  std::map<uint16_t, std::multiset<uint64_t>> last_chunk;
  std::set<uint16_t> last_chunk_indexed;
  std::vector<uint8_t> prefix(record_prefix_bytes);
  std::vector<uint8_t> content;

  auto deliver = [&](const PendingMessage& m) {
    const Channel& ch = result.channels.at(m.header.channel_id);
    const auto s = result.schemas.find(ch.schema_id);
    Statistics& st = result.counted;
    st.message_start_time_ns = st.message_count == 0 ? m.header.log_time_ns : std::min(st.message_start_time_ns, m.header.log_time_ns);
    st.message_end_time_ns = std::max(st.message_end_time_ns, m.header.log_time_ns);
    ++st.message_count;
    ++st.channel_message_counts[m.header.channel_id];
    if (on_message) on_message(MessageView{ch, s == result.schemas.end() ? nullptr : &s->second, m.header, m.data});
  };
  auto check_message_indexes_done = [&](uint64_t at) {
    for (const auto& [channel, offsets] : last_chunk)
      if (!last_chunk_indexed.count(channel))
        throw McapError(at, "MessageIndex", "the chunk before has messages on channel " + std::to_string(channel) + " but no message index for it");
    last_chunk.clear();
    last_chunk_indexed.clear();
  };

  try {
    if (size < magic.size())
      throw McapError(0, "Magic", "the file has " + std::to_string(size) + " bytes, fewer than the 8 of the magic");
    std::vector<uint8_t> head(magic.size());
    source_->read(0, head);
    if (!std::equal(magic.begin(), magic.end(), head.begin()))
      throw McapError(0, "Magic", "not an MCAP file: starts with " + hex_bytes(head) + ", not " + hex_bytes(magic));
    data_crc.update(head.data(), head.size());
    uint64_t pos = magic.size();
    bool first = true;
    while (true) {
      if (pos == size)
        throw McapError(pos, in_summary ? "summary" : "data section", "the file ends here without a Footer (truncated)");
      if (size - pos < record_prefix_bytes)
        throw McapError(pos, "record", "truncated: " + std::to_string(size - pos) + " bytes left, a record takes at least 9");
      source_->read(pos, prefix);
      const Prefix p = parse_prefix(prefix);
      const std::string name = opcode_name(p.opcode);
      if (p.opcode == 0) throw McapError(pos, "record", "opcode 0x00 is invalid");
      if (p.length > size - pos - record_prefix_bytes)
        throw McapError(pos, name, "claims " + std::to_string(p.length) + " content bytes, the file has " +
                                       std::to_string(size - pos - record_prefix_bytes) + " left (truncated)");
      content.resize(p.length);
      source_->read(pos + record_prefix_bytes, content);
      const uint64_t end = pos + record_prefix_bytes + p.length;
      const auto op = static_cast<Opcode>(p.opcode);
      if (first && op != Opcode::Header) throw McapError(pos, name, "the first record must be the Header");
      if (!first && op == Opcode::Header) throw McapError(pos, name, "a second Header");
      if (op != Opcode::MessageIndex && !last_chunk.empty()) check_message_indexes_done(pos);
      try {
        Decoder d(content);
        if (op == Opcode::Footer) {
          const Footer f = codec::decode_footer(d);
          if (end + magic.size() != size)
            throw McapError(pos, name, "the Footer must be followed by the closing magic and nothing else (" +
                                           std::to_string(size - end) + " bytes follow)");
          std::vector<uint8_t> tail(magic.size());
          source_->read(end, tail);
          if (!std::equal(magic.begin(), magic.end(), tail.begin()))
            throw McapError(end, "Magic", "the closing magic is " + hex_bytes(tail));
          if (f.summary_start != 0 && f.summary_start != summary_start)
            throw McapError(pos, name, "summary_start " + std::to_string(f.summary_start) + " but the summary starts at " + std::to_string(summary_start));
          if (f.summary_start != 0 && f.summary_crc != 0 && options_.check_crcs) {
            summary_crc.update(prefix.data(), prefix.size());
            summary_crc.update(content.data(), 16);
            if (summary_crc.value() != f.summary_crc)
              throw McapError(pos, name, "summary CRC " + hex32(f.summary_crc) + " but the summary gives " + hex32(summary_crc.value()));
          }
          result.complete = true;
          break;
        }
        if (!in_summary) {
          switch (op) {
            case Opcode::Header: result.header = codec::decode_header(d); break;
            case Opcode::Schema: {
              const Schema s = codec::decode_schema(d);
              check_schema(pos, s, "Schema", "");
              if (s.id != 0) remember(result.schemas, s, pos, "Schema", "");
              break;
            }
            case Opcode::Channel: {
              const Channel ch = codec::decode_channel(d);
              if (ch.schema_id != 0 && !result.schemas.count(ch.schema_id))
                throw McapError(pos, name, "channel " + ch.topic + " refers to schema " + std::to_string(ch.schema_id) + ", not defined before");
              remember(result.channels, ch, pos, "Channel", "");
              break;
            }
            case Opcode::Message: {
              PendingMessage m{codec::decode_message_header(d), {}, 0};
              m.data = d.rest();
              if (!result.channels.count(m.header.channel_id))
                throw McapError(pos, name, "on channel " + std::to_string(m.header.channel_id) + ", not defined before");
              deliver(m);
              break;
            }
            case Opcode::Chunk: {
              const codec::ChunkHeader h = codec::decode_chunk_header(d);
              const uint64_t n = d.u64("records length");
              const auto compressed = d.bytes(n, "records");
              if (h.compression != "" && h.compression != "zstd" && h.compression != "lz4")
                throw McapError(pos, name, "unknown compression '" + h.compression + "' (this reader knows '', zstd, lz4)");
              if (h.uncompressed_size > options_.max_chunk_bytes)
                throw McapError(pos, name, "uncompressed size " + std::to_string(h.uncompressed_size) + " bytes is above this reader's limit of " +
                                               std::to_string(options_.max_chunk_bytes));
              std::vector<uint8_t> records;
              try {
                records = decompress(*parse_compression(h.compression), compressed, h.uncompressed_size);
              } catch (const CompressionError& e) {
                throw McapError(pos, name, e.what());
              }
              if (options_.check_crcs && h.uncompressed_crc != 0) {
                const uint32_t crc = crc32(records.data(), records.size());
                if (crc != h.uncompressed_crc)
                  throw McapError(pos, name, "uncompressed CRC " + hex32(h.uncompressed_crc) + " but the records give " + hex32(crc));
              }
              // The records inside: schemas and channels are kept, messages delivered once all check.
              std::vector<PendingMessage> messages;
              uint64_t in = 0;
              while (in < records.size()) {
                std::string inner = "record";
                try {
                  Decoder r(std::span<const uint8_t>(records).subspan(in));
                  const Prefix ip = parse_prefix(r.bytes(record_prefix_bytes, "prefix"));
                  inner = opcode_name(ip.opcode);
                  Decoder c(r.bytes(ip.length, "content"));
                  const std::string where = "in the chunk at uncompressed byte " + std::to_string(in) + ": ";
                  switch (static_cast<Opcode>(ip.opcode)) {
                    case Opcode::Schema: {
                      const Schema s = codec::decode_schema(c);
                      check_schema(pos, s, "Chunk", where);
                      if (s.id != 0) remember(result.schemas, s, pos, "Chunk", where + "Schema ");
                      break;
                    }
                    case Opcode::Channel: {
                      const Channel ch = codec::decode_channel(c);
                      if (ch.schema_id != 0 && !result.schemas.count(ch.schema_id))
                        throw McapError(pos, name, where + "Channel " + ch.topic + " refers to schema " + std::to_string(ch.schema_id) + ", not defined before");
                      remember(result.channels, ch, pos, "Chunk", where + "Channel ");
                      break;
                    }
                    case Opcode::Message: {
                      PendingMessage m{codec::decode_message_header(c), {}, in};
                      m.data = c.rest();
                      if (!result.channels.count(m.header.channel_id))
                        throw McapError(pos, name, where + "Message on channel " + std::to_string(m.header.channel_id) + ", not defined before");
                      if (m.header.log_time_ns < h.message_start_time_ns || m.header.log_time_ns > h.message_end_time_ns)
                        throw McapError(pos, name, where + "Message log time " + std::to_string(m.header.log_time_ns) +
                                                       " outside the chunk's [message_start_time, message_end_time]");
                      messages.push_back(m);
                      break;
                    }
                    default:
                      if (ip.opcode == 0) throw McapError(pos, name, where + "opcode 0x00 is invalid");
                      break;  // other records in chunks are for future versions: skipped
                  }
                  in += record_prefix_bytes + ip.length;
                } catch (const FieldError& e) {
                  throw McapError(pos, name, "in the chunk at uncompressed byte " + std::to_string(in) + ", " + inner + ": " + e.what());
                }
              }
              for (const auto& m : messages) last_chunk[m.header.channel_id].insert(m.chunk_offset);
              ++result.counted.chunk_count;
              for (const auto& m : messages) deliver(m);
              break;
            }
            case Opcode::MessageIndex: {
              const codec::MessageIndexRecord mi = codec::decode_message_index(d);
              const auto it = last_chunk.find(mi.channel_id);
              std::multiset<uint64_t> offsets;
              for (const auto& e : mi.entries) offsets.insert(e.second);
              if (it == last_chunk.end() ? !offsets.empty() : offsets != it->second)
                throw McapError(pos, name, "channel " + std::to_string(mi.channel_id) + ": " + std::to_string(mi.entries.size()) +
                                               " entries do not match the chunk's " +
                                               std::to_string(it == last_chunk.end() ? 0 : it->second.size()) + " messages on it");
              last_chunk_indexed.insert(mi.channel_id);
              break;
            }
            case Opcode::Metadata: result.metadata.push_back(codec::decode_metadata(d)); ++result.counted.metadata_count; break;
            case Opcode::Attachment: break;
            case Opcode::DataEnd: {
              const uint32_t crc = d.u32("data_section_crc");
              if (options_.check_crcs && crc != 0 && crc != data_crc.value())
                throw McapError(pos, name, "data section CRC " + hex32(crc) + " but the data section gives " + hex32(data_crc.value()));
              in_summary = true;
              summary_start = end;
              break;
            }
            default:
              if (p.opcode < 0x80) throw McapError(pos, name, "is not allowed in the data section");
              break;  // a private record
          }
          result.good_data_end = end;
        } else {
          switch (op) {
            case Opcode::Schema: {
              const Schema s = codec::decode_schema(d);
              check_schema(pos, s, "Schema", "");
              if (s.id != 0) remember(result.schemas, s, pos, "Schema", "summary: ");
              break;
            }
            case Opcode::Channel: remember(result.channels, codec::decode_channel(d), pos, "Channel", "summary: "); break;
            case Opcode::Statistics: {
              const Statistics st = codec::decode_statistics(d);
              if (st.message_count != result.counted.message_count)
                throw McapError(pos, name, "message_count " + std::to_string(st.message_count) + " but the data section holds " +
                                               std::to_string(result.counted.message_count));
              if (!st.channel_message_counts.empty() && st.channel_message_counts != result.counted.channel_message_counts)
                throw McapError(pos, name, "channel_message_counts differ from the messages of the data section");
              break;
            }
            default:
              if (!summary_opcode(p.opcode)) throw McapError(pos, name, "is not allowed in the summary section");
              (void)d;
          }
          summary_crc.update(prefix.data(), prefix.size());
          summary_crc.update(content.data(), content.size());
        }
      } catch (const FieldError& e) {
        throw McapError(pos, name, e.what());
      }
      if (!in_summary || op == Opcode::DataEnd) {
        data_crc.update(prefix.data(), prefix.size());
        data_crc.update(content.data(), content.size());
      }
      first = false;
      pos = end;
    }
  } catch (const McapError& e) {
    if (mode == ScanMode::Strict) throw;
    result.error = e;
  } catch (const FileError& e) {
    if (mode == ScanMode::Strict) throw McapError(0, "file", e.what());
    result.error = McapError(0, "file", e.what());
  }
  return result;
}

}  // namespace conbe::mcap
