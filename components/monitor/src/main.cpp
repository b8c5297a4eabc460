// conbe-monitor: a strictly read-only view of the robot's DDS graph, from any host of the domain.
//   conbe-monitor list [--wait S]            topics, types, publishers and subscribers (host, process, node),
//                                            then every participant and whether it authenticated
//   conbe-monitor nodes [--wait S]           ROS nodes (from ros_discovery_info) with their topics
//   conbe-monitor echo TOPIC [--json] [--count N] [--wait S]
//   conbe-monitor hz TOPIC [--window N] [--count N] [--wait S]
//   conbe-monitor robot                      one live line: frame, motivation, emotion, behavior
// TOPIC is a ROS name (/conbe/emotion), a conbe-relative name (emotion) or a DDS name (rt/conbe/emotion).
#include "conbe/monitor/period_stats.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/vocabulary/behavior.hpp"
#include "conbe/vocabulary/emotion.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <unistd.h>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace {

using conbe::rt::EndpointInfo;
using conbe::rt::Node;

std::string dds_name(const std::string& topic) {
  if (topic.rfind("rt/", 0) == 0) return topic;
  return Node::dds_topic_name(topic);
}

std::string ros_name(const std::string& dds) { return dds.rfind("rt/", 0) == 0 ? dds.substr(2) : dds; }

struct Options {
  std::string command;
  std::string topic;
  bool json = false;
  long count = 0;  // 0: until stopped
  double wait_s = 2.0;
  long window = 100;
};

/// The subcommands, on the command line every conbe executable shares.
void add_subcommands(CLI::App& app, Options& o) {
  app.require_subcommand(1);
  auto wait = [&o](CLI::App* cmd, const std::string& what) {
    cmd->add_option("--wait", o.wait_s, what)->check(CLI::NonNegativeNumber)->type_name("S");
  };
  auto* list = app.add_subcommand("list", "Topics, types, publishers and subscribers (host, process)");
  wait(list, "seconds of discovery before printing (default 2)");
  auto* nodes = app.add_subcommand("nodes", "ROS nodes (from ros_discovery_info, as `ros2 node list`) with their topics");
  wait(nodes, "seconds of discovery before printing (default 2)");
  auto* echo = app.add_subcommand("echo", "Print every sample of TOPIC");
  echo->add_option("topic", o.topic, "ROS name (/conbe/emotion), conbe-relative (emotion) or DDS name")->required();
  echo->add_flag("--json", o.json, "one JSON object a line");
  echo->add_option("--count", o.count, "exit after N samples (default: until stopped)")->check(CLI::PositiveNumber);
  wait(echo, "give up after S seconds without a publisher (default: wait until stopped)");
  auto* hz = app.add_subcommand("hz", "Rate of TOPIC: average, min, max, std dev over a window");
  hz->add_option("topic", o.topic, "ROS name, conbe-relative or DDS name")->required();
  hz->add_option("--window", o.window, "samples in the window (default 100)")->check(CLI::Range(2, 1000000));
  hz->add_option("--count", o.count, "exit after N samples (default: until stopped)")->check(CLI::PositiveNumber);
  wait(hz, "give up after S seconds without a publisher (default: wait until stopped)");
  app.add_subcommand("robot", "One live line: frame, motivation, emotion, behavior");
  for (auto* cmd : app.get_subcommands([](CLI::App*) { return true; })) cmd->final_callback([&o, cmd] { o.command = cmd->get_name(); });
}

std::string endpoint_line(const EndpointInfo& e) {
  std::ostringstream out;
  out << (e.participant.empty() ? "?" : e.participant) << " @ " << (e.host.empty() ? "?" : e.host) << " pid "
      << e.pid;
  if (!e.node.empty()) out << " node " << e.node;
  return out.str();
}

/// Every ROS node that ros_discovery_info named, with its process and the topics it publishes and
/// subscribes (ros_discovery_info itself is no node's).
void print_nodes(const std::vector<EndpointInfo>& endpoints, const std::string& self) {
  struct NodeTopics {
    std::string process;
    std::set<std::string> publishes, subscribes;
  };
  std::map<std::string, NodeTopics> nodes;
  for (const auto& e : endpoints) {
    if (e.node.empty() || e.participant == self) continue;
    auto& n = nodes[e.node];
    EndpointInfo process = e;
    process.node.clear();  // the process alone
    n.process = endpoint_line(process);
    (e.is_publisher ? n.publishes : n.subscribes).insert(ros_name(e.topic));
  }
  for (const auto& [name, n] : nodes) {
    std::cout << name << "  (" << n.process << ")\n";
    for (const auto& t : n.publishes) std::cout << "    publishes   " << t << "\n";
    for (const auto& t : n.subscribes) std::cout << "    subscribes  " << t << "\n";
  }
  std::cout.flush();
}

/// Every other participant and whether it authenticated (issue 17): with security, only those
/// that did are heard at all; without it, what each one's identity token claims, unchecked. And
/// what each recorder records.
void print_participants(const std::vector<conbe::rt::ParticipantInfo>& participants) {
  using Auth = conbe::rt::ParticipantInfo::Authentication;
  std::cout << "participants:\n";
  for (const auto& p : participants) {
    const std::string claim = p.identity.empty() ? "no certificate" : "announces " + p.identity;
    std::cout << "    " << (p.name.empty() ? "?" : p.name) << " @ " << (p.host.empty() ? "?" : p.host) << " pid " << p.pid << "  ";
    switch (p.authentication) {
      case Auth::Authenticated: std::cout << "authenticated as " << p.identity; break;
      case Auth::Pending:
        std::cout << "NOT authenticated (" << claim << ")";
        // Fast DDS 2.9.1 ignores the new handshake while the peer kept the old session (ParticipantInfo::came_back).
        if (p.came_back) std::cout << "; it went silent for its lease and came back: a new monitor authenticates it afresh";
        break;
      case Auth::Refused: std::cout << "REFUSED by authentication (" << claim << ")"; break;
      case Auth::NotChecked: std::cout << "unchecked: this monitor runs without security (" << claim << ")"; break;
    }
    // A recorder: a replay holds its first frame until the recorder's readers of its topics matched.
    if (!p.records.empty()) std::cout << "; records " << p.records;
    std::cout << "\n";
  }
  std::cout.flush();
}

void print_list(const std::vector<EndpointInfo>& endpoints, const std::string& self) {
  std::map<std::string, std::vector<EndpointInfo>> by_topic;
  for (const auto& e : endpoints)
    if (e.participant != self) by_topic[e.topic].push_back(e);
  for (const auto& [topic, list] : by_topic) {
    std::set<std::string> types;
    for (const auto& e : list) types.insert(e.type_name);
    std::cout << ros_name(topic) << "  [";
    bool first = true;
    for (const auto& t : types) std::cout << (first ? "" : ", ") << t, first = false;
    std::cout << "]\n";
    for (const auto& e : list)
      if (e.is_publisher) std::cout << "    publisher   " << endpoint_line(e) << "\n";
    for (const auto& e : list)
      if (!e.is_publisher) std::cout << "    subscriber  " << endpoint_line(e) << "\n";
  }
  std::cout.flush();
}

/// A secured list after --wait: a participant whose DDS Security handshake is still under way shows
/// no endpoint and "NOT authenticated". Under load a handshake took longer than the 6 s a test gave
/// it (the others had finished), so the list waits for those still pending, at most
/// kHandshakeGrace more, then a second for the endpoints they announce once authenticated. One whose
/// handshake never ends is listed as it is after that: Fast DDS 2.9.1 does that to a peer dropped
/// after its lease and back (ParticipantInfo::came_back), and at start-up to a pair whose endpoints it
/// matched while reading a second copy of an announcement (docs/architecture.md).
void wait_for_handshakes(Node& node) {
  constexpr auto kHandshakeGrace = std::chrono::seconds(10);
  auto pending = [&node] {
    const auto ps = node.participants();
    return std::count_if(ps.begin(), ps.end(), [](const conbe::rt::ParticipantInfo& p) {
      return p.authentication == conbe::rt::ParticipantInfo::Authentication::Pending;
    });
  };
  if (pending() == 0) return;
  node.log().info("waiting for the security handshake with ", pending(), " participant(s), at most ",
                  kHandshakeGrace.count(), " s");
  const auto deadline = std::chrono::steady_clock::now() + kHandshakeGrace;
  while (pending() > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::seconds(1));
}

/// Waits until a remote publisher of `topic` is known and returns it.
std::optional<EndpointInfo> find_publisher(Node& node, const std::string& topic, double wait_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (node.ok()) {
    for (const auto& e : node.endpoints())
      if (e.topic == topic && e.is_publisher && e.participant != node.name()) return e;
    if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

/// The reader QoS that matches the writer: reliable or best-effort, latched or not.
conbe::rt::Qos reader_qos(const EndpointInfo& writer) {
  if (!writer.reliable) return conbe::rt::Qos::Sensor;
  if (writer.transient_local) return conbe::rt::Qos::State;
  return conbe::rt::Qos::Pipeline;
}

/// What `robot` shows: the newest of each.
struct RobotView {
  std::optional<conbe_msgs::msg::Motivation> motivation;
  std::optional<conbe_msgs::msg::EmotionState> emotion;
  std::optional<conbe_msgs::msg::BehaviorState> behavior;
};

std::string robot_line(const RobotView& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2);
  if (v.motivation)
    out << "frame " << v.motivation->frame().seq() << "  t " << conbe::rt::to_seconds(v.motivation->frame().header().stamp())
        << " s  motivation " << std::showpos << v.motivation->value() << std::noshowpos
        << (v.motivation->slope_positive() ? " rising " : " falling");
  else
    out << "waiting for motivation";
  if (v.emotion && v.emotion->expressed() < conbe::kEmotionCount)
    out << "  emotion " << conbe::kEmotionLabels[v.emotion->expressed()] << " ("
        << v.emotion->probabilities()[v.emotion->expressed()] << ")";
  if (v.behavior && v.behavior->selected() < conbe::kBehaviorCount)
    out << "  behavior " << conbe::kBehaviorLabels[v.behavior->selected()] << " ("
        << v.behavior->probabilities()[v.behavior->selected()] << ")";
  return out.str();
}

void watch_robot(Node& node) {
  auto view = std::make_shared<RobotView>();
  node.subscribe<conbe_msgs::msg::Motivation>("motivation", conbe::rt::Qos::Sensor,
                                              [view](const conbe_msgs::msg::Motivation& m) { view->motivation = m; });
  node.subscribe<conbe_msgs::msg::EmotionState>("emotion", conbe::rt::Qos::State,
                                                [view](const conbe_msgs::msg::EmotionState& m) { view->emotion = m; });
  node.subscribe<conbe_msgs::msg::BehaviorState>("behavior", conbe::rt::Qos::State,
                                                 [view](const conbe_msgs::msg::BehaviorState& m) { view->behavior = m; });
  const bool tty = isatty(STDOUT_FILENO);
  // On a terminal one line redrawn 5 times a second; otherwise a line a second.
  node.every(tty ? std::chrono::milliseconds(200) : std::chrono::milliseconds(1000), [view, tty] {
    std::cout << (tty ? "\r\033[K" : "") << robot_line(*view) << (tty ? "" : "\n") << std::flush;
  });
}

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes<Motivation>("motivation", Qos::Sensor, "robot: the motivation"),
          conbe::rt::subscribes<EmotionState>("emotion", Qos::State, "robot: the emotional state"),
          conbe::rt::subscribes<BehaviorState>("behavior", Qos::State, "robot: the selected behavior"),
          conbe::rt::subscribes_any("*", "echo, hz: the topic asked for")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  Options o;
  conbe::rt::NodeOptions options;
  options.description = "conbe-monitor: a read-only view of the robot's DDS graph, from any host of the domain";
  options.command_line = [&o](CLI::App& app) { add_subcommands(app, o); };
  options.heartbeat = false;
  options.observer = true;
  options.interface = declared_topics();
  return conbe::rt::run_component(
      "monitor", params, argc, argv,
      [&o](Node& node) {
        if (o.command == "robot") {
          watch_robot(node);
          return;
        }
        if (o.command == "list" || o.command == "nodes") {
          std::this_thread::sleep_for(std::chrono::duration<double>(o.wait_s));
          if (o.command == "list") {
            wait_for_handshakes(node);
            print_list(node.endpoints(), node.name());
            print_participants(node.participants());
          } else {
            print_nodes(node.endpoints(), node.name());
          }
          node.shutdown(0);
          return;
        }
        const std::string topic = dds_name(o.topic);
        // Default: wait for the publisher as long as the user lets us; --wait bounds it for scripts.
        const auto writer = find_publisher(node, topic, o.wait_s > 2.0 ? o.wait_s : 1e9);
        if (!writer) {
          if (node.ok()) throw std::runtime_error("no publisher of " + ros_name(topic) + " found");
          return;
        }
        auto received = std::make_shared<long>(0);
        if (o.command == "echo") {
          node.subscribe_json(topic, writer->type_name, reader_qos(*writer),
                              [&node, o, received](const std::string& json) {
                                if (o.json) std::cout << json << "\n";
                                else std::cout << nlohmann::json::parse(json).dump(2) << "\n---\n";
                                std::cout.flush();
                                if (o.count > 0 && ++*received >= o.count) node.shutdown(0);
                              });
        } else {
          auto stats = std::make_shared<conbe::monitor::PeriodStats>(static_cast<size_t>(o.window));
          node.subscribe_json(topic, writer->type_name, reader_qos(*writer), [stats, received](const std::string&) {
            stats->add(conbe::rt::wall_clock_ns());
            ++*received;
          });
          node.every(std::chrono::seconds(1), [&node, stats, received, o] {
            const auto s = stats->summary();
            std::cout << std::fixed << std::setprecision(3) << "average rate: " << s.rate_hz << " Hz\n"
                      << std::setprecision(6) << "    min: " << s.min_s << "s max: " << s.max_s
                      << "s std dev: " << s.stddev_s << "s window: " << s.samples << "\n";
            std::cout.flush();
            if (o.count > 0 && *received >= o.count) node.shutdown(0);
          });
        }
      },
      options);
}
