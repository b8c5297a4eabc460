#pragma once
// Which topics a recorder keeps: all, or those matching one of its patterns (shell wildcards on the
// ROS topic name: "/conbe/*", "/conbe/features/?ead", "/diagnostics"). conbe-record, replay's
// --inputs and conbe-mcap filter with it; the runtime announces a recorder's filter with its
// participant (NodeOptions::records), so that a component about to publish its first sample can
// wait for the recorder's readers (Node::wait_until_paired).

#include <string>
#include <vector>

namespace conbe::rt {

class TopicFilter {
 public:
  explicit TopicFilter(std::vector<std::string> patterns);  // empty: every topic
  [[nodiscard]] bool matches(const std::string& ros_topic) const;
  /// The patterns, absolute ("features/*" is "/conbe/features/*"); none: every topic.
  [[nodiscard]] const std::vector<std::string>& patterns() const { return patterns_; }

  /// The patterns joined by `separator` ("/conbe/features/*, /diagnostics"), "*" for every topic.
  [[nodiscard]] std::string joined(const std::string& separator) const;
  /// The filter as one text (the conbe.records participant property), and back: the patterns one a
  /// line, "*" for every topic.
  [[nodiscard]] std::string announced() const { return joined("\n"); }
  [[nodiscard]] static TopicFilter from_announced(const std::string& text);

 private:
  std::vector<std::string> patterns_;
};

/// "rt/conbe/emotion" -> "/conbe/emotion"; nothing for DDS topics that are no ROS topics.
[[nodiscard]] std::string ros_topic_of(const std::string& dds_topic);

}  // namespace conbe::rt
