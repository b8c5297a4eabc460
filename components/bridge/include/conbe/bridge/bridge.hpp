#pragma once
// The Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1, docs/spec.md of
// foxglove/ws-protocol) as conbe-bridge speaks it, without sockets or DDS: the channel table, each
// client's subscriptions and bounded queue, the JSON operations and the binary frames. The server
// (src/ws_server.cpp) only moves bytes between sockets and this class; the main moves samples from
// DDS into it. Thread-safe: DDS threads, the socket thread and timers call it at once.
//
// What a client gets:
//   - on connection: serverInfo (capabilities time, parameters; clientPublish only when allowed),
//     then one advertise of every live channel;
//   - advertise / unadvertise as the graph changes; an unadvertised channel's subscriptions end;
//   - message data for its subscriptions, with the log time = the sample's frame stamp (or, for a type
//     without one, the newest frame time seen), and time messages as frame stamps advance;
//   - on subscribe to a latched channel, its last sample at once;
//   - a status (level 1, id "dropped") when its queue dropped frames since the last report;
//   - on a latest-only subscription (images, or "latestOnly": true in the subscribe request), only
//     the newest frame waits in its queue; replaced ones are counted and reported (level 0, id
//     "decimated");
//   - a status (level 2) for every request it got wrong, never a crash; the connection is closed
//     only when it does not read its answers (control queue over its limit).

#include "conbe/bridge/channel_table.hpp"
#include "conbe/bridge/client_queue.hpp"
#include "conbe/bridge/reply.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace conbe::bridge {

struct BridgeOptions {
  std::string name = "conbe-bridge";
  std::string session_id;      // changes with every start (the client tells a reconnection from a new server)
  bool client_publish = false;  // accept client advertise + message data (off: the robot takes no commands)
  QueueLimits queue;
};

/// A parameter as getParameters returns it: "/<node>/<name>" and its value.
struct ParameterValue {
  std::string name;
  nlohmann::json value;
};

struct ClientStats {
  uint64_t sent_data = 0;   // data frames handed to the socket
  uint64_t dropped = 0;     // data frames its queue dropped
  size_t queued = 0;
  size_t subscriptions = 0;
  uint64_t decimated = 0;   // data frames of latest-only subscriptions replaced by newer ones
};

class Bridge {
 public:
  Bridge(BridgeOptions options, ChannelTable::SchemaLookup lookup);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  /// A new client: queues serverInfo and the advertise of every live channel.
  ClientId connect();
  void disconnect(ClientId client);

  /// One text (JSON) or binary message from `client`.
  Reply on_text(ClientId client, std::string_view text);
  Reply on_binary(ClientId client, std::string_view frame);

  /// The graph now (every topic with a publisher other than the bridge): advertises new channels and
  /// unadvertises gone ones to every client. Returns the update (the caller subscribes DDS readers).
  ChannelTable::Update on_graph(const std::vector<PublishedTopic>& topics);

  /// One sample of a channel from DDS: queued for every client subscribed to it (dropping a slow
  /// client's oldest), and a time message when it carries a newer frame stamp.
  /// `received_ns`: the steady clock when it reached the bridge (carried to the socket side, which
  /// measures the bridge's own latency from it; 0: not measured).
  void on_sample(uint32_t channel_id, std::vector<uint8_t> cdr, int64_t received_ns = 0);

  /// The next message for `client`'s socket, if any.
  [[nodiscard]] std::optional<Outgoing> next(ClientId client);

  /// Queues a status to each client whose queue dropped (or decimated) frames since the last call.
  void report_drops();

  /// Declared parameters of a component, replacing what it declared before.
  void set_parameters(const std::string& node, std::vector<ParameterValue> values);

  [[nodiscard]] std::set<uint32_t> subscribed_channels() const;  // channels at least one client wants
  /// The channel is no longer read (nobody wants it): its latched sample would go stale, so it goes;
  /// a new reader gets the newest one from DDS (transient local).
  void stopped_reading(uint32_t channel_id);
  [[nodiscard]] std::optional<Channel> channel(uint32_t id) const;
  [[nodiscard]] std::optional<ClientStats> stats(ClientId client) const;
  [[nodiscard]] size_t clients() const;

 private:
  struct Client;
  struct ClientChannel;
  Client* find(ClientId id);
  void status(Client& c, int level, const std::string& message, const std::string& id = "");
  void control(Client& c, const nlohmann::json& msg);
  void handle(Client& c, const nlohmann::json& msg, Reply& reply);
  void subscribe(Client& c, const nlohmann::json& msg);
  void unsubscribe(Client& c, const nlohmann::json& msg);
  void client_advertise(Client& c, const nlohmann::json& msg);
  void client_unadvertise(Client& c, const nlohmann::json& msg);
  void get_parameters(Client& c, const nlohmann::json& msg);

  BridgeOptions options_;
  mutable std::mutex mutex_;
  ChannelTable table_;
  std::map<ClientId, std::unique_ptr<Client>> clients_;
  ClientId next_client_ = 1;
  std::map<uint32_t, SharedBytes> latched_;  // last sample of each transient-local channel
  std::optional<uint64_t> frame_time_ns_;             // newest frame stamp seen
  std::map<uint32_t, uint64_t> last_stamp_ns_;        // each channel's last frame stamp
  std::map<std::string, std::vector<ParameterValue>> parameters_;  // by node
};

}  // namespace conbe::bridge
