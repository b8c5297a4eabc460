#include "node_impl.hpp"

#include "node_command_line.hpp"
#include "parameters_message.hpp"
#include "conbe/runtime/time.hpp"

#include <DiagnosticArrayPubSubTypes.h>

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace conbe::rt::detail {

namespace dds = eprosima::fastdds::dds;

namespace {
// Discovery shows a conbe peer's endpoints within about a second of the peer itself under a
// loaded test run; a peer without any after this long never paired (pairing_watch.hpp). With DDS
// Security every pair first runs a handshake whose lost messages are resent only every 0.5-4 s,
// then exchanges keys, then announces its endpoints encrypted: with two secured robots at once
// (load 5-8) 4-5 pairs a launch were still unpaired after 6 s, and restarting them only added
// handshakes (one launch in two stalled on the restarts).
constexpr std::chrono::milliseconds kPairingTimeout{6000};
constexpr std::chrono::milliseconds kSecuredPairingTimeout{20000};
// How often a participant announces itself (leaseDuration_announcementperiod in dds_entities.cpp),
// and the margin for an announcement to arrive and be processed after it was sent.
constexpr std::chrono::milliseconds kAnnouncementPeriod{1000};
constexpr std::chrono::milliseconds kAnnouncementDelivery{500};

std::string hostname() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}
}  // namespace

NodeImpl::NodeImpl(std::string name, Parameters params, int argc, char** argv, const NodeOptions& options)
    : name_(std::move(name)), params_(std::move(params)), log_(name_), options_(options) {
  if (const char* level = std::getenv("CONBE_LOG_LEVEL"); level && std::string(level) == "debug")
    log_.set_threshold(LogLevel::Debug);
  NodeCommandLine cli = parse_node_command_line(name_, params_, argc, argv, options_);
  declared_ = std::move(cli.declared);
  dds_config_ = DdsConfig::load(cli.dds_file);
  const auto security = SecurityConfig::from_environment(cli.enclave, log_);
  secured_ = security.has_value();
  discovery_.set_secured(secured_);
  self_.name = name_;
  self_.host = hostname();
  self_.pid = static_cast<long>(getpid());
  // Set by conbe-launch for a component it restarts on failure (pairing_watch.hpp).
  if (const char* restartable = std::getenv("CONBE_RESTARTABLE")) self_.restartable = std::string(restartable) == "1";
  self_.started_ns = wall_clock_ns();
  if (options_.records) self_.records = options_.records(params_);
  if (const char* peers = std::getenv("CONBE_LAUNCH_PEERS")) {
    auto pids = parse_pids(peers);
    if (!pids) throw ConfigError(std::string("$CONBE_LAUNCH_PEERS: expected pids separated by commas, got '") + peers + "'");
    launch_peers_ = std::move(*pids);
  }
  try {
    pairing_ = std::make_unique<PairingWatch>(
        pairing_timeout_from_environment(secured_ ? kSecuredPairingTimeout : kPairingTimeout));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }

  // A log line written into a closed pipe (the launcher was killed) must not kill the process
  // before it has shut down in order: write(2) gets EPIPE instead, which the Logger ignores.
  ::signal(SIGPIPE, SIG_IGN);
  stop_grace_ = stop_grace_from_environment();
  if (options_.install_signal_handlers) {
    // Before any DDS thread exists, so that all of them inherit the blocked stop signals.
    stop_signals_ = std::make_unique<StopSignals>(
        stop_grace_,
        [this](int sig) {
          // Stop first, log second: the log may be a pipe nobody reads any more.
          executor_.stop(0);
          log_.info("received ", sig == SIGINT ? "SIGINT" : "SIGTERM", ", shutting down");
        },
        [this] { force_exit(); });
  }

  // The spin thread looks at every change: Node::on_graph_change, and the heartbeat on a change of pairs.
  graph_.set_on_change([this] { executor_.wake(); });
  try {
    dds_ = std::make_unique<DdsEntities>(
        name_, dds_config_, options_.observer,
        options_.deep_receive_buffers ? ReceiveBuffers::Deep : ReceiveBuffers::Default, self_, security, &discovery_);
    created_at_ = std::chrono::steady_clock::now();
    if (security) log_.info("secured: enclave '", security->enclave, "' of keystore ", security->keystore);
    graph_writer_ = make_dds_writer("ros_discovery_info", Qos::State,
                                    type_info<rmw_dds_common::msg::ParticipantEntitiesInfo>(), false);
    publish_graph();
    if (options_.observer) {
      graph_listener_ = std::make_unique<GraphInfoListener>(graph_);
      dds_->create_reader("ros_discovery_info", Qos::State, type_info<rmw_dds_common::msg::ParticipantEntitiesInfo>(),
                          graph_listener_.get());
    }
    if (options_.heartbeat) start_heartbeat();
    if (options_.gates_pairing && dds_config_.discovery != Discovery::Server)
      gate_source_ = make_reader(
          Node::dds_topic_name("/diagnostics"), Qos::Diagnostics, type_info<diagnostic_msgs::msg::DiagnosticArray>(),
          [this](const void* sample, const SampleOrigin&) {
            on_pairing_report(*static_cast<const diagnostic_msgs::msg::DiagnosticArray*>(sample));
          },
          false, true);
    // Not through a discovery server: a client learns of a peer's endpoints only where their topics
    // meet (Discovery Server v2 shares what is relevant to each client), so a peer without any is
    // no sign of a stall there.
    if (dds_config_.discovery != Discovery::Server) executor_.add_timer(std::chrono::seconds(1), [this] { check_pairing(); });
    publish_parameters();
  } catch (...) {
    // A constructor that throws skips ~NodeImpl: the signal thread is joined here, before the
    // members its callbacks use go.
    stop_signals_.reset();
    throw;
  }
}

NodeImpl::~NodeImpl() {
  executor_.stop(executor_.exit_code());
  stop_hooks_.run(log_);  // if spin() never ran
  // The entities first: only then can no DDS thread call a listener any more, and the listeners
  // (owned by readers_) may go. The signal thread last, so that its stop deadline also covers a
  // teardown that hangs.
  dds_.reset();
  readers_.clear();
  retired_.clear();
  undeleted_.clear();
  stop_signals_.reset();
}

/// The stop did not finish in time (a callback or a DDS call that does not return): run the stop
/// hooks (unless the spin thread already runs them) and leave without unwinding anything.
void NodeImpl::force_exit() {
  stop_hooks_.run(log_);
  log_.error("did not stop within ", stop_grace_.count() / 1000.0,
             " s of the signal (a callback or the DDS teardown is stuck): forcing the exit");
  ::_exit(kForcedExitCode);
}

void NodeImpl::set_status(Health level, const std::string& message) {
  std::lock_guard lock(mutex_);
  health_ = level;
  status_message_ = message;
}

void NodeImpl::set_value(const std::string& key, const std::string& value) {
  std::lock_guard lock(mutex_);
  values_[key] = value;
}

std::vector<ParticipantInfo> NodeImpl::participants() const {
  return graph_.participants(guid_prefix(dds_->participant_guid()), secured_);
}

void NodeImpl::check_publisher_declared(const std::string& dds_name, Qos qos, const TypeInfo& type) const {
  if (declared_) check_declared(*declared_, Direction::Publish, dds_name, type.name, qos);
}

std::shared_ptr<WriterImpl> NodeImpl::make_writer(const std::string& topic, Qos qos, const TypeInfo& type) {
  return make_dds_writer(Node::dds_topic_name(topic), qos, type, true);
}

/// `in_graph`: the writer belongs to the component's node in ros_discovery_info (all but that
/// topic's own writer).
std::shared_ptr<WriterImpl> NodeImpl::make_dds_writer(const std::string& dds_name, Qos qos, const TypeInfo& type,
                                                      bool in_graph) {
  const Conversion conv = conversion(type, dds_->registered_raw(type.name));
  dds::DataWriter* w = dds_->create_writer(dds_name, qos, conv.wire);
  graph_.add_local(w->guid(), true, dds_name, type.name, qos, self_);
  auto writer = std::make_shared<WriterImpl>(w, dds_name, conv.to_wire);
  {
    std::lock_guard lock(mutex_);
    writers_.push_back(writer);
    if (in_graph) writer_gids_.push_back(w->guid());
  }
  if (in_graph) publish_graph();
  return writer;
}

size_t NodeImpl::make_reader(const std::string& dds_name, Qos qos, const TypeInfo& type, std::function<void(const void*)> cb) {
  return make_reader(dds_name, qos, type, [cb = std::move(cb)](const void* sample, const SampleOrigin&) { cb(sample); }, false);
}

size_t NodeImpl::make_reader(const std::string& dds_name, Qos qos, const TypeInfo& type,
                             std::function<void(const void*, const SampleOrigin&)> cb, bool with_origin,
                             bool runtime_own) {
  if (declared_ && !runtime_own) check_declared(*declared_, Direction::Subscribe, dds_name, type.name, qos);
  const Conversion conv = conversion(type, dds_->registered_raw(type.name));
  auto entry = std::make_unique<ReaderEntry>();
  entry->topic = dds_name;
  entry->sample = conv.wire.make_sample();
  entry->with_origin = with_origin;
  if (conv.from_wire) {
    entry->callback = [cb = std::move(cb), convert = conv.from_wire](const void* sample, const SampleOrigin& origin) {
      if (const auto converted = convert(const_cast<void*>(sample))) cb(converted.get(), origin);
    };
  } else {
    entry->callback = std::move(cb);
  }
  const size_t source = executor_.add_source();
  entry->listener = std::make_unique<ReaderListener>([this](size_t s) { on_ready(s); }, source);
  {
    std::lock_guard lock(mutex_);
    if (readers_.size() <= source) readers_.resize(source + 1);
    readers_[source] = std::move(entry);
    ReaderEntry& e = *readers_[source];
    e.reader = dds_->create_reader(dds_name, qos, conv.wire, e.listener.get());
    graph_.add_local(e.reader->guid(), false, dds_name, type.name, qos, self_);
    reader_gids_.push_back(e.reader->guid());
    // Samples may have arrived between creation and now.
    executor_.notify_ready(source);
  }
  publish_graph();
  return source;
}

/// Outside a callback: waits for the running callback (callback_mutex_), so that none of this
/// subscription runs after the reader is gone from readers_, then deletes the reader here. Inside
/// a callback (this thread holds callback_mutex_, perhaps a DDS thread inside this very reader's
/// listener): closes it at once (drain stops taking from it) and leaves the deletion to the spin
/// thread.
bool NodeImpl::unsubscribe(size_t source) {
  const bool in_callback = callback_owner_.load() == std::this_thread::get_id();
  std::unique_lock callbacks(callback_mutex_, std::defer_lock);
  if (!in_callback) callbacks.lock();
  std::unique_ptr<ReaderEntry> entry;
  {
    std::lock_guard lock(mutex_);
    if (source >= readers_.size() || !readers_[source]) return false;
    entry = std::move(readers_[source]);
    entry->closed = true;
    executor_.remove_source(source);  // a hand-off to the spin thread that is pending is dropped
    const auto guid = entry->reader->guid();
    reader_gids_.erase(std::remove(reader_gids_.begin(), reader_gids_.end(), guid), reader_gids_.end());
  }
  graph_.remove_local(entry->reader->guid());
  if (in_callback) {
    {
      std::lock_guard lock(mutex_);
      retired_.push_back(std::move(entry));
    }
    executor_.wake();
  } else {
    callbacks.unlock();
    delete_reader(std::move(entry));
  }
  publish_graph();
  return true;
}

void NodeImpl::delete_reader(std::unique_ptr<ReaderEntry> entry) {
  const ReaderCounts last = counts(*entry, true);
  // Fast DDS detaches the listener and then removes the RTPS reader, which waits for the reader's
  // mutex, the one Fast DDS holds while it calls the listener: once this returns, no DDS thread is
  // in, or will enter, entry->listener.
  if (!dds_->delete_reader(entry->reader)) {
    // Still Fast DDS's: its listener must outlive the participant.
    log_.error("could not delete the reader of ", entry->topic, " (unsubscribed; its samples are no longer delivered)");
    std::lock_guard lock(mutex_);
    undeleted_.push_back(std::move(entry));
    return;
  }
  entry->reader = nullptr;
  std::lock_guard lock(mutex_);
  ReaderCounts& gone = unsubscribed_[last.topic];
  gone.topic = last.topic;
  gone.received += last.received;
  gone.lost += last.lost;
  gone.skipped += last.skipped;
}

void NodeImpl::delete_retired_readers() {
  {
    std::lock_guard lock(mutex_);
    if (retired_.empty()) return;
  }
  // The callback that unsubscribed may still run on a DDS thread (inside drain): wait for it.
  std::lock_guard callbacks(callback_mutex_);
  std::vector<std::unique_ptr<ReaderEntry>> retired;
  {
    std::lock_guard lock(mutex_);
    retired.swap(retired_);
  }
  for (auto& e : retired) delete_reader(std::move(e));
}

/// ros_discovery_info: this participant holds one ROS node, named after the component, with
/// every reader and writer it made (as ROS 2's DDS layers publish it, so `ros2 node list` shows
/// it). Latched, keep-last 1: each new entity republishes the whole list.
void NodeImpl::publish_graph() {
  if (!graph_writer_) return;
  std::lock_guard lock(graph_mutex_);
  std::vector<eprosima::fastrtps::rtps::GUID_t> readers, writers;
  {
    std::lock_guard entities(mutex_);
    readers = reader_gids_;
    writers = writer_gids_;
  }
  auto info = entities_info(dds_->participant_guid(), name_, readers, writers);
  graph_writer_->write(&info);
}

/// `parameters` (latched): the declared parameters and the values this component runs with.
void NodeImpl::publish_parameters() {
  auto out = parameters_message(name_, params_);
  auto writer = make_writer("parameters", Qos::State, type_info<conbe_msgs::msg::NodeParameters>());
  writer->write(&out);
}

/// New samples: once spin() runs, they are taken at once on the DDS thread that announced them
/// (saving a thread hop per message), one callback at a time under callback_mutex_. Before
/// spin(), when this thread is already inside a callback (a local write delivered
/// synchronously), or when another callback runs, the spin thread takes them instead.
///
/// Never wait for callback_mutex_ here: Fast DDS calls this listener with the reader's own mutex
/// held, and the spin thread, holding callback_mutex_, may be taking from that same reader
/// (take_next_sample locks its mutex). Waiting was the replay stall of issue 13: the UDP receive
/// thread held the motivation reader and waited for callback_mutex_, the spin thread held
/// callback_mutex_ and waited for the motivation reader, for ever (and spin() never saw SIGTERM).
void NodeImpl::on_ready(size_t source) {
  if (!spinning_.load() || callback_owner_.load() == std::this_thread::get_id()) {
    executor_.notify_ready(source);
    return;
  }
  std::unique_lock lock(callback_mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    executor_.notify_ready(source);
    return;
  }
  callback_owner_ = std::this_thread::get_id();
  drain(source);
  callback_owner_ = std::thread::id();
}

int NodeImpl::spin() {
  std::vector<size_t> sources;
  std::vector<std::function<void()>*> due;
  spinning_ = true;
  while (executor_.next(sources, due)) {
    {
      std::lock_guard lock(callback_mutex_);
      callback_owner_ = std::this_thread::get_id();
      for (auto* cb : due) (*cb)();
      for (size_t s : sources) drain(s);
      // First, so that what they subscribe to is in the graph the pairs below are reported from.
      if (const uint64_t generation = graph_.generation(); generation != callbacks_generation_) {
        callbacks_generation_ = generation;
        for (auto& cb : graph_callbacks_) cb();
      }
      // As a callback: the heartbeat reaches this participant's own gate reader in-process, whose
      // listener must see the spin thread as the callbacks' owner (on_ready).
      report_changed_pairs();
      callback_owner_ = std::thread::id();
    }
    delete_retired_readers();
  }
  spinning_ = false;
  stop_hooks_.run(log_);
  // A DDS thread may still be inside a callback (on_ready drains there): wait for it, so that the
  // counts below include the sample it took and logged. No callback starts after: drain takes
  // nothing once the executor is stopped. (Without this, a listener once logged 402 samples and
  // reported 401 received.)
  { std::lock_guard callbacks(callback_mutex_); }
  // After the stop hooks (nothing may delay hw_dynamixel's torque-off).
  publish_final_diagnostics();
  // What went through each topic, for soaks and benchmarks (conbe-bench-soak compares published
  // and received).
  NodeReport last;
  {
    std::lock_guard lock(mutex_);
    last = report(true);
  }
  log_.info(sample_summary(last));
  if (const std::string ages = frame_age_summary(last); !ages.empty()) log_.info(ages);
  return executor_.exit_code();
}

void NodeImpl::drain(size_t source) {
  ReaderEntry* e = nullptr;
  {
    std::lock_guard lock(mutex_);
    if (source < readers_.size()) e = readers_[source].get();
  }
  if (!e) return;  // unsubscribed
  dds::SampleInfo info;
  while (!executor_.stopped() && !e->closed &&
         e->reader->take_next_sample(e->sample.get(), &info) == ReturnCode_t::RETCODE_OK) {
    // Under callback_mutex_ (the spin thread's or a DDS thread's, on_ready), as the diagnostics that
    // read `received` and the gaps.
    e->gaps.saw(writer_id(info.sample_identity.writer_guid()), static_cast<uint64_t>(info.sample_identity.sequence_number().to64long()));
    if (!info.valid_data) continue;
    ++e->received;
    e->callback(e->sample.get(), e->with_origin ? origin(*e, info.sample_identity.writer_guid()) : no_origin_);
  }
}

/// The writer of a sample, looked up once per writer (a flood costs one map lookup a sample).
const SampleOrigin& NodeImpl::origin(ReaderEntry& e, const eprosima::fastrtps::rtps::GUID_t& writer) {
  if (const auto known = e.named.find(writer); known != e.named.end()) return known->second;
  SampleOrigin o = graph_.origin_of(writer);
  if (o.participant.empty()) {
    unnamed_ = std::move(o);
    return unnamed_;
  }
  return e.named.emplace(writer, std::move(o)).first->second;
}

ReaderCounts NodeImpl::counts(const ReaderEntry& e, bool with_lost) const {
  ReaderCounts c{e.topic, e.received, 0, e.gaps.missed()};
  if (with_lost) {
    dds::SampleLostStatus lost;
    e.reader->get_sample_lost_status(lost);
    c.lost = static_cast<uint64_t>(lost.total_count);
  }
  return c;
}

NodeReport NodeImpl::report(bool with_lost) const {
  NodeReport r{name_, self_.host, self_.pid, health_, status_message_, values_, {}, {}};
  for (const auto& w : writers_) r.writers.push_back({w->topic(), w->written(), w->failed(), w->frame_ages()});
  for (const auto& e : readers_)
    if (e) r.readers.push_back(counts(*e, with_lost));
  // An unsubscribed reader's counts stay: added to a live reader of its topic, else listed alone.
  for (const auto& [topic, gone] : unsubscribed_) {
    const auto live = std::find_if(r.readers.begin(), r.readers.end(), [&](const ReaderCounts& c) { return c.topic == topic; });
    if (live == r.readers.end()) {
      r.readers.push_back(gone);
      continue;
    }
    live->received += gone.received;
    live->lost += gone.lost;
    live->skipped += gone.skipped;
  }
  return r;
}

void NodeImpl::start_heartbeat() {
  diagnostics_ = make_writer("/diagnostics", Qos::Diagnostics, type_info<diagnostic_msgs::msg::DiagnosticArray>());
  executor_.add_timer(std::chrono::seconds(1), [this] { publish_diagnostics(false); });
}

bool NodeImpl::wait_until_paired(std::chrono::milliseconds timeout) {
  if (dds_config_.discovery == Discovery::Server) return true;  // no sign there (the constructor says why)
  // Gating every pair: long enough for the watch to heal one (a restarted side also has to come up).
  constexpr std::chrono::seconds kRestartAndRejoin{5};
  if (gate_source_)
    timeout = std::max(timeout, std::chrono::duration_cast<std::chrono::milliseconds>(2 * pairing_->timeout() + kRestartAndRejoin));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // A peer unknown yet is not paired either: every live participant announces itself each second
  // (leaseDuration_announcementperiod, dds_entities.cpp), so after that long since our participant
  // came up discovery shows them all.
  auto all_announced = created_at_ + kAnnouncementPeriod + kAnnouncementDelivery;
  auto next_check = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  // What holds the first sample, said once it lasts longer than a healthy start-up, then every 5 s.
  constexpr std::chrono::seconds kHealthyStartUp{3}, kWaitReportPeriod{5};
  const auto say_waiting = [&](std::chrono::steady_clock::time_point now, const std::string& what) {
    if (now < all_announced + kHealthyStartUp || now < gate_reported_at_ + kWaitReportPeriod) return;
    log_.warn(what);
    gate_reported_at_ = now;
  };
  while (!executor_.stopped()) {
    bool all = true;
    std::set<long> launch_peers_seen;
    std::optional<std::string> unrecorded;
    for (const auto& p : graph_.pairing_peers(guid_prefix(dds_->participant_guid()), secured_)) {
      all = all && ((p.paired && !p.unmatched_since) || !p.conbe || p.refused || p.host != self_.host);
      if (p.conbe && p.host == self_.host && launch_peers_.count(p.pid)) launch_peers_seen.insert(p.pid);
      // A recorder, on any host, subscribes to our writers' topics once it has seen them: the first
      // sample waits for its readers (NodeOptions::records).
      if (!p.unrecorded.empty() && !p.refused && !unrecorded)
        unrecorded = p.name + " (pid " + std::to_string(p.pid) + ") records " + ros_topic_of(p.unrecorded) +
                     " and its reader has not matched our writer yet";
    }
    all = all && !unrecorded;
    const auto now = std::chrono::steady_clock::now();
    if (unrecorded) say_waiting(now, "waiting before the first sample: " + *unrecorded);
    // Every component the launcher started before this one is known: none is left to announce itself.
    if (!launch_peers_.empty() && launch_peers_seen == launch_peers_) all_announced = std::min(all_announced, now);
    if (all && now >= all_announced && gate_source_) {
      const auto waits_for = unpaired_pair();
      all = !waits_for;
      if (waits_for) say_waiting(now, "waiting before the first frame: " + *waits_for);  // which pair holds the frames
    }
    if (all && now >= all_announced) return true;
    if (now >= deadline) return false;
    if (now >= next_check) {
      check_pairing();
      next_check = now + std::chrono::seconds(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::set<long> NodeImpl::paired_pids_on_host() const {
  std::set<long> out;
  for (const auto& p : graph_.pairing_peers(guid_prefix(dds_->participant_guid()), secured_))
    if (p.paired && !p.unmatched_since && p.conbe && p.host == self_.host) out.insert(p.pid);
  return out;
}

void NodeImpl::on_pairing_report(const diagnostic_msgs::msg::DiagnosticArray& array) {
  for (const auto& status : array.status()) {
    std::optional<long> pid;
    std::optional<std::set<long>> paired;
    for (const auto& kv : status.values()) {
      if (kv.key() == "pid") pid = std::atol(kv.value().c_str());
      if (kv.key() == kPairedPidsKey) paired = parse_pids(kv.value());
    }
    if (!pid || !paired || status.hardware_id() != self_.host) continue;
    std::lock_guard lock(gate_mutex_);
    pairing_reports_[*pid] = std::move(*paired);
  }
}

std::optional<std::string> NodeImpl::unpaired_pair() {
  if (!gate_source_) return std::nullopt;
  if (!spinning_.load()) {  // before spin() the heartbeats wait in their reader: taken here
    std::lock_guard lock(callback_mutex_);
    callback_owner_ = std::this_thread::get_id();
    drain(*gate_source_);
    callback_owner_ = std::thread::id();
  }
  return gate_waits_for();
}

std::optional<std::string> NodeImpl::gate_waits_for() {
  std::vector<GateMember> members{{name_, self_.pid, false, std::nullopt}};
  std::lock_guard lock(gate_mutex_);
  const std::string diagnostics = Node::dds_topic_name("/diagnostics");
  for (const auto& p : graph_.pairing_peers(guid_prefix(dds_->participant_guid()), secured_)) {
    // A monitoring participant's pairs do not change what the robot computes (and its stall is not
    // one the watch heals from the robot's side): only the robot's components are gated.
    if (!p.conbe || p.observer || p.refused || p.host != self_.host) continue;
    GateMember m{p.name, p.pid, graph_.has_writer(p.prefix, diagnostics), std::nullopt};
    if (const auto r = pairing_reports_.find(p.pid); r != pairing_reports_.end()) m.paired_pids = r->second;
    members.push_back(std::move(m));
  }
  return gate_.waits_for(members, std::chrono::steady_clock::now());
}

std::string NodeImpl::stalled_step(const PairingPeer& peer) const {
  if (!secured_) return "Fast DDS left this pair's endpoint discovery stalled";
  if (!peer.authenticated) return "their DDS Security handshake has not ended";
  return "their DDS Security handshake succeeded; Fast DDS left the key exchange or the secure endpoint discovery after it stalled";
}

void NodeImpl::check_pairing() {
  using Action = PairingVerdict::Action;
  std::lock_guard lock(pairing_mutex_);
  const auto v = pairing_->look({guid_prefix(dds_->participant_guid()), self_.host, options_.observer, self_.restartable,
                                 self_.started_ns},
                                graph_.pairing_peers(guid_prefix(dds_->participant_guid()), secured_), std::chrono::steady_clock::now());
  if (v.action == Action::None) return;
  std::ostringstream what;
  what << "participant '" << v.peer.name << "' (pid " << v.peer.pid << ") ";
  if (v.peer.paired)
    what << std::fixed << std::setprecision(1) << v.peer.unmatched << " were discovered " << v.waited_s
         << " s ago and never matched (Fast DDS left this endpoint pair's matching stalled)";
  else
    what << "was discovered " << std::fixed << std::setprecision(1) << v.waited_s
         << " s ago and discovery still shows none of its endpoints: the two never paired (" << stalled_step(v.peer) << ")";
  switch (v.action) {
    case Action::RestartSelf:
      log_.error(what.str(), "; exiting (code ", kUnpairedExitCode,
                 ") for the launcher to start this component again as a new participant");
      executor_.stop(kUnpairedExitCode);
      break;
    case Action::WaitForPeer:
      log_.warn(what.str(), "; it is the one to restart (its launcher restarts it, and it started later)");
      break;
    case Action::Stuck:
      log_.error(what.str(), "; neither of us leaves (only a component its launcher restarts, CONBE_RESTARTABLE, "
                 "leaves, for a peer on its own host and not for a monitoring one), so the pair stays unpaired: "
                 "restart one of them");
      break;
    case Action::None: break;
  }
}

/// The component's status, its counts and values, on /diagnostics.
void NodeImpl::publish_diagnostics(bool final) {
  std::lock_guard lock(mutex_);
  NodeReport r = report(false);
  // For a gating component's pairing gate (pairing_gate.hpp); no sign through a discovery server.
  if (dds_config_.discovery != Discovery::Server) {
    reported_pairs_ = paired_pids_on_host();
    r.values[kPairedPidsKey] = format_pids(*reported_pairs_);
  }
  auto array = diagnostics_message(r, wall_clock_ns(), final);
  diagnostics_->write(&array);
}

void NodeImpl::report_changed_pairs() {
  if (!diagnostics_ || dds_config_.discovery == Discovery::Server) return;
  // Once the graph has been still for a moment: a pair completes on both sides at about the same
  // time, and a heartbeat sent before the peer's reader matched our writer on its side is not
  // delivered to it (a volatile reader gets only what is written after its match).
  constexpr std::chrono::milliseconds kStill{100};
  const auto now = std::chrono::steady_clock::now();
  if (const uint64_t generation = graph_.generation(); generation != pairs_generation_) {
    pairs_generation_ = generation;
    pairs_changed_at_ = now;
    executor_.add_timer_at(now + kStill, [] {});  // a turn of the spin loop then, which calls this again
    return;
  }
  if (!pairs_changed_at_ || now < *pairs_changed_at_ + kStill) return;  // a later change's turn comes
  pairs_changed_at_.reset();
  bool changed = false;
  {
    std::lock_guard lock(mutex_);
    // A new reader (a gating component's) may have had no heartbeat yet: one written before its
    // side matched did not reach it, even one written after our side matched.
    const int readers = diagnostics_->matched();
    changed = (reported_pairs_ && *reported_pairs_ != paired_pids_on_host()) || readers > readers_seen_;
    readers_seen_ = readers;
  }
  if (changed) publish_diagnostics(false);
}

/// A component that ends sends its last status (the heartbeat alone would lose what it counted in
/// its last second, e.g. the replay's corrupt frames of a short dataset), to every subscriber
/// that discovery shows on /diagnostics: first (bounded) until the writer matched them all, then
/// until the reliable ones acknowledged it, before the participant goes. At most
/// kFinalDiagnosticsWait, and a quarter of the stop grace (the forced exit comes later).
void NodeImpl::publish_final_diagnostics() {
  constexpr std::chrono::milliseconds kFinalWait{1000};
  const auto deadline = std::chrono::steady_clock::now() + std::min(kFinalWait, stop_grace_ / 4);
  if (diagnostics_) {
    const std::string topic = Node::dds_topic_name("/diagnostics");
    while (diagnostics_->matched() < graph_.readers_of(topic) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    publish_diagnostics(true);
  }
  // A reliable writer deleted before a descheduled reader took its last samples loses them, with no
  // gap for the reader to count: `conbe-replay --all`'s last /diagnostics message was once missing
  // from what a recorder under load got.
  std::vector<std::shared_ptr<WriterImpl>> writers;
  {
    std::lock_guard lock(mutex_);
    writers = writers_;
  }
  for (const auto& w : writers)
    if (!w->wait_for_acknowledgments(deadline - std::chrono::steady_clock::now()))
      log_.debug("the last samples of ", w->topic(), " were not acknowledged by every subscriber in time");
}

}  // namespace conbe::rt::detail
