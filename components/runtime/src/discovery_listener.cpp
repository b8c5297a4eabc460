#include "discovery_listener.hpp"

#include "dds_handoff.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include <cstdlib>

namespace conbe::rt::detail {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string subject_name(std::string oneline) {
  if (!oneline.empty() && oneline[0] == '/') oneline.erase(0, 1);
  for (size_t at = oneline.find('/'); at != std::string::npos; at = oneline.find('/', at + 2)) oneline.replace(at, 1, ", ");
  return oneline;
}

DiscoveryListener::DiscoveryListener(DiscoveryGraph& graph, const Logger& log) : graph_(graph), log_(log) {
  handed_to_dds(this);
}

namespace {
std::string who(const ParticipantRecord& p) {
  return (p.name.empty() ? "a participant" : p.name) + " (pid " + std::to_string(p.pid) + " on " +
         (p.host.empty() ? "?" : p.host) + ")";
}
}  // namespace

void DiscoveryListener::on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  called_by_dds(this);
  using Status = rtps::ParticipantDiscoveryInfo;
  if (info.status == Status::REMOVED_PARTICIPANT || info.status == Status::DROPPED_PARTICIPANT) {
    // Removed: it said goodbye. Dropped: it said nothing for its whole lease (crashed, stopped,
    // starved, or cut off), which a user should hear of.
    const bool dropped = info.status == Status::DROPPED_PARTICIPANT;
    const auto gone = graph_.participant_removed(info.info.m_guid, dropped);
    if (dropped && gone)
      log_.warn("lost ", who(*gone), ": nothing heard from it for its lease of ", info.info.m_leaseDuration.seconds, " s");
    return;
  }
  ParticipantRecord rec;
  rec.name = info.info.m_participantName.to_string();
  for (auto prop : info.info.m_properties) {
    if (prop.first() == "conbe.host") rec.host = prop.second();
    if (prop.first() == "conbe.pid") {
      rec.pid = std::atol(prop.second().c_str());
      rec.conbe = true;
    }
    if (prop.first() == "conbe.restartable") rec.restartable = prop.second() == "1";
    if (prop.first() == "conbe.observer") rec.observer = prop.second() == "1";
    if (prop.first() == "conbe.started_ns") rec.started_ns = std::atoll(prop.second().c_str());
    if (prop.first() == "conbe.records") rec.records = TopicFilter::from_announced(prop.second());
  }
  // PKI-DH's identity token (DDS Security 1.1, 9.3.2.1): the subject of the certificate it will
  // authenticate with. Only a claim until onParticipantAuthentication says AUTHORIZED.
  for (const auto& prop : info.info.identity_token_.properties())
    if (prop.name() == "dds.cert.sn") rec.identity = subject_name(prop.value());
  if (graph_.participant_discovered(info.info.m_guid, rec) && secured_)
    log_.warn(who(rec), " is back after its lease ran out. If it kept this participant meanwhile, the two "
              "will not authenticate again until one of them restarts (Fast DDS 2.9.1 ignores the new handshake)");
}

void DiscoveryListener::onParticipantAuthentication(dds::DomainParticipant*, rtps::ParticipantAuthenticationInfo&& info) {
  called_by_dds(this);
  graph_.participant_authenticated(info.guid, info.status == rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT);
}

namespace {
/// A remote reader's or writer's proxy data (ReaderProxyData, WriterProxyData) into the graph.
template <class ProxyData>
void record(DiscoveryGraph& graph, bool removed, bool is_publisher, const ProxyData& data) {
  const auto& q = data.m_qos;
  graph.endpoint_discovered(removed, is_publisher, data.guid(), data.topicName().to_string(), data.typeName().to_string(),
                            q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS,
                            q.m_durability.kind == dds::TRANSIENT_LOCAL_DURABILITY_QOS);
}
}  // namespace

void DiscoveryListener::on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  called_by_dds(this);
  record(graph_, info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER, false, info.info);
}

void DiscoveryListener::on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  called_by_dds(this);
  record(graph_, info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER, true, info.info);
}

void DiscoveryListener::on_subscription_matched(dds::DataReader* reader, const dds::SubscriptionMatchedStatus& info) {
  called_by_dds(this);
  rtps::GUID_t remote;
  rtps::iHandle2GUID(remote, info.last_publication_handle);
  graph_.endpoint_matched(reader->guid(), remote, info.current_count_change > 0);
}

void DiscoveryListener::on_publication_matched(dds::DataWriter* writer, const dds::PublicationMatchedStatus& info) {
  called_by_dds(this);
  rtps::GUID_t remote;
  rtps::iHandle2GUID(remote, info.last_subscription_handle);
  graph_.endpoint_matched(writer->guid(), remote, info.current_count_change > 0);
}

}  // namespace conbe::rt::detail
