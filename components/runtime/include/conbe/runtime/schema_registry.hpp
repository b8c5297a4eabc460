#pragma once
// The schema of every topic type: its ROS 2 .msg definition with its dependencies appended (schema
// encoding `ros2msg`, as Foxglove and rosbag2 use), derived at build time from the IDL files of idl/
// (see ros2msg.hpp), so no definition is written twice.

#include <string>
#include <vector>

namespace conbe::rt {

struct Schema {
  std::string ros_name;  // "conbe_msgs/msg/Features"
  std::string dds_name;  // "conbe_msgs::msg::dds_::Features_", the DDS type name on the wire
  std::string encoding;  // "ros2msg"
  std::string text;      // the .msg text, then each used type after "=====...\nMSG: pkg/Name"
};

/// Every struct of idl/, sorted by ROS name.
[[nodiscard]] const std::vector<Schema>& all_schemas();
/// By DDS type name or ROS name ("conbe_msgs/msg/Features" or "conbe_msgs/Features"); nullptr if unknown.
[[nodiscard]] const Schema* find_schema(const std::string& name);

}  // namespace conbe::rt
