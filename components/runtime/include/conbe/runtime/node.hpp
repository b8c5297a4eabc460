#pragma once
// The component runtime: everything a component needs to be a process on the DDS graph.
//
//   int main(int argc, char** argv) {
//     conbe::rt::Parameters params;
//     params.number("omega_n", 2.0, 0.01, 100.0, "rad/s", "natural frequency of (4-19)");
//     return conbe::rt::run_component("motivation", params, argc, argv, [](conbe::rt::Node& node) {
//       auto pub = node.publisher<conbe_msgs::msg::Motivation>("motivation", conbe::rt::Qos::Pipeline);
//       node.subscribe<conbe_msgs::msg::Dopamine>("dopamine", conbe::rt::Qos::Pipeline,
//           [pub](const conbe_msgs::msg::Dopamine& d) mutable { ... pub.publish(m); });
//     });
//   }
//
// Command line of every component (see command_line.hpp):
//   conbe-<name> [--params FILE] [--dds FILE] [name:=value ...] [--help] [--version]
// plus what NodeOptions::command_line adds (conbe-monitor's subcommands).
// One participant per process. Callbacks (subscriptions and timers) run one at a time, in arrival
// order per topic, while spin() runs, so component code needs no locks. (A subscription's callback
// may run on the DDS thread that received the sample, to save a thread hop; never two at once.)
// SIGINT/SIGTERM end spin(); the destructor deletes every DDS entity. A process that has not exited
// within 80 % of $CONBE_STOP_TIMEOUT_S (5 s without it) of the signal, whatever its threads do, runs
// its stop hooks and leaves with _exit(3). SIGPIPE is ignored: a log into a closed pipe is not fatal.

#include "conbe/runtime/dds_config.hpp"
#include "conbe/runtime/interface.hpp"
#include "conbe/runtime/log.hpp"
#include "conbe/runtime/parameters.hpp"
#include "conbe/runtime/qos.hpp"
#include "conbe/runtime/raw_message.hpp"
#include "conbe/runtime/topic_filter.hpp"
#include "conbe/runtime/type_support.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CLI {
class App;
}

namespace conbe::rt {

enum class Health : uint8_t { Ok = 0, Warn = 1, Error = 2, Stale = 3 };

namespace detail {
class NodeImpl;
class WriterImpl;
}  // namespace detail

/// Writes one topic. Cheap to copy; valid while its Node lives.
template <class T> class Publisher {
 public:
  Publisher() = default;
  /// Checks the message's bounds (validate(msg), see type_support.hpp), then writes it.
  /// Returns false if the sample could not be written (counted in diagnostics).
  bool publish(const T& msg) const;
  [[nodiscard]] int matched_subscribers() const;
  [[nodiscard]] const std::string& topic() const;

 private:
  friend class Node;
  explicit Publisher(std::shared_ptr<detail::WriterImpl> writer) : writer_(std::move(writer)) {}
  std::shared_ptr<detail::WriterImpl> writer_;
};

/// Writes serialized samples (raw_message.hpp) of a type known only by its DDS name. Cheap to copy;
/// valid while its Node lives.
class RawPublisher {
 public:
  RawPublisher() = default;
  /// Returns false if the sample could not be written (counted in diagnostics) or is not CDR.
  bool publish(const RawMessage& msg) const;
  [[nodiscard]] int matched_subscribers() const;
  [[nodiscard]] const std::string& topic() const;

 private:
  friend class Node;
  explicit RawPublisher(std::shared_ptr<detail::WriterImpl> writer) : writer_(std::move(writer)) {}
  std::shared_ptr<detail::WriterImpl> writer_;
};

/// Names one subscription of a Node (what subscribe, subscribe_with_origin, subscribe_json and
/// subscribe_raw return) for Node::unsubscribe. A name, not an owner: dropping it keeps the
/// subscription. Cheap to copy; default-constructed it names none.
class Subscription {
 public:
  Subscription() = default;
  [[nodiscard]] bool valid() const { return id_ != 0; }
  friend bool operator==(const Subscription&, const Subscription&) = default;

 private:
  friend class Node;
  explicit Subscription(uint64_t id) : id_(id) {}
  uint64_t id_ = 0;  // 1 + the subscription's number in its Node (never reused)
};

/// Where an endpoint seen through discovery lives.
struct EndpointInfo {
  std::string topic;        // DDS name, "rt/conbe/..."
  std::string type_name;
  bool is_publisher = false;
  std::string participant;  // participant (component) name
  std::string host;
  long pid = 0;
  std::string guid;
  bool reliable = true;
  bool transient_local = false;
  std::string node;         // its ROS node ("/cognition") from ros_discovery_info; observers only, "" until known
};

/// A participant seen through discovery, and what DDS Security says of it (conbe-monitor list).
struct ParticipantInfo {
  enum class Authentication {
    NotChecked,     // this participant runs without security: it authenticates no one
    Pending,        // secured here, and the handshake has not (yet) succeeded
    Authenticated,  // it proved `identity` with a certificate of this keystore's identity CA
    Refused,        // its handshake failed (another CA, an expired or tampered document, none)
  };
  std::string name;
  std::string host;
  long pid = 0;
  std::string guid_prefix;
  std::string identity;  // the certificate subject its identity token announces ("CN=motion"); "" unsecured
  Authentication authentication = Authentication::NotChecked;
  /// What a recorder announces it records (NodeOptions::records): its topic patterns,
  /// "/conbe/features/*, /diagnostics", or "*" for every topic; "" for a participant that is no recorder.
  std::string records = {};
  /// It went silent longer than its lease, was dropped, and announced itself again. With DDS Security,
  /// Fast DDS 2.9.1 does not authenticate such a pair again while the peer still holds the old
  /// session, so it may stay Pending until one of the two participants is created anew.
  bool came_back = false;
};

/// Who wrote a sample (subscribe_with_origin): its DataWriter and that writer's participant, as
/// discovery names them. The participant name is what the writer announces: proof of who it is
/// only when security is on (then only an enclave granted the topic can write it at all).
struct SampleOrigin {
  std::string writer_guid;  // "01.0f.....|0.0.1.3", as EndpointInfo::guid
  std::string participant;  // its participant's (component's) name; "" when discovery has not named it
};

struct NodeOptions {
  std::string description;  // the first line of --help
  /// Adds the component's own flags, positionals or subcommands to its command line; the variables
  /// they are bound to must outlive the Node (they are set while it is constructed).
  std::function<void(CLI::App&)> command_line;
  bool install_signal_handlers = true;
  bool heartbeat = true;  // 1 Hz diagnostics; off for pure tools such as conbe-monitor
  bool observer = false;  // sees every endpoint of the domain, also through a discovery server (monitor)
  /// wait_until_paired also waits until every pair of components on this host has paired, as each
  /// reports in its heartbeat (subscribes /diagnostics; components/runtime/src/pairing_gate.hpp).
  /// Replay, so that no frame is played into a pair that is not there, wherever it is.
  bool gates_pairing = false;
  /// A recorder: what it records (its topic filter, from its parameters and command line, which are
  /// parsed by then). It subscribes to a topic only once discovery shows it a writer of it, so it
  /// announces the filter with its participant (conbe.records), and a component's wait_until_paired
  /// also waits until each of its writers on such a topic has matched the recorder's reader: a
  /// recorder started first records from the first frame.
  std::function<TopicFilter(const Parameters&)> records;
  /// A shared-memory receive port and reader histories deep enough for a reader outside lockstep's
  /// flow control that must not lose a sample while it is descheduled (conbe-record; sizes in
  /// dds_entities.cpp). With Fast DDS's port (512 messages) and the QoS's depths (32), a recorder
  /// not scheduled for 0.2 s lost ~50 samples of each topic at lockstep's rate; with these, none in
  /// 0.3 s gaps, most 0.5 s ones too.
  bool deep_receive_buffers = false;
  /// The component's declared topics (interface.hpp): a publisher or subscription it does not
  /// declare is an InterfaceError; --help lists them, --interface prints them. None: unchecked
  /// (test rigs and benchmarks that make a Node themselves).
  std::optional<Interface> interface;

  /// The defaults, with the first line of --help.
  static NodeOptions described(std::string description) {
    NodeOptions options;
    options.description = std::move(description);
    return options;
  }
};

class Node {
 public:
  /// Parses the command line, loads and validates `params`, creates the participant.
  /// Throws ConfigError (bad parameters) or std::runtime_error (DDS could not start); after --help,
  /// --version or a usage error (already printed) it throws what only run_component catches.
  Node(std::string name, Parameters params, int argc, char** argv, NodeOptions options = {});
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  [[nodiscard]] const std::string& name() const;
  [[nodiscard]] const Parameters& params() const;
  [[nodiscard]] const Logger& log() const;

  /// `topic` is the ROS-style relative name ("features/head"); the DDS topic is "rt/conbe/<topic>".
  /// A name starting with '/' is taken as absolute ("/rosout" -> "rt/rosout").
  template <class T> Publisher<T> publisher(const std::string& topic, Qos qos);
  template <class T> Subscription subscribe(const std::string& topic, Qos qos, std::function<void(const T&)> callback);
  /// As subscribe, with each sample's writer (hw_dynamixel takes targets only from motion's).
  template <class T>
  Subscription subscribe_with_origin(const std::string& topic, Qos qos, std::function<void(const T&, const SampleOrigin&)> callback);

  /// A wall-clock timer, run on the spin thread. For the camera, the hardware and tools only:
  /// pipeline components compute from their inputs' stamps.
  void every(std::chrono::nanoseconds period, std::function<void()> callback);
  /// `callback` once, on the spin thread, at `when` (steady clock): a component that knows when its
  /// next work is due sleeps until then instead of polling (replay's real-time pace).
  void at(std::chrono::steady_clock::time_point when, std::function<void()> callback);

  /// Run on the spin thread after discovery's graph changed (an endpoint or participant came,
  /// went or matched): a recorder subscribes to a new topic there (a component about to publish
  /// waits for that reader: NodeOptions::records).
  void on_graph_change(std::function<void()> callback);

  /// Diagnostics: health level, a readable status, and key/values; published at 1 Hz on
  /// `diagnostics` as one DiagnosticStatus named after the component.
  void set_status(Health level, const std::string& message);
  void set_value(const std::string& key, const std::string& value);
  void set_value(const std::string& key, double value);

  /// Runs callbacks until shutdown() or SIGINT/SIGTERM. Returns the exit code given to shutdown().
  int spin();
  void shutdown(int exit_code = 0);
  /// Runs `hook` once when the component stops: on the spin thread as soon as spin() returns
  /// (before any DDS entity is deleted, so it does not depend on the teardown), or, when the stop
  /// hangs past its deadline, on the signal thread just before the forced exit. For what must
  /// happen whatever else fails (hw_dynamixel: torque off). It must not call into DDS.
  void on_stop(std::function<void()> hook);
  [[nodiscard]] bool ok() const;

  /// Waits (wall clock) until every listed topic has at least one remote publisher and one remote
  /// subscriber, or the timeout passes. Returns whether it happened. Replay uses it before lockstep.
  bool wait_for_topics(const std::vector<std::string>& topics, std::chrono::milliseconds timeout);
  /// Waits (wall clock) until every conbe component discovery shows on this host has shown an
  /// endpoint (the two participants paired), and at least until every live peer has announced
  /// itself once (1.5 s after the participant came up), or the timeout passes or the component stops. Returns
  /// whether they all paired. Meanwhile the pairing watch runs here too (a pair that never pairs
  /// gets this component or its peer restarted: components/runtime/src/pairing_watch.hpp). Replay
  /// uses it before its first frame, so that no frame is played into a pair that is not there.
  /// And until every recorder discovery shows (NodeOptions::records, on any host) has matched each
  /// of this component's writers on the topics it records.
  /// With NodeOptions::gates_pairing, until every pair of components on this host has paired too;
  /// the timeout is then at least long enough for the watch to heal a stalled pair (twice its
  /// timeout and a restart).
  bool wait_until_paired(std::chrono::milliseconds timeout);
  /// Whether wait_until_paired covers every pair of components on this host, not only this one's:
  /// NodeOptions::gates_pairing, and not through a discovery server (which shows a client only the
  /// endpoints that concern it; wait_until_paired is then true at once).
  [[nodiscard]] bool gates_every_pair() const;
  /// With NodeOptions::gates_pairing: a pair of components on this host that has not paired now
  /// ("motivation (pid 412) has not paired with dopamine (pid 405)"), or a change of the components
  /// moments ago (one may be restarting); nullopt when every pair paired (or without the option).
  /// The stall detector holds its verdict while one is being healed.
  [[nodiscard]] std::optional<std::string> unpaired_pair();
  /// Every endpoint discovered so far (this participant's own included).
  [[nodiscard]] std::vector<EndpointInfo> endpoints() const;
  /// Every other participant discovered so far, and whether it authenticated.
  [[nodiscard]] std::vector<ParticipantInfo> participants() const;
  /// Subscribes to a topic of any registered type, delivering each sample as JSON (monitor tools).
  Subscription subscribe_json(const std::string& dds_topic, const std::string& type_name, Qos qos,
                      std::function<void(const std::string& json)> callback);

  /// Topics as bytes: any topic, by its DDS name ("rt/conbe/emotion") and DDS type name, as
  /// serialized CDR, without decoding (a bridge, a recorder). One process uses a type either as
  /// bytes or decoded, not both (std::logic_error); the heartbeat decodes diagnostic_msgs, so a
  /// process that takes /diagnostics as bytes turns NodeOptions::heartbeat off.
  RawPublisher raw_publisher(const std::string& dds_topic, const std::string& type_name, Qos qos);
  Subscription subscribe_raw(const std::string& dds_topic, const std::string& type_name, Qos qos,
                             std::function<void(const RawMessage&)> callback);

  /// Ends a subscription (conbe-bridge reads a topic only while a client wants it): its DataReader
  /// is deleted, so its writers see it unmatched and stop sending to it, and samples it had
  /// received but not yet delivered are dropped. The topic can be subscribed again later (a new
  /// Subscription). From any thread, also from a callback (its own included); resets
  /// `subscription`, and returns false if it named no live subscription of this Node.
  /// What is guaranteed once it returns:
  ///   - from outside a callback: no callback of the subscription runs any more, none is running,
  ///     and the reader is deleted. It waits for a callback of this Node that is running, so do
  ///     not call it while holding a lock that a callback of this Node takes.
  ///   - from inside a callback (on the spin thread or a DDS thread): no further callback of the
  ///     subscription starts (the running one, perhaps the caller, finishes); the reader is deleted
  ///     on the spin thread right after the current callbacks, not before unsubscribe returns.
  /// Its counts stay in the diagnostics and the stop summary ("samples: ... received TOPIC=N").
  bool unsubscribe(Subscription& subscription);

  [[nodiscard]] static std::string dds_topic_name(const std::string& topic);

 private:
  std::shared_ptr<detail::WriterImpl> make_writer(const std::string& topic, Qos qos, const TypeInfo& type);
  Subscription make_reader(const std::string& topic, Qos qos, const TypeInfo& type,
                           std::function<void(const void*)> callback);
  Subscription make_reader_with_origin(const std::string& topic, Qos qos, const TypeInfo& type,
                                       std::function<void(const void*, const SampleOrigin&)> callback);
  std::unique_ptr<detail::NodeImpl> impl_;
};

/// Runs a component: builds the Node, calls `setup`, spins, and turns every error into a clear
/// message and a non-zero exit code (2 for a bad command line or configuration, 1 otherwise).
/// --help and --version print and return 0 before any DDS entity exists.
int run_component(const std::string& name, Parameters params, int argc, char** argv,
                  const std::function<void(Node&)>& setup, NodeOptions options = {});

// ---- templates --------------------------------------------------------------------------------

namespace detail {
/// Messages that carry the camera frame they derive from (a FrameRef named `frame`).
template <class T, class = void> struct carries_frame : std::false_type {};
template <class T>
struct carries_frame<T, std::void_t<decltype(std::declval<const T&>().frame().source_publish_time_ns())>>
    : std::true_type {};

bool writer_write(const WriterImpl& writer, const void* sample);
/// The frame's age (wall clock now - its source_publish_time_ns) as the writer published it, once
/// per frame: the per-stage latency of the chain (diagnostics and the log; measurement only).
void writer_frame_published(const WriterImpl& writer, int64_t source_publish_time_ns);
int writer_matched(const WriterImpl& writer);
const std::string& writer_topic(const WriterImpl& writer);
}  // namespace detail

template <class T> bool Publisher<T>::publish(const T& msg) const {
  validate(msg);  // throws std::invalid_argument on a bound violation: a developer's error
  const bool ok = detail::writer_write(*writer_, &msg);
  if constexpr (detail::carries_frame<T>::value)
    if (ok) detail::writer_frame_published(*writer_, msg.frame().source_publish_time_ns());
  return ok;
}
template <class T> int Publisher<T>::matched_subscribers() const { return detail::writer_matched(*writer_); }
template <class T> const std::string& Publisher<T>::topic() const { return detail::writer_topic(*writer_); }

template <class T> Publisher<T> Node::publisher(const std::string& topic, Qos qos) {
  return Publisher<T>(make_writer(topic, qos, type_info<T>()));
}

template <class T>
Subscription Node::subscribe(const std::string& topic, Qos qos, std::function<void(const T&)> callback) {
  return make_reader(topic, qos, type_info<T>(),
              [cb = std::move(callback)](const void* sample) { cb(*static_cast<const T*>(sample)); });
}

template <class T>
Subscription Node::subscribe_with_origin(const std::string& topic, Qos qos,
                                         std::function<void(const T&, const SampleOrigin&)> callback) {
  return make_reader_with_origin(topic, qos, type_info<T>(), [cb = std::move(callback)](const void* sample, const SampleOrigin& o) {
    cb(*static_cast<const T*>(sample), o);
  });
}

}  // namespace conbe::rt
