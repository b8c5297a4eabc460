#pragma once
// What discovery has shown this participant of the DDS graph: the participants (name, host, pid,
// the identity they claim and whether their handshake succeeded), every endpoint (this
// participant's own included) and, for observers, the ROS node of each endpoint from
// ros_discovery_info. Fed by DiscoveryListener (discovery_listener.hpp) and GraphInfoListener from
// Fast DDS's threads, read by the Node from any thread. Holds no DDS entity, so the bookkeeping is
// tested alone. Internal to the runtime.

#include "conbe/runtime/node.hpp"
#include "conbe/runtime/qos.hpp"
#include "conbe/runtime/topic_filter.hpp"
#include "pairing_watch.hpp"

#include <fastdds/rtps/common/Guid.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace conbe::rt::detail {

/// A participant as its discovery data announces it.
struct ParticipantRecord {
  std::string name;
  std::string host;
  long pid = 0;
  std::string identity;  // the subject its identity token announces (dds.cert.sn), "" without one
  bool conbe = false;        // it announces conbe.pid: a conbe participant, which always has endpoints
  bool restartable = false;  // conbe.restartable: its launcher restarts it on failure
  bool observer = false;     // conbe.observer: a monitoring participant (NodeOptions::observer)
  int64_t started_ns = 0;    // conbe.started_ns: when its participant was created (wall clock)
  std::optional<TopicFilter> records = std::nullopt;  // conbe.records: a recorder, and what it records (NodeOptions::records)
};

/// "01.0f.aa.bb.cc.dd.ee.ff.00.11.22.33|0.0.1.3", as Fast DDS prints a GUID (EndpointInfo::guid).
[[nodiscard]] std::string to_string(const eprosima::fastrtps::rtps::GUID_t& guid);
/// The participant part of a GUID, as printed: "01.0f.aa.bb.cc.dd.ee.ff.00.11.22.33".
[[nodiscard]] std::string guid_prefix(const eprosima::fastrtps::rtps::GUID_t& guid);

class DiscoveryGraph {
 public:
  using GUID = eprosima::fastrtps::rtps::GUID_t;

  /// A participant appeared or changed its announcement (`seen`: now; the first one is kept). True
  /// when it is the first announcement of a participant dropped before (participant_removed).
  bool participant_discovered(const GUID& guid, const ParticipantRecord& record,
                              std::chrono::steady_clock::time_point seen = std::chrono::steady_clock::now());
  /// A participant left, or was `dropped`: nothing was heard from it for its lease. It and all its
  /// endpoints and node names are forgotten; a dropped one is remembered as such, since it may come
  /// back (ParticipantInfo::came_back). Returns what it had announced, if it was known.
  std::optional<ParticipantRecord> participant_removed(const GUID& guid, bool dropped = false);
  /// The outcome of the DDS Security handshake with a participant.
  void participant_authenticated(const GUID& guid, bool authorized);
  /// A remote endpoint appeared (`removed` false) or went.
  void endpoint_discovered(bool removed, bool is_publisher, const GUID& guid, const std::string& topic,
                           const std::string& type, bool reliable, bool transient_local);
  /// One of this participant's own endpoints (Fast DDS does not announce them to its own listener).
  void add_local(const GUID& guid, bool is_publisher, const std::string& topic, const std::string& type, Qos qos,
                 const ParticipantRecord& self);
  void remove_local(const GUID& guid);
  /// The ROS node name ("/cognition") of each endpoint of one participant, from its
  /// ros_discovery_info; replaces what that participant announced before.
  void set_nodes(const GUID& participant, const std::map<GUID, std::string>& node_of_endpoint);

  /// Every endpoint, with its participant's name, host and pid and its ROS node where known.
  [[nodiscard]] std::vector<EndpointInfo> endpoints() const;
  /// Every participant but `self_prefix`; `secured`: whether this one authenticates the others
  /// (then one without an outcome yet is Pending, else NotChecked).
  [[nodiscard]] std::vector<ParticipantInfo> participants(const std::string& self_prefix, bool secured) const;
  /// Every participant but `self_prefix`, with when it was first seen and whether an endpoint of it
  /// was ever shown (pairing_watch.hpp). `secured`: whether this participant is (a secured peer
  /// never pairs with one that is not).
  [[nodiscard]] std::vector<PairingPeer> pairing_peers(const std::string& self_prefix, bool secured) const;
  /// Whether discovery shows a writer of the participant `prefix` on the DDS topic.
  [[nodiscard]] bool has_writer(const std::string& prefix, const std::string& topic) const;
  /// One of this participant's readers or writers matched (or unmatched) a remote endpoint
  /// (on_subscription_matched / on_publication_matched).
  void endpoint_matched(const GUID& local, const GUID& remote, bool matched);
  /// How many readers of the DDS topic discovery shows (this participant's own included).
  [[nodiscard]] int readers_of(const std::string& topic) const;
  /// Waits until every topic has a publisher and a subscriber, the timeout passes (false) or
  /// `stopped` says so (false; polled every 50 ms).
  bool wait_for(const std::vector<std::string>& topics, std::chrono::milliseconds timeout,
                const std::function<bool()>& stopped);
  /// The writer `guid` and its participant's name ("" while discovery has not named it).
  [[nodiscard]] SampleOrigin origin_of(const GUID& guid) const;
  /// Counts every change of the graph: a reader of it that saw this number sees nothing new.
  [[nodiscard]] uint64_t generation() const { return generation_.load(); }
  /// Called (under the graph's lock, on a DDS thread: it must only flag work) after every change.
  /// Set once, before any participant exists.
  void set_on_change(std::function<void()> on_change) { on_change_ = std::move(on_change); }

 private:
  void forget_nodes(const std::string& prefix);
  /// The oldest endpoint pair of this participant and `peer_prefix` that should match and has not
  /// (into peer.unmatched_since / unmatched). Under mutex_.
  void unmatched_endpoints(const std::string& self_prefix, const std::string& peer_prefix, PairingPeer& peer) const;
  /// The first of this participant's writers that the recorder `peer_prefix` records (`records`) and
  /// whose topic none of its readers has matched yet (into peer.unrecorded). Under mutex_.
  void unrecorded_writer(const std::string& self_prefix, const std::string& peer_prefix, const TopicFilter& records,
                         PairingPeer& peer) const;
  void changed() {
    ++generation_;
    cv_.notify_all();
    if (on_change_) on_change_();
  }

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::atomic<uint64_t> generation_{0};
  std::function<void()> on_change_;
  std::map<std::string, ParticipantRecord> participants_;  // by GUID prefix
  std::map<std::string, bool> authenticated_;              // by GUID prefix: the handshake's outcome
  std::map<std::string, std::chrono::steady_clock::time_point> first_seen_;  // by GUID prefix
  std::set<std::string> dropped_;    // GUID prefixes of participants dropped by their lease, not back yet
  std::set<std::string> came_back_;  // dropped ones that announced themselves again (until they leave)
  std::set<std::string> paired_;  // GUID prefixes of which an endpoint was discovered
  std::map<std::string, EndpointInfo> endpoints_;          // by GUID
  std::map<std::string, std::chrono::steady_clock::time_point> endpoint_seen_;  // by GUID: first discovered
  std::set<std::pair<std::string, std::string>> matched_;  // (local endpoint, remote endpoint) GUIDs
  std::map<std::string, std::string> node_of_;             // endpoint GUID -> ROS node, from ros_discovery_info
};

}  // namespace conbe::rt::detail
