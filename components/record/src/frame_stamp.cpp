#include "conbe/record/frame_stamp.hpp"

#include <map>
#include <set>
#include <sstream>

namespace conbe::record {

namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// "pkg/msg/Name" or "pkg/Name" -> "pkg/Name".
std::string short_name(std::string t) {
  if (const size_t m = t.find("/msg/"); m != std::string::npos) t.erase(m, 4);
  return t;
}

}  // namespace

bool starts_with_stamp(const std::string& ros_name, const std::string& schema) {
  if (short_name(ros_name) == "builtin_interfaces/Time") return true;
  // The type of each definition's first field (the root's under ""), in the rosbag2 layout.
  std::map<std::string, std::string> first_field;
  std::string current;
  bool expect_msg = false;
  std::istringstream in(schema);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.size() >= 3 && line.find_first_not_of('=') == std::string::npos) {
      expect_msg = true;
      continue;
    }
    if (expect_msg && line.rfind("MSG:", 0) == 0) {
      current = short_name(trim(line.substr(4)));
      expect_msg = false;
      continue;
    }
    if (line.empty() || line[0] == '#' || first_field.count(current)) continue;
    const std::string type = line.substr(0, line.find_first_of(" \t"));
    const std::string rest = line.substr(type.size());
    if (rest.find('=') != std::string::npos && rest.find('=') < rest.find('#')) continue;  // a constant
    first_field[current] = short_name(type);
  }
  std::string t = "";
  std::set<std::string> seen;
  while (first_field.count(t) && seen.insert(t).second) {
    t = first_field[t];
    if (t == "builtin_interfaces/Time") return true;
    if (t == "Header") t = "std_msgs/Header";
  }
  return false;
}

std::optional<uint64_t> leading_stamp_ns(std::span<const uint8_t> cdr) {
  if (cdr.size() < 12 || cdr[0] != 0 || cdr[1] > 1) return std::nullopt;  // CDR_BE (0x0000) or CDR_LE (0x0001)
  const bool little = cdr[1] == 1;
  auto u32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v |= static_cast<uint32_t>(cdr[at + i]) << (8 * (little ? i : 3 - i));
    return v;
  };
  const auto sec = static_cast<int32_t>(u32(4));
  const uint32_t nanosec = u32(8);
  if (sec < 0 || nanosec >= 1'000'000'000u) return std::nullopt;
  return static_cast<uint64_t>(sec) * 1'000'000'000u + nanosec;
}

}  // namespace conbe::record
