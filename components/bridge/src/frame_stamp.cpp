#include "conbe/bridge/frame_stamp.hpp"

#include <sstream>

namespace conbe::bridge {

StampField stamp_field(const std::string& ros2msg_text) {
  std::istringstream in(ros2msg_text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("====", 0) == 0) break;  // the dependencies begin: the root has no field
    const auto hash = line.find('#');
    const std::string code = line.substr(0, hash);
    std::istringstream words(code);
    std::string type, name;
    if (!(words >> type >> name)) continue;          // blank or comment line
    if (code.find('=') != std::string::npos) continue;  // a constant ("byte OK=0") or a default
    if (type == "conbe_msgs/FrameRef" || type == "FrameRef") return StampField::FrameRef;
    if (type == "std_msgs/Header" || type == "Header") return StampField::Header;
    return StampField::None;
  }
  return StampField::None;
}

std::optional<uint64_t> read_stamp_ns(std::span<const uint8_t> cdr) {
  // Encapsulation header: 0x00 0x00 plain CDR big endian, 0x00 0x01 little endian (XCDR1, @final).
  if (cdr.size() < 12 || cdr[0] != 0 || cdr[1] > 1) return std::nullopt;
  const bool little = cdr[1] == 1;
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) {
      const uint32_t byte = cdr[at + (little ? i : 3 - i)];
      v |= byte << (8 * i);
    }
    return v;
  };
  const auto sec = static_cast<int32_t>(u32(4));
  const uint32_t nanosec = u32(8);
  if (sec < 0 || nanosec >= 1000000000u) return std::nullopt;
  return static_cast<uint64_t>(sec) * 1000000000ull + nanosec;
}

}  // namespace conbe::bridge
