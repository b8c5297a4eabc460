#pragma once
// Whether a `ros2msg` schema (a .msg text with its dependencies after lines of '=' and `MSG: pkg/Name`,
// the layout rosbag2 writes) parses: each line a field `type name [default]` or a constant
// `type NAME=value`, types primitive or defined in the text. The reader refuses a file whose schema
// does not, so a recording is never accepted that Foxglove or `ros2 bag` could not decode.

#include <optional>
#include <string>

namespace conbe::mcap {

/// Nothing if `text` parses; otherwise "line N: ..." (N counted in `text` from 1).
[[nodiscard]] std::optional<std::string> ros2msg_problem(const std::string& text);

}  // namespace conbe::mcap
