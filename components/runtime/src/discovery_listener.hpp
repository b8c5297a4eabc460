#pragma once
// The participant's listener: Fast DDS's discovery callbacks (participants, their DDS Security
// handshakes, remote readers and writers), on Fast DDS's threads, turned into DiscoveryGraph
// records. Internal to the runtime.

#include "conbe/runtime/log.hpp"
#include "discovery_graph.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <string>

namespace conbe::rt::detail {

/// "/CN=motion/O=lab" (OpenSSL's one-line form, as PKI-DH sends it) as "CN=motion, O=lab".
[[nodiscard]] std::string subject_name(std::string oneline);

class DiscoveryListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// `log` says when a peer is dropped by its lease, and when a dropped one comes back.
  DiscoveryListener(DiscoveryGraph& graph, const Logger& log);
  /// DDS Security is on for this participant (set before the participant exists).
  void set_secured(bool secured) { secured_ = secured; }
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  // The handshake's outcome (Fast DDS calls it for each remote participant it authenticated or
  // refused; it is never called without security).
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  // This participant's own readers and writers matching remote ones (their listeners leave these
  // statuses to the participant's), for the pairing watch's endpoint pairs.
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override;
  void on_publication_matched(eprosima::fastdds::dds::DataWriter* writer,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override;

 private:
  DiscoveryGraph& graph_;
  const Logger& log_;
  bool secured_ = false;
};

}  // namespace conbe::rt::detail
