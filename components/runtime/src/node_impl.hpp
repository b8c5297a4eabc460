#pragma once
// The Node's state and its wiring of the runtime's parts: the command line, the DDS entities, the
// writers and subscriptions, the executor that runs the callbacks, the discovery records, the
// heartbeat, ros_discovery_info and the stop (signals, hooks, deadline). Internal to the runtime.

#include "conbe/runtime/node.hpp"
#include "dds_entities.hpp"
#include "discovery_graph.hpp"
#include "discovery_listener.hpp"
#include "executor.hpp"
#include "heartbeat.hpp"
#include "pairing_gate.hpp"
#include "pairing_watch.hpp"
#include "reader.hpp"
#include "ros_discovery_info.hpp"
#include "stop_hooks.hpp"
#include "stop_signals.hpp"
#include "writer.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace conbe::rt::detail {

class NodeImpl {
 public:
  NodeImpl(std::string name, Parameters params, int argc, char** argv, const NodeOptions& options);
  ~NodeImpl();
  NodeImpl(const NodeImpl&) = delete;
  NodeImpl& operator=(const NodeImpl&) = delete;

  std::shared_ptr<WriterImpl> make_writer(const std::string& topic, Qos qos, const TypeInfo& type);
  /// Throws InterfaceError unless the component declares publishing `dds_name` so (interface.hpp).
  /// Node's publishers are checked; the runtime's own writers (make_writer) are not.
  void check_publisher_declared(const std::string& dds_name, Qos qos, const TypeInfo& type) const;
  /// A subscription; returns its executor source.
  size_t make_reader(const std::string& dds_name, Qos qos, const TypeInfo& type, std::function<void(const void*)> cb);
  size_t make_reader(const std::string& dds_name, Qos qos, const TypeInfo& type,
                     std::function<void(const void*, const SampleOrigin&)> cb, bool with_origin,
                     bool runtime_own = false);  // one of the runtime's topics (interface.cpp): not the component's to declare
  /// Node::unsubscribe: false if `source` is no subscription (any more).
  bool unsubscribe(size_t source);

  int spin();
  void add_stop_hook(std::function<void()> hook) { stop_hooks_.add(std::move(hook)); }
  void set_status(Health level, const std::string& message);
  void set_value(const std::string& key, const std::string& value);
  [[nodiscard]] std::vector<ParticipantInfo> participants() const;

  const std::string name_;
  Parameters params_;
  Logger log_;
  Executor executor_;
  DiscoveryGraph graph_;

  /// Node::wait_until_paired.
  bool wait_until_paired(std::chrono::milliseconds timeout);
  [[nodiscard]] bool gates_every_pair() const { return gate_source_.has_value(); }
  /// What the pairing gate waits for now (NodeOptions::gates_pairing), or nullopt.
  [[nodiscard]] std::optional<std::string> unpaired_pair();
  /// Node::on_graph_change (before spin()).
  void on_graph_change(std::function<void()> callback) { graph_callbacks_.push_back(std::move(callback)); }
 private:
  std::shared_ptr<WriterImpl> make_dds_writer(const std::string& dds_name, Qos qos, const TypeInfo& type, bool in_graph);
  void publish_graph();
  void publish_parameters();
  void on_ready(size_t source);
  void drain(size_t source);
  const SampleOrigin& origin(ReaderEntry& e, const eprosima::fastrtps::rtps::GUID_t& writer);
  /// Deletes an unsubscribed reader's DataReader (then Fast DDS calls its listener no more) and
  /// the entry. Never on a thread inside a callback: that may be a DDS thread inside this
  /// reader's own listener.
  void delete_reader(std::unique_ptr<ReaderEntry> entry);
  /// The readers unsubscribed from inside a callback, deleted on the spin thread.
  void delete_retired_readers();
  [[nodiscard]] ReaderCounts counts(const ReaderEntry& e, bool with_lost) const;
  /// Under mutex_. `with_lost`: ask Fast DDS each live reader's SAMPLE_LOST count (the stop
  /// summary; the heartbeat does not show it).
  [[nodiscard]] NodeReport report(bool with_lost) const;
  void start_heartbeat();
  /// Every second: a peer discovery found but never paired with (pairing_watch.hpp).
  void check_pairing();
  /// For check_pairing's report of a pair that never paired: how far discovery got with `peer`.
  [[nodiscard]] std::string stalled_step(const PairingPeer& peer) const;
  /// The pids of the participants on this host that discovery shows paired with this one.
  [[nodiscard]] std::set<long> paired_pids_on_host() const;
  /// The gating component's heartbeat reader (NodeOptions::gates_pairing).
  void on_pairing_report(const diagnostic_msgs::msg::DiagnosticArray& array);
  /// What the pairing gate waits for (pairing_gate.hpp), or nullopt when it is open.
  [[nodiscard]] std::optional<std::string> gate_waits_for();

  void publish_diagnostics(bool final);
  /// On the spin thread after a change of the graph: a heartbeat 0.1 s after the graph's last
  /// change when this component's pairs on its host changed or its heartbeat has a new reader,
  /// instead of up to a second later (a gating component waits for it).
  void report_changed_pairs();
  /// The final status, and every writer's last samples acknowledged by its reliable readers
  /// (bounded: a second, or a quarter of the stop grace).
  void publish_final_diagnostics();
  [[noreturn]] void force_exit();

  NodeOptions options_;
  DdsConfig dds_config_;
  ParticipantRecord self_;
  std::unique_ptr<PairingWatch> pairing_;
  /// NodeOptions::gates_pairing: each component's newest `paired_pids`, by its pid (pairing_gate.hpp).
  std::mutex gate_mutex_;
  std::map<long, std::set<long>> pairing_reports_;
  std::optional<size_t> gate_source_;  // the heartbeat reader's executor source
  PairingGate gate_;                   // under gate_mutex_
  std::chrono::steady_clock::time_point gate_reported_at_{};  // when the gate last said what it waits for
  std::mutex pairing_mutex_;  // check_pairing runs on the spin thread, or in wait_until_paired before spin()
  std::chrono::steady_clock::time_point created_at_;  // when the participant came up
  // CONBE_LAUNCH_PEERS: the pids of the conbe components its launcher had started before it.
  // Discovery showing them all is what the announcement period's wait is for (wait_until_paired).
  std::set<long> launch_peers_;
  std::vector<std::function<void()>> graph_callbacks_;  // Node::on_graph_change
  uint64_t callbacks_generation_ = 0;  // the graph's generation they last ran for
  uint64_t pairs_generation_ = 0;  // the graph's generation report_changed_pairs last looked at
  std::optional<std::chrono::steady_clock::time_point> pairs_changed_at_;  // when it last saw it change
  std::optional<std::set<long>> reported_pairs_;  // paired_pids of the last heartbeat, under mutex_
  int readers_seen_ = 0;  // the readers the heartbeat's writer had matched at report_changed_pairs' last look
  bool secured_ = false;  // DDS Security on for this participant
  std::optional<ComponentInterface> declared_;  // the declared topics resolved for the parameters (interface.hpp)

  mutable std::mutex mutex_;
  Health health_ = Health::Ok;
  std::string status_message_ = "running";
  std::map<std::string, std::string> values_;

  std::atomic<bool> spinning_{false};
  std::mutex callback_mutex_;  // callbacks run one at a time
  std::atomic<std::thread::id> callback_owner_{};
  DiscoveryListener discovery_{graph_, log_};
  std::vector<std::shared_ptr<WriterImpl>> writers_;
  std::shared_ptr<WriterImpl> diagnostics_;  // the heartbeat's writer; null without a heartbeat
  std::vector<std::unique_ptr<ReaderEntry>> readers_;   // by executor source; null once unsubscribed
  std::vector<std::unique_ptr<ReaderEntry>> retired_;   // unsubscribed inside a callback, not yet deleted
  std::vector<std::unique_ptr<ReaderEntry>> undeleted_; // unsubscribed, but Fast DDS refused to delete the reader
  std::map<std::string, ReaderCounts> unsubscribed_;    // by topic: what the deleted readers counted
  const SampleOrigin no_origin_{};  // for subscribers that did not ask
  SampleOrigin unnamed_;  // the last origin discovery had not named yet (drain runs one at a time)
  std::vector<eprosima::fastrtps::rtps::GUID_t> reader_gids_, writer_gids_;  // the node's, for ros_discovery_info
  std::shared_ptr<WriterImpl> graph_writer_;
  std::unique_ptr<GraphInfoListener> graph_listener_;  // observers: the other participants' ros_discovery_info
  std::mutex graph_mutex_;  // one ros_discovery_info sample at a time, the newest last

  StopHooks stop_hooks_;
  std::chrono::milliseconds stop_grace_{5000};
  std::unique_ptr<StopSignals> stop_signals_;  // with NodeOptions::install_signal_handlers
  std::unique_ptr<DdsEntities> dds_;  // declared last: destroyed first, before listeners
};

}  // namespace conbe::rt::detail
