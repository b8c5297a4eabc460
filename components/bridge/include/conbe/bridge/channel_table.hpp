#pragma once
// The channels conbe-bridge advertises: one per (DDS topic, DDS type) that has a publisher on the
// graph and a schema in the registry. The table follows the graph: update() takes the whole current
// set of published topics and says what appeared and what went. A channel that comes back with the
// same topic and type gets its old id again (the spec allows it only for an identical channel, and
// the schema of a type never changes while the bridge runs), so a client's cached schema stays valid.

#include "conbe/bridge/frame_stamp.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace conbe::bridge {

/// A topic seen on the DDS graph with at least one publisher other than the bridge.
struct PublishedTopic {
  std::string dds_topic;  // "rt/conbe/emotion"
  std::string dds_type;   // "conbe_msgs::msg::dds_::EmotionState_"
  bool reliable = true;          // every publisher is reliable
  bool transient_local = false;  // every publisher is latched
};

struct Channel {
  uint32_t id = 0;
  std::string topic;        // the ROS name clients see: "/conbe/emotion"
  std::string dds_topic;
  std::string dds_type;
  std::string schema_name;  // "conbe_msgs/msg/EmotionState"
  std::string schema;       // ros2msg text with its dependencies
  StampField stamp = StampField::None;
  bool reliable = true;
  bool transient_local = false;
};

/// What a schema registry answers for a DDS type name or a ROS name: both names and the ros2msg text.
struct SchemaText {
  std::string ros_name;  // "conbe_msgs/msg/EmotionState"
  std::string dds_name;  // "conbe_msgs::msg::dds_::EmotionState_"
  std::string text;
};

class ChannelTable {
 public:
  using SchemaLookup = std::optional<SchemaText> (*)(const std::string& dds_type);
  explicit ChannelTable(SchemaLookup lookup) : lookup_(lookup) {}

  struct Update {
    std::vector<Channel> added;
    std::vector<uint32_t> removed;
    std::vector<PublishedTopic> without_schema;  // newly seen topics whose type the registry does not know
  };
  /// `topics`: every topic published now. Topics outside ROS's "rt/" namespace are not advertised.
  Update update(const std::vector<PublishedTopic>& topics);

  [[nodiscard]] const Channel* find(uint32_t id) const;
  [[nodiscard]] std::vector<Channel> channels() const;  // the live ones, by id
  /// The registry's answer for a DDS type or ROS name.
  [[nodiscard]] std::optional<SchemaText> lookup(const std::string& name) const { return lookup_(name); }

 private:
  Channel channel_for(const std::pair<std::string, std::string>& key, const PublishedTopic& t, uint32_t id);

  SchemaLookup lookup_;
  std::map<uint32_t, Channel> known_;  // every channel ever advertised, by id
  std::map<std::pair<std::string, std::string>, uint32_t> ids_;  // (topic, type) -> id, kept for ever
  std::map<std::pair<std::string, std::string>, bool> refused_;  // reported once
  std::map<uint32_t, Channel> live_;
  uint32_t next_id_ = 1;
};

/// "rt/conbe/emotion" -> "/conbe/emotion"; empty for a topic outside ROS's "rt/" prefix.
[[nodiscard]] std::string ros_topic_name(const std::string& dds_topic);

}  // namespace conbe::bridge
