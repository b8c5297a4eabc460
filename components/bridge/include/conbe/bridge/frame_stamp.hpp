#pragma once
// The time of a sample, read from its serialized CDR without decoding the rest. Pipeline messages
// start with a conbe_msgs/FrameRef whose header stamp is the camera frame's time (the only time
// conbe computes from, so a replay at 10x gives replay time); the standard types start with a
// std_msgs/Header, whose stamp is whatever the publisher put there (the heartbeat's is wall clock).

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace conbe::bridge {

enum class StampField {
  None,      // the type has no leading stamp
  FrameRef,  // first field conbe_msgs/FrameRef: a frame time
  Header,    // first field std_msgs/Header: the publisher's stamp
};

/// From the type's ros2msg text: what its first field is.
[[nodiscard]] StampField stamp_field(const std::string& ros2msg_text);

/// The stamp (builtin_interfaces/Time, the first 8 bytes after the 4-byte encapsulation header) in
/// nanoseconds; nullopt when the sample is too short, not plain CDR, or the time is negative.
[[nodiscard]] std::optional<uint64_t> read_stamp_ns(std::span<const uint8_t> cdr);

}  // namespace conbe::bridge
