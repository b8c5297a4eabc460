#include "conbe/bridge/bridge.hpp"

#include "conbe/bridge/framing.hpp"

#include <limits>

namespace conbe::bridge {

using nlohmann::json;

struct Bridge::ClientChannel {
  std::string dds_topic;
  std::string dds_type;
};

struct Bridge::Client {
  explicit Client(QueueLimits limits) : queue(limits) {}
  ClientQueue queue;
  std::map<uint32_t, uint32_t> subscriptions;  // subscription id -> channel id
  std::map<uint32_t, uint32_t> by_channel;     // channel id -> subscription id
  std::set<uint32_t> latest_only;              // subscription ids whose newest frame alone may wait
  std::map<uint32_t, ClientChannel> advertised;  // the client's own channels (client_publish)
  uint64_t reported_drops = 0;
  uint64_t reported_decimated = 0;
  uint64_t sent_data = 0;
  bool overflowed = false;  // its control queue overflowed: close it
};

namespace {

json advertise_message(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const auto& c : channels)
    list.push_back({{"id", c.id}, {"topic", c.topic}, {"encoding", "cdr"}, {"schemaName", c.schema_name},
                    {"schema", c.schema}, {"schemaEncoding", "ros2msg"}});
  return {{"op", "advertise"}, {"channels", list}};
}

/// A JSON number that is a uint32 (ids of the protocol).
std::optional<uint32_t> as_id(const json& j) {
  if (!j.is_number_integer() && !j.is_number_unsigned()) return std::nullopt;
  if (j.is_number_unsigned()) {
    const auto v = j.get<uint64_t>();
    if (v > std::numeric_limits<uint32_t>::max()) return std::nullopt;
    return static_cast<uint32_t>(v);
  }
  const auto v = j.get<int64_t>();
  if (v < 0 || v > static_cast<int64_t>(std::numeric_limits<uint32_t>::max())) return std::nullopt;
  return static_cast<uint32_t>(v);
}

std::string dds_topic_of(const std::string& ros_topic) {
  return ros_topic.rfind('/', 0) == 0 ? "rt" + ros_topic : "rt/" + ros_topic;
}

}  // namespace

Bridge::Bridge(BridgeOptions options, ChannelTable::SchemaLookup lookup)
    : options_(std::move(options)), table_(lookup) {}

Bridge::~Bridge() = default;

ClientId Bridge::connect() {
  std::lock_guard lock(mutex_);
  const ClientId id = next_client_++;
  auto client = std::make_unique<Client>(options_.queue);
  json capabilities = json::array({"time", "parameters"});
  json info = {{"op", "serverInfo"}, {"name", options_.name}, {"metadata", json::object()},
               {"sessionId", options_.session_id}};
  if (options_.client_publish) {
    capabilities.push_back("clientPublish");
    info["supportedEncodings"] = json::array({"cdr"});
  }
  info["capabilities"] = capabilities;
  control(*client, info);
  control(*client, advertise_message(table_.channels()));
  if (frame_time_ns_) client->queue.push_time(time_frame(*frame_time_ns_));
  clients_[id] = std::move(client);
  return id;
}

void Bridge::disconnect(ClientId client) {
  std::lock_guard lock(mutex_);
  clients_.erase(client);
}

Bridge::Client* Bridge::find(ClientId id) {
  const auto it = clients_.find(id);
  return it == clients_.end() ? nullptr : it->second.get();
}

void Bridge::control(Client& c, const json& msg) {
  // A client that sent something the dump cannot take (invalid UTF-8 in a name) still gets an answer.
  if (!c.queue.push_control(msg.dump(-1, ' ', false, json::error_handler_t::replace))) c.overflowed = true;
}

void Bridge::status(Client& c, int level, const std::string& message, const std::string& id) {
  json s = {{"op", "status"}, {"level", level}, {"message", message}};
  if (!id.empty()) s["id"] = id;
  control(c, s);
}

Reply Bridge::on_text(ClientId client, std::string_view text) {
  std::lock_guard lock(mutex_);
  Reply reply;
  Client* c = find(client);
  if (!c) return reply;
  const json msg = json::parse(text.begin(), text.end(), nullptr, false);
  if (msg.is_discarded()) {
    status(*c, 2, "malformed JSON (" + std::to_string(text.size()) + " bytes): ignored");
  } else if (!msg.is_object() || !msg.contains("op") || !msg["op"].is_string()) {
    status(*c, 2, "a text message must be a JSON object with a string \"op\": ignored");
  } else {
    handle(*c, msg, reply);
  }
  reply.close = c->overflowed;
  return reply;
}

void Bridge::handle(Client& c, const json& msg, Reply& reply) {
  const std::string op = msg["op"].get<std::string>();
  if (op == "subscribe") return subscribe(c, msg);
  if (op == "unsubscribe") return unsubscribe(c, msg);
  if (op == "advertise") return client_advertise(c, msg);
  if (op == "unadvertise") return client_unadvertise(c, msg);
  if (op == "getParameters") return get_parameters(c, msg);
  if (op == "setParameters") {
    status(c, 2, "parameters are read-only here (set them in the component's parameter file)");
    return;
  }
  static_cast<void>(reply);
  status(c, 2, "unsupported op \"" + op + "\" (capabilities: see serverInfo)");
}

void Bridge::subscribe(Client& c, const json& msg) {
  if (!msg.contains("subscriptions") || !msg["subscriptions"].is_array()) {
    status(c, 2, "subscribe: \"subscriptions\" must be an array");
    return;
  }
  for (const auto& s : msg["subscriptions"]) {
    const auto sub_id = s.is_object() && s.contains("id") ? as_id(s["id"]) : std::nullopt;
    const auto channel_id = s.is_object() && s.contains("channelId") ? as_id(s["channelId"]) : std::nullopt;
    if (!sub_id || !channel_id) {
      status(c, 2, "subscribe: each subscription needs an \"id\" and a \"channelId\" (uint32)");
      continue;
    }
    const uint32_t sub = *sub_id, channel = *channel_id;
    const Channel* ch = table_.find(channel);
    if (!ch) {
      status(c, 2, "subscribe: unknown channel id " + std::to_string(channel));
      continue;
    }
    if (c.subscriptions.count(sub)) {
      status(c, 2, "subscribe: subscription id " + std::to_string(sub) + " is in use");
      continue;
    }
    if (c.by_channel.count(channel)) {
      status(c, 2, "subscribe: already subscribed to channel " + std::to_string(channel) + " (" + ch->topic + ")");
      continue;
    }
    // Latest-only (client_queue.hpp): images always (a view shows the newest frame, and they are
    // the bytes that would push everything else out of a slow client's queue); any other channel
    // when the client asks so ("latestOnly": true, conbe's extension of subscribe).
    const auto latest = s.find("latestOnly");
    if (latest != s.end() && !latest->is_boolean()) {
      status(c, 2, "subscribe: \"latestOnly\" must be a boolean");
      continue;
    }
    c.subscriptions[sub] = channel;
    c.by_channel[channel] = sub;
    if (ch->schema_name == "sensor_msgs/msg/Image" || (latest != s.end() && latest->get<bool>())) c.latest_only.insert(sub);
    // A latched topic's last sample at once, as a DDS late joiner gets it.
    if (const auto it = latched_.find(channel); it != latched_.end()) {
      const auto stamp = ch->stamp != StampField::None ? read_stamp_ns(*it->second) : std::nullopt;
      c.queue.push_data(message_data_head(sub, stamp.value_or(frame_time_ns_.value_or(0))), it->second);
    }
  }
}

void Bridge::unsubscribe(Client& c, const json& msg) {
  if (!msg.contains("subscriptionIds") || !msg["subscriptionIds"].is_array()) {
    status(c, 2, "unsubscribe: \"subscriptionIds\" must be an array");
    return;
  }
  for (const auto& s : msg["subscriptionIds"]) {
    const auto sub = as_id(s);
    const auto it = sub ? c.subscriptions.find(*sub) : c.subscriptions.end();
    if (it == c.subscriptions.end()) {
      status(c, 2, "unsubscribe: no subscription " + s.dump());
      continue;
    }
    c.by_channel.erase(it->second);
    c.latest_only.erase(it->first);
    c.subscriptions.erase(it);
  }
}

void Bridge::client_advertise(Client& c, const json& msg) {
  if (!options_.client_publish) {
    status(c, 2, "client publishing is disabled (start conbe-bridge with client_publish:=true to allow it)");
    return;
  }
  if (!msg.contains("channels") || !msg["channels"].is_array()) {
    status(c, 2, "advertise: \"channels\" must be an array");
    return;
  }
  for (const auto& ch : msg["channels"]) {
    const auto id = ch.is_object() && ch.contains("id") ? as_id(ch["id"]) : std::nullopt;
    if (!id || !ch.contains("topic") || !ch["topic"].is_string() || !ch.contains("encoding") ||
        !ch["encoding"].is_string() || !ch.contains("schemaName") || !ch["schemaName"].is_string()) {
      status(c, 2, "advertise: each channel needs \"id\", \"topic\", \"encoding\" and \"schemaName\"");
      continue;
    }
    if (ch["encoding"] != "cdr") {
      status(c, 2, "advertise: encoding " + ch["encoding"].dump() + " is not supported (cdr only)");
      continue;
    }
    const std::string topic = ch["topic"].get<std::string>();
    const auto schema = table_.lookup(ch["schemaName"].get<std::string>());
    if (!schema) {
      status(c, 2, "advertise: unknown type " + ch["schemaName"].dump());
      continue;
    }
    if (topic.empty() || topic.find_first_of(" \t\n#") != std::string::npos) {
      status(c, 2, "advertise: invalid topic name " + ch["topic"].dump());
      continue;
    }
    c.advertised[*id] = ClientChannel{dds_topic_of(topic), schema->dds_name};
  }
}

void Bridge::client_unadvertise(Client& c, const json& msg) {
  if (!options_.client_publish) {
    status(c, 2, "client publishing is disabled (start conbe-bridge with client_publish:=true to allow it)");
    return;
  }
  if (!msg.contains("channelIds") || !msg["channelIds"].is_array()) {
    status(c, 2, "unadvertise: \"channelIds\" must be an array");
    return;
  }
  for (const auto& id : msg["channelIds"])
    if (const auto v = as_id(id); !v || !c.advertised.erase(*v)) status(c, 2, "unadvertise: no client channel " + id.dump());
}

void Bridge::get_parameters(Client& c, const json& msg) {
  if (!msg.contains("parameterNames") || !msg["parameterNames"].is_array()) {
    status(c, 2, "getParameters: \"parameterNames\" must be an array");
    return;
  }
  std::set<std::string> wanted;
  for (const auto& n : msg["parameterNames"]) {
    if (!n.is_string()) {
      status(c, 2, "getParameters: parameter names are strings");
      return;
    }
    wanted.insert(n.get<std::string>());
  }
  json list = json::array();
  for (const auto& [node, values] : parameters_)
    for (const auto& p : values)
      if (wanted.empty() || wanted.count(p.name)) list.push_back({{"name", p.name}, {"value", p.value}});
  json reply = {{"op", "parameterValues"}, {"parameters", list}};
  if (msg.contains("id") && msg["id"].is_string()) reply["id"] = msg["id"];
  control(c, reply);
}

Reply Bridge::on_binary(ClientId client, std::string_view frame) {
  std::lock_guard lock(mutex_);
  Reply reply;
  Client* c = find(client);
  if (!c) return reply;
  const int op = frame.empty() ? -1 : static_cast<uint8_t>(frame[0]);
  if (op == kClientMessageData) {
    const auto data = parse_client_message_data(frame);
    if (!options_.client_publish) {
      status(*c, 2, "client publishing is disabled (start conbe-bridge with client_publish:=true to allow it)");
    } else if (!data) {
      status(*c, 2, "client message data shorter than its header (5 bytes)");
    } else if (const auto it = c->advertised.find(data->channel_id); it == c->advertised.end()) {
      status(*c, 2, "client message data on channel " + std::to_string(data->channel_id) + ", which it did not advertise");
    } else if (data->payload.size() < 4) {
      status(*c, 2, "client message data: a CDR payload starts with a 4-byte encapsulation header");
    } else {
      reply.publish.push_back({it->second.dds_topic, it->second.dds_type,
                               std::vector<uint8_t>(data->payload.begin(), data->payload.end())});
    }
  } else if (op == kClientServiceCall) {
    status(*c, 2, "this server offers no services");
  } else {
    status(*c, 2, "unknown binary opcode " + std::to_string(op));
  }
  reply.close = c->overflowed;
  return reply;
}

ChannelTable::Update Bridge::on_graph(const std::vector<PublishedTopic>& topics) {
  std::lock_guard lock(mutex_);
  auto update = table_.update(topics);
  if (!update.added.empty()) {
    const json adv = advertise_message(update.added);
    for (auto& [id, c] : clients_) control(*c, adv);
  }
  if (!update.removed.empty()) {
    const json unadv = {{"op", "unadvertise"}, {"channelIds", update.removed}};
    for (auto& [id, c] : clients_) {
      control(*c, unadv);
      for (uint32_t ch : update.removed) {
        if (const auto it = c->by_channel.find(ch); it != c->by_channel.end()) {
          c->subscriptions.erase(it->second);
          c->latest_only.erase(it->second);
          c->by_channel.erase(it);
        }
      }
    }
    for (uint32_t ch : update.removed) latched_.erase(ch);
  }
  return update;
}

void Bridge::on_sample(uint32_t channel_id, std::vector<uint8_t> sample, int64_t received_ns) {
  // One copy of the sample for every client (and the latched value), framed per client only as
  // it goes to its socket.
  const auto shared = std::make_shared<const std::vector<uint8_t>>(std::move(sample));
  const std::span<const uint8_t> cdr(*shared);
  std::lock_guard lock(mutex_);
  const Channel* ch = table_.find(channel_id);
  if (!ch) return;  // unadvertised meanwhile
  if (ch->transient_local) latched_[channel_id] = shared;
  std::optional<uint64_t> stamp;
  if (ch->stamp != StampField::None) stamp = read_stamp_ns(cdr);
  if (ch->stamp == StampField::FrameRef && stamp) {
    // Time follows the frames: it only moves forward (a late stage of the pipeline lags seconds
    // behind the cameras under load), unless the stream starts again: one channel's own stamps go
    // back by more than a second (a replay started anew). Less is no restart: a channel may carry
    // frames of both cameras (motion's head targets follow the head camera and the hand camera's
    // behavior), whose stamps interleave a frame apart.
    constexpr uint64_t kRestartBackNs = 1'000'000'000;
    auto [last, fresh] = last_stamp_ns_.try_emplace(channel_id, *stamp);
    const bool restarted = !fresh && *stamp + kRestartBackNs < last->second;
    last->second = *stamp;
    if (!frame_time_ns_ || *stamp > *frame_time_ns_ || restarted) {
      frame_time_ns_ = *stamp;
      const std::string frame = time_frame(*stamp);
      for (auto& [id, c] : clients_) c->queue.push_time(frame);
    }
  }
  // Log time: the sample's own frame time; for other types the newest frame time (the same time
  // source, as the spec requires once the server sends time), else its header stamp.
  uint64_t log_time = 0;
  if (ch->stamp == StampField::FrameRef && stamp) log_time = *stamp;
  else if (frame_time_ns_) log_time = *frame_time_ns_;
  else if (stamp) log_time = *stamp;
  for (auto& [id, c] : clients_) {
    const auto it = c->by_channel.find(channel_id);
    if (it == c->by_channel.end()) continue;
    const bool latest = c->latest_only.count(it->second) > 0;
    c->queue.push_data(message_data_head(it->second, log_time), shared, received_ns,
                       latest ? std::optional<uint32_t>(it->second) : std::nullopt);
  }
}

std::optional<Outgoing> Bridge::next(ClientId client) {
  std::lock_guard lock(mutex_);
  Client* c = find(client);
  if (!c) return std::nullopt;
  auto out = c->queue.pop();
  if (out && out->binary && !out->data.empty() && static_cast<uint8_t>(out->data[0]) == kServerMessageData) ++c->sent_data;
  return out;
}

void Bridge::report_drops() {
  std::lock_guard lock(mutex_);
  for (auto& [id, c] : clients_) {
    const uint64_t dropped = c->queue.dropped();
    if (dropped == c->reported_drops) continue;
    status(*c, 1,
           "this connection is too slow: " + std::to_string(dropped - c->reported_drops) +
               " messages dropped since the last report, " + std::to_string(dropped) + " in all (oldest first)",
           "dropped");
    c->reported_drops = dropped;
  }
  // Decimation is no loss (the client asked for the newest only): an info, not a warning.
  for (auto& [id, c] : clients_) {
    const uint64_t decimated = c->queue.decimated();
    if (decimated == c->reported_decimated) continue;
    status(*c, 0,
           "latest-only subscriptions: " + std::to_string(decimated - c->reported_decimated) +
               " older messages replaced by newer ones since the last report, " + std::to_string(decimated) + " in all",
           "decimated");
    c->reported_decimated = decimated;
  }
}

void Bridge::set_parameters(const std::string& node, std::vector<ParameterValue> values) {
  std::lock_guard lock(mutex_);
  parameters_[node] = std::move(values);
}

std::set<uint32_t> Bridge::subscribed_channels() const {
  std::lock_guard lock(mutex_);
  std::set<uint32_t> out;
  for (const auto& [id, c] : clients_)
    for (const auto& [ch, sub] : c->by_channel) out.insert(ch);
  return out;
}

void Bridge::stopped_reading(uint32_t channel_id) {
  std::lock_guard lock(mutex_);
  latched_.erase(channel_id);
}

std::optional<Channel> Bridge::channel(uint32_t id) const {
  std::lock_guard lock(mutex_);
  const Channel* c = table_.find(id);
  return c ? std::optional<Channel>(*c) : std::nullopt;
}

std::optional<ClientStats> Bridge::stats(ClientId client) const {
  std::lock_guard lock(mutex_);
  const auto it = clients_.find(client);
  if (it == clients_.end()) return std::nullopt;
  const Client& c = *it->second;
  return ClientStats{c.sent_data, c.queue.dropped(), c.queue.data_messages(), c.subscriptions.size(), c.queue.decimated()};
}

size_t Bridge::clients() const {
  std::lock_guard lock(mutex_);
  return clients_.size();
}

}  // namespace conbe::bridge
