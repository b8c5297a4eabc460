#include "dds_entities.hpp"

#include "conbe/runtime/config.hpp"
#include "conbe/runtime/zombie_port_guard.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

namespace conbe::rt {

namespace detail {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// The well-known GUID prefix of discovery server id 0 (fast-discovery-server -i 0).
constexpr const char* kServerGuidPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";
// Initial peers: the unicast discovery ports of participant ids 0..kPeerParticipants-1 (RTPS port
// mapping PB + DG * domain + d1 + PG * id = 7400 + 250 d + 10 + 2 id).
constexpr int kPeerParticipants = 24;
// NodeOptions::deep_receive_buffers: a shared-memory port of 8192 messages (Fast DDS: 512) and
// reader histories of at least 2048 samples (the QoS's: 32). A recorder stopped 0.3 s in a lockstep
// run lost nothing with them (4 runs); 0.5 s, nothing in 3 runs of 4.
constexpr uint32_t kDeepPortQueueMessages = 8192;
constexpr int32_t kDeepReaderDepth = 2048;
// The participant lease: how long a peer may stay silent before it is dropped (participant_qos).
constexpr int32_t kLease_s = 4;
constexpr int32_t kSecuredLease_s = 20;
// Reliable writers. Fast DDS piggybacks a heartbeat on every sample once a keep-last history is full
// (every sample here, after the first few), and every reliable reader answers each heartbeat with an
// ACKNACK, a wake-up on both sides: on the sim robot that was 830 heartbeats and 680 ACKNACKs a
// second for 1340 samples (uprobes on libfastrtps, docs/performance.md). Without the piggyback, a
// writer with samples not yet acknowledged sends one heartbeat a period. The period bounds how soon a
// lost sample is repaired (over shared memory a sample is lost only when a reader's port overflows)
// and how long a component that stops waits for its last samples to be acknowledged.
constexpr std::chrono::milliseconds kHeartbeatPeriod{250};
// /diagnostics keeps the piggyback (one sample a second per component): a component's final status,
// sent as it stops, is acknowledged at once instead of a period later (NodeImpl::publish_final_diagnostics).
constexpr std::chrono::milliseconds kDiagnosticsHeartbeatPeriod{100};
// Fast DDS restarts each remote reliable reader's NACK-suppression timer at every send; at its
// default of 0 the timer fires and stops each time, so every sample woke the writer's event thread
// once per reader, in the middle of the publish (docs/performance.md, "NACK suppression"). While it
// runs, a NACK of a sample sent that recently is ignored, and its repair waits for the next
// heartbeat. 100 ms keeps the timer running across three samples of a 30 Hz topic, and a repair
// waits at most that long instead of a whole heartbeat period (250 ms, first tried): alternated runs
// of both cost the same to about a point of a core (docs/performance.md, "NACK suppression").
constexpr std::chrono::milliseconds kNackSuppression{100};

rtps::Locator_t udp_locator(const std::string& address, uint32_t port) {
  rtps::Locator_t loc;
  loc.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(loc, address);
  loc.port = port;
  return loc;
}

dds::DomainParticipantQos participant_qos(const std::string& name, const DdsConfig& config, bool observer,
                                          ReceiveBuffers buffers, const ParticipantRecord& self,
                                          const std::optional<SecurityConfig>& security) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  auto& announced = qos.properties().properties();
  announced.emplace_back("conbe.host", self.host, true);
  announced.emplace_back("conbe.pid", std::to_string(getpid()), true);
  // For the peers' PairingWatch (pairing_watch.hpp): which of two unpaired participants goes.
  announced.emplace_back("conbe.restartable", self.restartable ? "1" : "0", true);
  announced.emplace_back("conbe.observer", observer ? "1" : "0", true);
  announced.emplace_back("conbe.started_ns", std::to_string(self.started_ns), true);
  // For a component about to publish its first sample: wait for this recorder's readers (wait_until_paired).
  if (self.records) announced.emplace_back("conbe.records", self.records->announced(), true);
  if (security)
    for (const auto& [key, value] : security->participant_properties()) qos.properties().properties().emplace_back(key, value);

  auto& builtin = qos.wire_protocol().builtin;
  // A crashed peer is noticed after the lease: 4 s instead of Fast DDS's 20 s. With DDS Security it
  // stays at Fast DDS's: once a participant drops a peer that went silent that long (a process stopped, a busy
  // machine) while the peer kept it, Fast DDS 2.9.1 never authenticates the two again (the peer ignores
  // the new handshake; docs/security.md), so a false drop costs the pair for good, a slow one 20 s.
  builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(security ? kSecuredLease_s : kLease_s, 0);
  builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);

  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  for (const auto& iface : config.interfaces) udp->interfaceWhiteList.push_back(iface);
  // Localhost only: every UDP socket on the loopback interface (as ROS_LOCALHOST_ONLY does with
  // Fast DDS), so no datagram leaves the host and none from another host is received.
  if (config.localhost_only) udp->interfaceWhiteList = {"127.0.0.1"};
  qos.transport().user_transports.push_back(udp);
  if (config.shared_memory) {
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    if (buffers == ReceiveBuffers::Deep) shm->port_queue_capacity(kDeepPortQueueMessages);
    qos.transport().user_transports.push_back(shm);
  }

  switch (config.discovery) {
    case Discovery::Multicast: break;
    case Discovery::Peers: {
      const uint32_t base = 7400 + 250 * static_cast<uint32_t>(config.domain_id) + 10;
      for (const auto& peer : config.peers)
        for (int id = 0; id < kPeerParticipants; ++id)
          builtin.initialPeersList.push_back(udp_locator(peer, base + 2 * static_cast<uint32_t>(id)));
      break;
    }
    case Discovery::Server: {
      builtin.discovery_config.discoveryProtocol =
          observer ? rtps::DiscoveryProtocol_t::SUPER_CLIENT : rtps::DiscoveryProtocol_t::CLIENT;
      rtps::RemoteServerAttributes server;
      server.ReadguidPrefix(kServerGuidPrefix);
      server.metatrafficUnicastLocatorList.push_back(
          udp_locator(config.server_address, static_cast<uint32_t>(config.server_port)));
      builtin.discovery_config.m_DiscoveryServers.push_back(server);
      break;
    }
  }
  return qos;
}

template <class EntityQos> void apply_common(EntityQos& q, Qos qos) {
  switch (qos) {
    case Qos::Pipeline:
      q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = kPipelineDepth;
      break;
    case Qos::State:
      q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
    case Qos::StateAll:
      q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = kPipelineDepth;
      break;
    case Qos::Command:
      q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
    case Qos::Diagnostics:
      q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
      q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 10;
      break;
    case Qos::Sensor:
      q.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
      q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      q.history().depth = 1;
      break;
  }
}

}  // namespace

DdsEntities::DdsEntities(const std::string& name, const DdsConfig& config, bool observer, ReceiveBuffers buffers,
                         const ParticipantRecord& self,
                         const std::optional<SecurityConfig>& security, dds::DomainParticipantListener* listener)
    : security_(security), min_reader_depth_(buffers == ReceiveBuffers::Deep ? kDeepReaderDepth : 0) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  // Not on a dead process's shared-memory ports, which live peers may still write into unlinked
  // files (zombie_port_guard.hpp): held while the participant opens its ports.
  std::optional<ZombiePortGuard> guard;
  if (config.shared_memory) guard.emplace();
  participant_ = factory->create_participant(config.domain_id, participant_qos(name, config, observer, buffers, self, security),
                                             listener,
                                             // Every reader's and writer's matches (the pairing watch's endpoint
                                             // pairs): their own listeners take data_available only.
                                             dds::StatusMask::subscription_matched() << dds::StatusMask::publication_matched());
  // The security plugins say why on Fast DDS's log (an expired certificate, a signature that does
  // not verify); the message names the files they read.
  if (!participant_ && security)
    throw ConfigError("security: the participant of enclave '" + security->enclave + "' was refused (domain " +
                      std::to_string(config.domain_id) + "): the certificate, governance or permissions in " +
                      security->enclave_dir + " did not validate (see the security log above)");
  if (!participant_) throw std::runtime_error("cannot create the DDS participant (domain " +
                                              std::to_string(config.domain_id) + ")");
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create the DDS publisher/subscriber");
}

DdsEntities::~DdsEntities() {
  if (!participant_) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* DdsEntities::topic(const std::string& dds_topic, const TypeInfo& type) {
  if (auto it = topics_.find(dds_topic); it != topics_.end()) {
    if (it->second->get_type_name() != type.name)
      throw std::logic_error("topic " + dds_topic + " used with two types: " + it->second->get_type_name() + " and " +
                             type.name);
    return it->second;
  }
  // One participant registers a type name once: as bytes or decoded, not both.
  if (const auto known = raw_types_.find(type.name); known != raw_types_.end() && known->second != type.raw)
    throw std::logic_error("type " + type.name + " used both as bytes and decoded in one process");
  raw_types_[type.name] = type.raw;
  if (!participant_->find_type(type.name).get()) {
    dds::TypeSupport support;
    static_cast<std::shared_ptr<dds::TopicDataType>&>(support) = type.make_type();
    if (support.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("cannot register type " + type.name);
  }
  dds::Topic* t = participant_->create_topic(dds_topic, type.name, dds::TOPIC_QOS_DEFAULT);
  if (!t) throw std::runtime_error("cannot create topic " + dds_topic);
  topics_[dds_topic] = t;
  return t;
}

std::optional<bool> DdsEntities::registered_raw(const std::string& type_name) {
  std::lock_guard lock(mutex_);
  const auto it = raw_types_.find(type_name);
  return it == raw_types_.end() ? std::nullopt : std::optional<bool>(it->second);
}

namespace {

/// A history that is allocated sample by sample as samples come, and reused (DYNAMIC_REUSABLE), for
/// a type that is not plain (strings, sequences: nearly every message). Fast DDS's default reserves
/// each history's depth of payloads of the type's largest serialized size at once, and with the IDL's
/// default bounds that is megabytes for a DiagnosticArray: 58 MB of address space for a component's
/// diagnostics writer, 38 MB for its readers (heaptrack). A plain type keeps the preallocation, which
/// Fast DDS's data sharing needs.
template <class EntityQos> void size_history(EntityQos& q, dds::DomainParticipant& participant, const std::string& type_name) {
  const dds::TypeSupport support = participant.find_type(type_name);
  if (support.get() != nullptr && !support->is_plain())
    q.endpoint().history_memory_policy = rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

}  // namespace

dds::DataWriterQos writer_qos(Qos qos) {
  dds::DataWriterQos wq = dds::DATAWRITER_QOS_DEFAULT;
  apply_common(wq, qos);
  // Sensor writers offer reliability, which their best-effort readers do not ask for (they still get
  // best effort: no heartbeat, no repair). Fast DDS 2.9.1's best-effort writers do not drop a reader's
  // UDP locators when it has shared memory: every image went to a reader on the same host twice,
  // over shared memory and over UDP loopback in 64 KB fragments (59 eyes/image fragments a second into
  // conbe-record; docs/performance.md, "Heartbeats"). Its reliable writers do drop them.
  if (qos == Qos::Sensor) wq.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  // Heartbeats every 250 ms (Fast DDS: 3 s) and none piggybacked, but for /diagnostics (kHeartbeatPeriod).
  auto& reliable = wq.reliable_writer_qos();
  const bool diagnostics = qos == Qos::Diagnostics;
  reliable.times.heartbeatPeriod = dds_duration(diagnostics ? kDiagnosticsHeartbeatPeriod : kHeartbeatPeriod);
  reliable.times.nackSupressionDuration = dds_duration(kNackSuppression);
  reliable.disable_heartbeat_piggyback = !diagnostics;
  return wq;
}

dds::DataReaderQos reader_qos(Qos qos) {
  dds::DataReaderQos rq = dds::DATAREADER_QOS_DEFAULT;
  apply_common(rq, qos);
  return rq;
}

dds::DataWriter* DdsEntities::create_writer(const std::string& dds_topic, Qos qos, const TypeInfo& type) {
  std::lock_guard lock(mutex_);
  dds::DataWriterQos wq = writer_qos(qos);
  dds::Topic* t = topic(dds_topic, type);
  size_history(wq, *participant_, type.name);
  dds::DataWriter* w = publisher_->create_datawriter(t, wq);
  if (!w) refused("a writer", dds_topic);
  return w;
}

dds::DataReader* DdsEntities::create_reader(const std::string& dds_topic, Qos qos, const TypeInfo& type,
                                            dds::DataReaderListener* listener) {
  std::lock_guard lock(mutex_);
  dds::DataReaderQos rq = reader_qos(qos);
  rq.history().depth = std::max(rq.history().depth, min_reader_depth_);
  dds::Topic* t = topic(dds_topic, type);
  size_history(rq, *participant_, type.name);
  dds::DataReader* r = subscriber_->create_datareader(t, rq, listener, dds::StatusMask::data_available());
  if (!r) refused("a reader", dds_topic);
  return r;
}

bool DdsEntities::delete_reader(dds::DataReader* reader) {
  // Not under mutex_: a callback on a DDS thread inside this reader's listener may be creating an
  // entity (it holds the reader's mutex, which the deletion waits for).
  reader->set_listener(nullptr);
  return subscriber_->delete_datareader(reader) == ReturnCode_t::RETCODE_OK;
}

void DdsEntities::refused(const std::string& what, const std::string& dds_topic) const {
  // With access control on, a missing grant is the likely cause: say which permissions to read.
  if (security_)
    throw ConfigError("cannot create " + what + " on " + dds_topic + ": refused for enclave '" + security_->enclave +
                      "' (is it granted in " + security_->enclave_dir + "/permissions.xml? the policy is derived from the declared topics, see bringup/security/enclaves.yaml)");
  throw std::runtime_error("cannot create " + what + " on " + dds_topic);
}

}  // namespace detail
}  // namespace conbe::rt
