#pragma once
// A serialized sample (raw_message.hpp) decoded into the JSON form conbe-monitor prints, for tools
// that read recorded bytes back (conbe-mcap cat). Only the runtime knows how to decode a type.

#include "conbe/runtime/raw_message.hpp"

#include <string>

namespace conbe::rt {

/// Throws std::invalid_argument when the runtime does not know `dds_type_name` or the bytes do not
/// decode as that type.
[[nodiscard]] std::string raw_to_json(const std::string& dds_type_name, const RawMessage& msg);

}  // namespace conbe::rt
