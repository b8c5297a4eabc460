// conbe-bridge: the live view from any host. A Foxglove WebSocket server (foxglove.websocket.v1)
// that advertises every topic of the DDS graph with its ros2msg schema, forwards the raw CDR of the
// ones a client subscribes to, sends time from the frames' stamps, and serves the dashboard over
// HTTP on the same port. Read-only unless started with client_publish:=true.
//   conbe-bridge [bind_address:=0.0.0.0] [bind_port:=8765] [client_publish:=true] [--dds FILE]
// (not `port`: conbe-launch hands a bare `port:=/dev/ttyUSB0` to every component with that key)
// Then open Foxglove and connect to ws://HOST:8765, or open http://HOST:8765/ in a browser.
#include "conbe/bridge/bridge.hpp"
#include "conbe/runtime/latency_window.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/schema_registry.hpp"
#include "ws_server.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <unistd.h>

namespace {

namespace br = conbe::bridge;
namespace rt = conbe::rt;

std::optional<br::SchemaText> lookup(const std::string& name) {
  const rt::Schema* s = rt::find_schema(name);
  if (!s) return std::nullopt;
  return br::SchemaText{s->ros_name, s->dds_name, s->text};
}

/// Every topic with a publisher other than the bridge, with the weakest QoS of its publishers (the
/// reader must match all of them: best effort beats reliable, volatile beats latched).
std::vector<br::PublishedTopic> published_topics(const std::vector<rt::EndpointInfo>& endpoints, const std::string& self) {
  std::map<std::pair<std::string, std::string>, br::PublishedTopic> topics;
  for (const auto& e : endpoints) {
    if (!e.is_publisher || e.participant == self) continue;
    auto [it, fresh] = topics.try_emplace({e.topic, e.type_name}, br::PublishedTopic{e.topic, e.type_name, true, true});
    it->second.reliable = it->second.reliable && e.reliable;
    it->second.transient_local = it->second.transient_local && e.transient_local;
  }
  std::vector<br::PublishedTopic> out;
  for (auto& [key, t] : topics) out.push_back(std::move(t));
  return out;
}

rt::Qos reader_qos(const br::Channel& c) {
  if (!c.reliable) return rt::Qos::Sensor;
  // StateAll: the latched sample, then every one (keep-last 32): a spin thread busy making a client's
  // readers must not let a keep-last-1 history drop a frame another client reads.
  return c.transient_local ? rt::Qos::StateAll : rt::Qos::Pipeline;
}

/// The dashboard's files: beside the executable, in ../share/conbe/dashboard (build and install trees).
std::string default_dashboard_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return (exe.parent_path().parent_path() / "share" / "conbe" / "dashboard").string();
}

/// "/<node>/<name>" and the value of every parameter a component declared (the runtime publishes
/// them on `parameters`, latched); a value that is not JSON (it always is) is shown as its text.
std::vector<br::ParameterValue> declared_parameters(const conbe_msgs::msg::NodeParameters& m) {
  std::vector<br::ParameterValue> out;
  for (const auto& p : m.parameters()) {
    auto v = nlohmann::json::parse(p.value_json(), nullptr, false);
    out.push_back({"/" + m.node() + "/" + p.name(), v.is_discarded() ? nlohmann::json(p.value_json()) : v});
  }
  return out;
}

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes_any("*", "every topic of the domain, for its Foxglove clients"),
          conbe::rt::subscribes<NodeParameters>("parameters", Qos::StateAll, "every component's parameters, for the dashboard"),
          conbe::rt::publishes_any("*", "what a client publishes (client_publish)")};
}

}  // namespace

int main(int argc, char** argv) {
  rt::Parameters params;
  params.text("bind_address", std::string("0.0.0.0"), "IP address to listen on (0.0.0.0: every interface; 127.0.0.1: this host only)")
      .integer("bind_port", 8765, 0, 65535, "", "TCP port of the WebSocket server and the dashboard (0: any free port, see port_file)")
      .text("port_file", std::string(""), "write the port listened on into this file (empty: none); for tests on port 0")
      .flag("client_publish", false, "let clients publish on DDS (off: the robot takes no commands from a browser)")
      .integer("queue_messages", 256, 1, 1e6, "", "messages queued per client before its oldest are dropped")
      .integer("queue_bytes", 8 << 20, 1024, 1e9, "B", "bytes queued per client before its oldest messages are dropped")
      .integer("socket_buffer_bytes", 1 << 20, 1024, 1e9, "B", "bytes handed to a client's socket before the rest waits in its queue")
      .integer("max_clients", 32, 1, 1000, "", "connections at once; more are refused (HTTP 503)")
      .integer("max_message_bytes", 1 << 20, 1024, 1e9, "B", "the biggest message a client may send (bigger closes it, 1009)")
      .text("dashboard_dir", std::string(""), "folder of the dashboard's files (empty: share/conbe/dashboard beside bin/)")
      .number("graph_period_s", 0.5, 0.05, 10.0, "s", "how often the DDS graph is read for new and gone topics");
  auto options = rt::NodeOptions::described("Foxglove WebSocket bridge and dashboard server (read-only by default)");
  options.observer = true;    // every topic of the domain, also through a discovery server
  options.interface = declared_topics();
  return rt::run_component("bridge", params, argc, argv, [](rt::Node& node) {
    const auto& p = node.params();
    br::BridgeOptions bo;
    bo.name = "conbe-bridge";
    bo.session_id = std::to_string(std::chrono::system_clock::now().time_since_epoch().count()) + "-" + std::to_string(getpid());
    bo.client_publish = p.get_bool("client_publish");
    bo.queue.data_messages = static_cast<size_t>(p.get_int("queue_messages"));
    bo.queue.data_bytes = static_cast<size_t>(p.get_int("queue_bytes"));
    auto bridge = std::make_shared<br::Bridge>(bo, &lookup);

    br::ServerOptions so;
    so.address = p.get_string("bind_address");
    so.port = static_cast<uint16_t>(p.get_int("bind_port"));
    so.dashboard_dir = p.get_string("dashboard_dir").empty() ? default_dashboard_dir() : p.get_path("dashboard_dir");
    so.max_clients = static_cast<size_t>(p.get_int("max_clients"));
    so.max_message_bytes = static_cast<size_t>(p.get_int("max_message_bytes"));
    so.socket_buffer_bytes = static_cast<size_t>(p.get_int("socket_buffer_bytes"));
    if (!std::filesystem::exists(std::filesystem::path(so.dashboard_dir) / "index.html"))
      node.log().warn("no dashboard in ", so.dashboard_dir, " (build it: cmake --build build --target dashboard); WebSocket only");

    // Client publishing: one raw writer per topic and type, made on first use (socket thread).
    struct Writers {
      std::mutex mutex;
      std::map<std::pair<std::string, std::string>, rt::RawPublisher> by_topic;
      std::set<std::pair<std::string, std::string>> refused;  // writers DDS refused (security: the enclave's permissions)
    };
    auto writers = std::make_shared<Writers>();
    auto alive = std::make_shared<std::atomic<bool>>(true);
    node.on_stop([alive] { *alive = false; });  // no DDS writes from the socket thread once stopping
    auto publish = [&node, writers, alive](const br::ClientPublish& m) {
      std::lock_guard lock(writers->mutex);
      if (!*alive) return;
      auto key = std::make_pair(m.dds_topic, m.dds_type);
      auto it = writers->by_topic.find(key);
      if (it == writers->by_topic.end()) {
        if (writers->refused.count(key)) return;
        try {
          it = writers->by_topic.emplace(key, node.raw_publisher(m.dds_topic, m.dds_type, rt::Qos::Pipeline)).first;
        } catch (const std::exception& e) {  // once per topic: a client is not to crash the bridge
          writers->refused.insert(key);
          node.log().warn("client publishing on ", m.dds_topic, " refused: ", e.what());
          return;
        }
      }
      it->second.publish(rt::RawMessage{m.cdr});
    };
    br::ServerHooks hooks;
    hooks.connect = [bridge] { return bridge->connect(); };
    hooks.disconnect = [bridge](br::ClientId c) { bridge->disconnect(c); };
    hooks.message = [bridge](br::ClientId c, bool text, const std::string& payload) {
      return text ? bridge->on_text(c, payload) : bridge->on_binary(c, payload);
    };
    hooks.next = [bridge](br::ClientId c) { return bridge->next(c); };
    hooks.every_second = [bridge] { bridge->report_drops(); };
    hooks.publish = publish;
    auto latency = std::make_shared<conbe::rt::LatencyWindow>();
    hooks.sent = [latency](int64_t ns) { latency->add(ns); };
    auto server = std::make_shared<br::WsServer>(so, std::move(hooks));
    if (const auto& file = p.get_string("port_file"); !file.empty()) {
      const std::string tmp = file + ".tmp";
      std::ofstream(tmp) << server->port() << "\n";
      std::filesystem::rename(tmp, file);  // whole or absent for a reader
    }
    node.log().info("serving foxglove.websocket.v1 and the dashboard on ", so.address, ":", server->port(),
                    bo.client_publish ? " (client publishing ALLOWED)" : " (read-only)");

    // The DDS readers, made on the spin thread while at least one client subscribes to their
    // channel and removed once none does: a bridge nobody watches takes no sample (on the sim robot
    // it took 9 % of a core reading every topic for nobody, issue 18). A latched topic's newest
    // sample comes with a new reader (transient local); the frame time follows the channels read.
    auto channels = std::make_shared<std::map<uint32_t, br::Channel>>();  // advertised
    auto readers = std::make_shared<std::map<uint32_t, rt::Subscription>>();
    auto read_wanted = [&node, bridge, server, channels, readers] {
      const auto wanted = bridge->subscribed_channels();
      for (auto it = readers->begin(); it != readers->end();) {
        if (wanted.count(it->first) && channels->count(it->first)) {
          ++it;
          continue;
        }
        node.unsubscribe(it->second);
        bridge->stopped_reading(it->first);
        it = readers->erase(it);
      }
      for (const uint32_t id : wanted) {
        const auto c = channels->find(id);
        if (c == channels->end() || readers->count(id)) continue;
        readers->emplace(id, node.subscribe_raw(c->second.dds_topic, c->second.dds_type, reader_qos(c->second),
                                                [bridge, server, id](const rt::RawMessage& m) {
                                                  bridge->on_sample(id, m.cdr, conbe::rt::steady_clock_ns());
                                                  server->wake();
                                                }));
      }
    };
    auto poll = [&node, bridge, server, channels, read_wanted] {
      const auto update = bridge->on_graph(published_topics(node.endpoints(), node.name()));
      for (const auto& t : update.without_schema)
        node.log().warn("not advertised: ", t.dds_topic, " has type ", t.dds_type, ", which the schema registry does not know");
      for (const auto& c : update.added) (*channels)[c.id] = c;
      for (const uint32_t id : update.removed) channels->erase(id);
      read_wanted();
      server->wake();
    };
    poll();
    node.every(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(p.get_double("graph_period_s"))), poll);
    // What clients subscribe to (or leave) is read (or no longer) sooner than the next graph poll.
    node.every(std::chrono::milliseconds(50), read_wanted);
    // The bridge's own latency (sample from DDS -> frame handed to the socket) in its diagnostics.
    node.every(std::chrono::seconds(1), [&node, latency] {
      const auto s = latency->summary();
      node.set_value("frames_forwarded", static_cast<double>(s.total));
      node.set_value("forward_latency_p50_us", s.p50_us);
      node.set_value("forward_latency_p99_us", s.p99_us);
      node.set_value("forward_latency_max_us", s.max_us);
    });
    node.on_stop([&node, latency] {
      const auto s = latency->summary();
      node.log().info("forwarded ", s.total, " frames; sample to socket, newest ", s.frames, ": p50 ", s.p50_us, " us, p99 ",
                      s.p99_us, " us, max ", s.max_us, " us");
    });
    // getParameters: every component's declared parameters, its own included, as the runtime
    // publishes them (latched: one sample per component, also those started before the bridge).
    // StateAll, not State: the writers share one unkeyed topic, and a keep-last-1 reader's history
    // let one component's sample replace another's before it was taken (motion's parameters never
    // reached getParameters in 1 of 4 full runs; they are written once).
    node.subscribe<conbe_msgs::msg::NodeParameters>("parameters", rt::Qos::StateAll, [bridge](const conbe_msgs::msg::NodeParameters& m) {
      bridge->set_parameters(m.node(), declared_parameters(m));
    });
  }, options);
}
