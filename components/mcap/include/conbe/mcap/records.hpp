#pragma once
// The records of an MCAP file (foxglove/mcap, website/docs/spec/index.md), as conbe writes and reads
// them. Only the fields; the byte layout is in record_codec.hpp. Times are uint64 nanoseconds
// (conbe: since the Unix epoch, as rosbag2 stores them).

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace conbe::mcap {

/// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': major version 0, at the start and the end of every file.
inline constexpr std::array<uint8_t, 8> magic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

/// "Chunk", "Footer", ... or "opcode 0x42" for an opcode the spec does not define.
[[nodiscard]] std::string opcode_name(uint8_t opcode);

/// A record's place in the file: opcode (1 byte), content length (uint64), content.
inline constexpr uint64_t record_prefix_bytes = 9;

struct Header {
  std::string profile;  // "ros2"
  std::string library;
};

struct Footer {
  uint64_t summary_start = 0;         // 0: no summary section
  uint64_t summary_offset_start = 0;  // 0: no summary offset section
  uint32_t summary_crc = 0;           // CRC32 from summary_start through summary_offset_start; 0: none
};

struct Schema {
  uint16_t id = 0;  // never 0
  std::string name;      // "conbe_msgs/msg/EmotionState"
  std::string encoding;  // "ros2msg"
  std::string data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;  // 0: no schema
  std::string topic;             // "/conbe/emotion"
  std::string message_encoding;  // "cdr"
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel&) const = default;
};

struct MessageHeader {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0;      // when the recorder received it
  uint64_t publish_time_ns = 0;  // the frame stamp; the log time when the message has none
};

struct ChunkIndex {
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;  // the whole Chunk record, prefix included
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
  bool operator==(const Metadata&) const = default;
};

struct MetadataIndex {
  uint64_t offset = 0;
  uint64_t length = 0;
  std::string name;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

}  // namespace conbe::mcap
