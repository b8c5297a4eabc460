#include "conbe/runtime/schema_registry.hpp"

#include "conbe/runtime/ros2msg.hpp"

#include <algorithm>
#include <utility>

namespace conbe::msgs {
const std::vector<std::pair<std::string, std::string>>& idl_sources();  // idl/embed_idl.cmake
}

namespace conbe::rt {

const std::vector<Schema>& all_schemas() {
  static const std::vector<Schema> schemas = [] {
    std::vector<ros2msg::Struct> structs;
    for (const auto& [file, text] : conbe::msgs::idl_sources()) {
      auto parsed = ros2msg::parse_idl(text, "idl/" + file);
      structs.insert(structs.end(), parsed.begin(), parsed.end());
    }
    std::vector<Schema> out;
    const auto texts = ros2msg::schemas(structs);
    for (const auto& s : structs) out.push_back({s.ros_name(), s.dds_name(), "ros2msg", texts.at(s.ros_name())});
    std::sort(out.begin(), out.end(), [](const Schema& a, const Schema& b) { return a.ros_name < b.ros_name; });
    return out;
  }();
  return schemas;
}

const Schema* find_schema(const std::string& name) {
  std::string ros_name = name;
  if (const auto slash = name.find('/'); slash != std::string::npos && name.find("/msg/") == std::string::npos)
    ros_name = name.substr(0, slash) + "/msg" + name.substr(slash);  // "pkg/Name" -> "pkg/msg/Name"
  for (const Schema& s : all_schemas())
    if (s.ros_name == ros_name || s.dds_name == name) return &s;
  return nullptr;
}

}  // namespace conbe::rt
