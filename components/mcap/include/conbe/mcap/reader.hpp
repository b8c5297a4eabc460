#pragma once
// Reads and checks an MCAP file (foxglove/mcap spec). Any input, however broken, gives either what it
// holds or an McapError naming the byte offset and the record where it went wrong; never a crash, an
// unbounded allocation or a read outside the input (the fuzz target feeds it random bytes).
//
//   read_summary(): the footer and the summary section only (fast on a large file: conbe-mcap info);
//   scan():         every record from the start: magic, record lengths, order, the data section's and
//                   the summary's CRCs, each chunk's decompressed size and CRC, message indexes
//                   against the chunk's messages, channels and schemas (ros2msg ones must parse).

#include "conbe/mcap/file_descriptor.hpp"
#include "conbe/mcap/records.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::mcap {

class McapError : public std::runtime_error {
 public:
  /// "offset 1234, Chunk: uncompressed CRC 0x... but the records give 0x..."
  McapError(uint64_t offset, std::string record, const std::string& problem);
  [[nodiscard]] uint64_t offset() const { return offset_; }
  [[nodiscard]] const std::string& record() const { return record_; }
  [[nodiscard]] const std::string& problem() const { return problem_; }

 private:
  uint64_t offset_;
  std::string record_;
  std::string problem_;
};

/// Where the bytes come from: a file (pread) or memory (tests, the fuzz target).
class Source {
 public:
  virtual ~Source() = default;
  [[nodiscard]] virtual uint64_t size_bytes() const = 0;
  /// Exactly `out.size()` bytes at `offset`; the caller checks the range against size_bytes().
  virtual void read(uint64_t offset, std::span<uint8_t> out) const = 0;
};

[[nodiscard]] std::unique_ptr<Source> file_source(const std::string& path);  // throws FileError
[[nodiscard]] std::unique_ptr<Source> memory_source(std::vector<uint8_t> bytes);

struct ReaderOptions {
  uint64_t max_chunk_bytes = uint64_t{1} << 30;  // a chunk claiming more (uncompressed) is refused
  bool check_crcs = true;
};

struct Summary {
  Header header;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;
  std::optional<Statistics> statistics;
  std::vector<MetadataIndex> metadata_indexes;
  std::vector<SummaryOffset> summary_offsets;
  uint64_t file_bytes = 0;
};

struct MessageView {
  const Channel& channel;
  const Schema* schema;  // nullptr: schema id 0
  MessageHeader header;
  std::span<const uint8_t> data;
};

struct ScanResult {
  Header header;
  std::map<uint16_t, Schema> schemas;
  std::map<uint16_t, Channel> channels;
  std::vector<Metadata> metadata;
  Statistics counted;       // what the scan found (messages, chunks, times, per-channel counts)
  bool complete = false;    // DataEnd, the summary and the footer were read and checked
  /// Salvage mode: the first problem, where the scan stopped (nothing when the file is complete).
  std::optional<McapError> error;
  /// The end of the last whole data-section record that checked (Salvage: what a recovery keeps).
  uint64_t good_data_end = 0;
};

enum class ScanMode {
  Strict,   // the first problem throws McapError
  Salvage,  // the first problem ends the scan: everything before it is delivered, the error returned
};

class Reader {
 public:
  explicit Reader(std::unique_ptr<Source> source, ReaderOptions options = {});
  /// Throws FileError when the file cannot be opened.
  [[nodiscard]] static Reader open(const std::string& path, ReaderOptions options = {});

  /// The summary section through the footer. Nothing when the file has none (summary_start 0);
  /// McapError when the magic, the footer, the summary CRC or a summary record is bad.
  [[nodiscard]] std::optional<Summary> read_summary() const;
  /// Every record from the start; `on_message` gets each message of each chunk once the whole chunk
  /// (decompression, CRC, records, message indexes) has checked, and each message outside chunks.
  ScanResult scan(const std::function<void(const MessageView&)>& on_message, ScanMode mode = ScanMode::Strict) const;

  [[nodiscard]] uint64_t size_bytes() const { return source_->size_bytes(); }

 private:
  std::unique_ptr<Source> source_;
  ReaderOptions options_;
};

}  // namespace conbe::mcap
