#include "conbe/bridge/channel_table.hpp"

#include <set>

namespace conbe::bridge {

std::string ros_topic_name(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/", 0) != 0 || dds_topic.size() <= 3) return "";
  return dds_topic.substr(2);
}

ChannelTable::Update ChannelTable::update(const std::vector<PublishedTopic>& topics) {
  Update update;
  std::set<uint32_t> now;
  for (const auto& t : topics) {
    const std::string topic = ros_topic_name(t.dds_topic);
    if (topic.empty()) continue;
    const auto key = std::make_pair(t.dds_topic, t.dds_type);
    if (auto it = ids_.find(key); it != ids_.end()) {
      now.insert(it->second);
      if (!live_.count(it->second)) {
        Channel c = channel_for(key, t, it->second);
        live_[c.id] = c;
        update.added.push_back(c);
      }
      continue;
    }
    const auto schema = lookup_(t.dds_type);
    if (!schema) {
      if (!refused_[key]) update.without_schema.push_back(t);
      refused_[key] = true;
      continue;
    }
    Channel c;
    c.id = next_id_++;
    c.topic = topic;
    c.dds_topic = t.dds_topic;
    c.dds_type = t.dds_type;
    c.schema_name = schema->ros_name;
    c.schema = schema->text;
    c.stamp = stamp_field(schema->text);
    c.reliable = t.reliable;
    c.transient_local = t.transient_local;
    ids_[key] = c.id;
    known_[c.id] = c;
    live_[c.id] = c;
    now.insert(c.id);
    update.added.push_back(c);
  }
  for (auto it = live_.begin(); it != live_.end();) {
    if (now.count(it->first)) {
      ++it;
      continue;
    }
    update.removed.push_back(it->first);
    it = live_.erase(it);
  }
  return update;
}

Channel ChannelTable::channel_for(const std::pair<std::string, std::string>&, const PublishedTopic& t, uint32_t id) {
  Channel c = known_.at(id);
  // The QoS of the publishers now (the reader the caller makes must match them).
  c.reliable = t.reliable;
  c.transient_local = t.transient_local;
  known_[id] = c;
  return c;
}

const Channel* ChannelTable::find(uint32_t id) const {
  const auto it = live_.find(id);
  return it == live_.end() ? nullptr : &it->second;
}

std::vector<Channel> ChannelTable::channels() const {
  std::vector<Channel> out;
  for (const auto& [id, c] : live_) out.push_back(c);
  return out;
}

}  // namespace conbe::bridge
