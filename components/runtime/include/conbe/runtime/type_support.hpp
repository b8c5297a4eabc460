#pragma once
// The topic types the runtime knows: their DDS type name, how to make their TopicDataType and a
// sample, their JSON form (for conbe-monitor) and their bound checks.
//
// fastddsgen does not enforce IDL bounds (a sequence<double,16> with 20 elements is sent, and a
// Cyclone DDS reader then drops it; a string<16> silently truncates), so every Publisher calls
// validate(msg) first: a violation throws std::invalid_argument naming the field.

#include <Behavior.h>
#include <DiagnosticArray.h>
#include <Dopamine.h>
#include <Emotion.h>
#include <Factors.h>
#include <Features.h>
#include <Image.h>
#include <JointState.h>
#include <JointTargets.h>
#include <MotionApplied.h>
#include <Motivation.h>
#include <NodeParameters.h>
#include <ParticipantEntitiesInfo.h>
#include <ServoStates.h>
#include <SomMap.h>
#include <TransitionMatrix.h>

#include <fastrtps/utils/fixed_size_string.hpp>

#include <functional>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace conbe::rt {

struct TypeInfo {
  std::string name;  // DDS type name, e.g. "conbe_msgs::msg::dds_::Features_"
  std::function<std::shared_ptr<eprosima::fastdds::dds::TopicDataType>()> make_type;
  std::function<std::shared_ptr<void>()> make_sample;
  std::function<std::string(const void*)> to_json;
  bool raw = false;  // the sample is a RawMessage (raw_message.hpp), not the decoded type
};

template <class T> const TypeInfo& type_info();

#define CONBE_DECLARE_TYPE(T) \
  template <> const TypeInfo& type_info<T>(); \
  void validate(const T& msg); \
  [[nodiscard]] std::string to_json(const T& msg);

CONBE_DECLARE_TYPE(conbe_msgs::msg::Features)
CONBE_DECLARE_TYPE(conbe_msgs::msg::Dopamine)
CONBE_DECLARE_TYPE(conbe_msgs::msg::Motivation)
CONBE_DECLARE_TYPE(conbe_msgs::msg::Factors)
CONBE_DECLARE_TYPE(conbe_msgs::msg::EmotionState)
CONBE_DECLARE_TYPE(conbe_msgs::msg::BehaviorState)
CONBE_DECLARE_TYPE(conbe_msgs::msg::MotionApplied)
CONBE_DECLARE_TYPE(conbe_msgs::msg::TransitionMatrix)
CONBE_DECLARE_TYPE(conbe_msgs::msg::JointTargets)
CONBE_DECLARE_TYPE(conbe_msgs::msg::ServoStates)
CONBE_DECLARE_TYPE(conbe_msgs::msg::SomMap)
CONBE_DECLARE_TYPE(conbe_msgs::msg::NodeParameters)
CONBE_DECLARE_TYPE(rmw_dds_common::msg::ParticipantEntitiesInfo)
CONBE_DECLARE_TYPE(sensor_msgs::msg::JointState)
CONBE_DECLARE_TYPE(sensor_msgs::msg::Image)
CONBE_DECLARE_TYPE(diagnostic_msgs::msg::DiagnosticArray)
#undef CONBE_DECLARE_TYPE

/// Every registered type, for tools that pick a type by its DDS name.
[[nodiscard]] const std::vector<const TypeInfo*>& all_types();
[[nodiscard]] const TypeInfo* find_type(const std::string& dds_type_name);

}  // namespace conbe::rt

namespace conbe::rt {

/// Assigns to a bounded IDL string (string<N>), refusing text that would be silently truncated.
template <size_t N> eprosima::fastrtps::fixed_string<N> bounded(const std::string& text) {
  if (text.size() > N) throw std::invalid_argument("'" + text + "' is longer than the IDL bound " + std::to_string(N));
  return eprosima::fastrtps::fixed_string<N>(text);
}

}  // namespace conbe::rt
