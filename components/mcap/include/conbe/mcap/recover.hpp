#pragma once
// Recovery of a recording whose writer died (SIGKILL, power loss): every message of every whole chunk
// (whose CRC checks) is rewritten, with its schemas, channels and metadata, into a complete file with
// a summary. What the dead writer had not finished (the last chunk, at most) is lost, and said so.

#include "conbe/mcap/writer.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace conbe::mcap {

struct RecoveryReport {
  uint64_t messages = 0;
  uint64_t chunks = 0;
  uint64_t kept_input_bytes = 0;  // the input up to the end of its last good record
  uint64_t input_bytes = 0;
  std::optional<std::string> stopped_at;  // the problem that ended the input (nothing: it was complete)
};

/// Reads `input` as far as it checks and writes `output` (may be the same path: written beside it and
/// renamed over it). Throws McapError when not even the magic and header are there, FileError when a
/// file cannot be read or written.
RecoveryReport recover(const std::string& input, const std::string& output, WriterOptions options);

}  // namespace conbe::mcap
