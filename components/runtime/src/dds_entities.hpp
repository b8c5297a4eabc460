#pragma once
// The DDS entities of one process: its participant (built from DdsConfig, without XML), one
// publisher, one subscriber, the topics, and the mapping of the named QoS profiles to DDS QoS.
// Internal to the runtime.

#include "conbe/runtime/dds_config.hpp"
#include "conbe/runtime/qos.hpp"
#include "conbe/runtime/type_support.hpp"
#include "discovery_graph.hpp"
#include "security.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace conbe::rt::detail {

/// Depth of the pipeline topics' history (see qos.hpp); lockstep replay keeps fewer frames in flight.
inline constexpr int kPipelineDepth = 32;

/// The QoS of a writer and of a reader of the profile `qos`, as DdsEntities creates them (then
/// with the reader's depth raised for deep receive buffers, and a history allocated sample by sample
/// for a type that is not plain). The one definition, which the benchmarks' raw Fast DDS anchors use
/// too, so that an anchor differs from the runtime in the runtime only.
[[nodiscard]] eprosima::fastdds::dds::DataWriterQos writer_qos(Qos qos);
[[nodiscard]] eprosima::fastdds::dds::DataReaderQos reader_qos(Qos qos);

/// A duration as Fast DDS takes it (seconds and nanoseconds); a negative one as zero.
[[nodiscard]] inline eprosima::fastrtps::Duration_t dds_duration(std::chrono::nanoseconds d) {
  const int64_t ns = std::max<int64_t>(0, d.count());
  return {static_cast<int32_t>(ns / 1'000'000'000), static_cast<uint32_t>(ns % 1'000'000'000)};
}

/// Fast DDS's receive buffers, or deeper ones (NodeOptions::deep_receive_buffers; sizes in the .cpp).
enum class ReceiveBuffers { Default, Deep };

class DdsEntities {
 public:
  /// With `security`, the participant authenticates with its enclave and is access-controlled;
  /// a participant or entity the plugins refuse throws ConfigError naming the enclave.
  /// `self`: what the participant announces of itself (conbe.host, conbe.pid, conbe.restartable,
  /// conbe.started_ns), for the peers' DiscoveryGraph and PairingWatch.
  DdsEntities(const std::string& name, const DdsConfig& config, bool observer, ReceiveBuffers buffers,
              const ParticipantRecord& self,
              const std::optional<SecurityConfig>& security, eprosima::fastdds::dds::DomainParticipantListener* listener);
  ~DdsEntities();  // deletes every entity
  DdsEntities(const DdsEntities&) = delete;
  DdsEntities& operator=(const DdsEntities&) = delete;

  eprosima::fastdds::dds::DataWriter* create_writer(const std::string& dds_topic, Qos qos, const TypeInfo& type);
  eprosima::fastdds::dds::DataReader* create_reader(const std::string& dds_topic, Qos qos, const TypeInfo& type,
                                                    eprosima::fastdds::dds::DataReaderListener* listener);
  /// Deletes a reader of create_reader (its listener is called no more once this returns);
  /// false if Fast DDS refused.
  bool delete_reader(eprosima::fastdds::dds::DataReader* reader);
  /// How `type_name` is registered: as bytes (true), decoded (false) or not yet.
  [[nodiscard]] std::optional<bool> registered_raw(const std::string& type_name);
  [[nodiscard]] eprosima::fastrtps::rtps::GUID_t participant_guid() const { return participant_->guid(); }

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& dds_topic, const TypeInfo& type);
  [[noreturn]] void refused(const std::string& what, const std::string& dds_topic) const;

  std::mutex mutex_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, bool> raw_types_;  // type name -> registered as bytes
  std::optional<SecurityConfig> security_;
  int32_t min_reader_depth_ = 0;  // every reader's history at least this deep (deep_receive_buffers)
};

}  // namespace conbe::rt::detail
