#pragma once
// Topics as bytes: a sample of any topic type as it travels on the wire, without decoding it, for
// tools that forward or record every topic (a Foxglove bridge, a recorder). The type is known only
// by its DDS name; its ros2msg schema is in schema_registry.hpp.

#include "conbe/runtime/type_support.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace conbe::rt {

/// One serialized sample: CDR with its 4-byte encapsulation header first (as rosbag2 stores it and
/// Foxglove's `cdr` message encoding expects).
struct RawMessage {
  std::vector<uint8_t> cdr;
};

/// The type support of `dds_type_name` as bytes. Its maximum size is that of the typed support when
/// the runtime knows the type, so a raw writer and a typed one reserve the same.
[[nodiscard]] TypeInfo raw_type_info(const std::string& dds_type_name);

}  // namespace conbe::rt
