#pragma once
// Which topics a recording keeps: all, or those matching one of the `--topics` patterns (shell
// wildcards on the ROS topic name: "/conbe/*", "/conbe/features/?ead", "/diagnostics").

#include <string>
#include <vector>

namespace conbe::record {

class TopicFilter {
 public:
  explicit TopicFilter(std::vector<std::string> patterns);  // empty: every topic
  [[nodiscard]] bool matches(const std::string& ros_topic) const;

 private:
  std::vector<std::string> patterns_;
};

/// "rt/conbe/emotion" -> "/conbe/emotion"; nothing for DDS topics that are no ROS topics.
[[nodiscard]] std::string ros_topic_of(const std::string& dds_topic);

}  // namespace conbe::record
