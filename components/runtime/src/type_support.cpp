// Type registry, bound checks and JSON forms of every topic type.
#include "conbe/runtime/type_support.hpp"

#include "conbe/runtime/time.hpp"

#include <BehaviorPubSubTypes.h>
#include <DiagnosticArrayPubSubTypes.h>
#include <DopaminePubSubTypes.h>
#include <EmotionPubSubTypes.h>
#include <FactorsPubSubTypes.h>
#include <FeaturesPubSubTypes.h>
#include <ImagePubSubTypes.h>
#include <JointStatePubSubTypes.h>
#include <JointTargetsPubSubTypes.h>
#include <MotionAppliedPubSubTypes.h>
#include <MotivationPubSubTypes.h>
#include <NodeParametersPubSubTypes.h>
#include <ParticipantEntitiesInfoPubSubTypes.h>
#include <ServoStatesPubSubTypes.h>
#include <SomMapPubSubTypes.h>
#include <TransitionMatrixPubSubTypes.h>

#include <nlohmann/json.hpp>

#include <cmath>

namespace conbe::rt {
namespace {

using nlohmann::json;

void check_size(size_t size, size_t bound, const char* field) {
  if (size > bound)
    throw std::invalid_argument(std::string(field) + ": " + std::to_string(size) + " elements exceed the IDL bound " +
                                std::to_string(bound));
}

// JSON cannot hold NaN or infinity: write them as strings so a monitor shows them instead of failing.
json number(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

template <class Container> json numbers(const Container& values) {
  json out = json::array();
  for (double v : values) out.push_back(number(v));
  return out;
}

json j(const builtin_interfaces::msg::Time& t) { return {{"sec", t.sec()}, {"nanosec", t.nanosec()}}; }
json j(const std_msgs::msg::Header& h) { return {{"stamp", j(h.stamp())}, {"frame_id", h.frame_id()}}; }
json j(const conbe_msgs::msg::FrameRef& f) {
  return {{"header", j(f.header())}, {"seq", f.seq()}, {"source_publish_time_ns", f.source_publish_time_ns()}};
}
json j(const conbe_msgs::msg::Blob& b) {
  return {{"x", b.x()},
          {"y", b.y()},
          {"width", b.width()},
          {"height", b.height()},
          {"area_px", b.area_px()},
          {"centroid_x", number(b.centroid_x())},
          {"centroid_y", number(b.centroid_y())},
          {"radius_px", number(b.radius_px())}};
}
json j(const conbe_msgs::msg::ColorClass& c) {
  json blobs = json::array();
  for (const auto& b : c.blobs()) blobs.push_back(j(b));
  return {{"pixel_count", c.pixel_count()},
          {"ratio", number(c.ratio())},
          {"blobs", blobs},
          {"present", c.present()},
          {"feeling_distance_cm", number(c.feeling_distance_cm())},
          {"moved", c.moved()}};
}
json j(const conbe_msgs::msg::MapCell& c) { return {{"row", c.row()}, {"col", c.col()}}; }

template <class T, class PubSub> TypeInfo make_info(const char* name) {
  TypeInfo info;
  info.name = name;
  info.make_type = [] { return std::shared_ptr<eprosima::fastdds::dds::TopicDataType>(std::make_shared<PubSub>()); };
  info.make_sample = [] { return std::shared_ptr<void>(std::make_shared<T>()); };
  info.to_json = [](const void* sample) { return to_json(*static_cast<const T*>(sample)); };
  return info;
}

}  // namespace

#define CONBE_DEFINE_TYPE(NS, T, DDS_NAME)                                      \
  template <> const TypeInfo& type_info<NS::T>() {                             \
    static const TypeInfo info = make_info<NS::T, NS::T##PubSubType>(DDS_NAME); \
    return info;                                                               \
  }

CONBE_DEFINE_TYPE(conbe_msgs::msg, Features, "conbe_msgs::msg::dds_::Features_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, Dopamine, "conbe_msgs::msg::dds_::Dopamine_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, Motivation, "conbe_msgs::msg::dds_::Motivation_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, Factors, "conbe_msgs::msg::dds_::Factors_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, EmotionState, "conbe_msgs::msg::dds_::EmotionState_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, BehaviorState, "conbe_msgs::msg::dds_::BehaviorState_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, MotionApplied, "conbe_msgs::msg::dds_::MotionApplied_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, TransitionMatrix, "conbe_msgs::msg::dds_::TransitionMatrix_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, JointTargets, "conbe_msgs::msg::dds_::JointTargets_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, ServoStates, "conbe_msgs::msg::dds_::ServoStates_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, SomMap, "conbe_msgs::msg::dds_::SomMap_")
CONBE_DEFINE_TYPE(conbe_msgs::msg, NodeParameters, "conbe_msgs::msg::dds_::NodeParameters_")
CONBE_DEFINE_TYPE(rmw_dds_common::msg, ParticipantEntitiesInfo, "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_")
CONBE_DEFINE_TYPE(sensor_msgs::msg, JointState, "sensor_msgs::msg::dds_::JointState_")
CONBE_DEFINE_TYPE(sensor_msgs::msg, Image, "sensor_msgs::msg::dds_::Image_")
CONBE_DEFINE_TYPE(diagnostic_msgs::msg, DiagnosticArray, "diagnostic_msgs::msg::dds_::DiagnosticArray_")
#undef CONBE_DEFINE_TYPE

const std::vector<const TypeInfo*>& all_types() {
  static const std::vector<const TypeInfo*> types = {
      &type_info<conbe_msgs::msg::Features>(),        &type_info<conbe_msgs::msg::Dopamine>(),
      &type_info<conbe_msgs::msg::Motivation>(),      &type_info<conbe_msgs::msg::Factors>(),
      &type_info<conbe_msgs::msg::EmotionState>(),    &type_info<conbe_msgs::msg::BehaviorState>(),
      &type_info<conbe_msgs::msg::TransitionMatrix>(), &type_info<conbe_msgs::msg::JointTargets>(),
      &type_info<conbe_msgs::msg::ServoStates>(),     &type_info<sensor_msgs::msg::JointState>(),
      &type_info<sensor_msgs::msg::Image>(),          &type_info<diagnostic_msgs::msg::DiagnosticArray>(),
      &type_info<conbe_msgs::msg::SomMap>(),          &type_info<conbe_msgs::msg::NodeParameters>(),
      &type_info<rmw_dds_common::msg::ParticipantEntitiesInfo>(), &type_info<conbe_msgs::msg::MotionApplied>(),
  };
  return types;
}

const TypeInfo* find_type(const std::string& dds_type_name) {
  for (const auto* t : all_types())
    if (t->name == dds_type_name) return t;
  return nullptr;
}

// ---- bound checks ---------------------------------------------------------------------------------

void validate(const conbe_msgs::msg::Features& m) {
  check_size(m.red().blobs().size(), 8, "Features.red.blobs");
  check_size(m.flesh().blobs().size(), 8, "Features.flesh.blobs");
  check_size(m.green().blobs().size(), 8, "Features.green.blobs");
  check_size(m.blue().blobs().size(), 8, "Features.blue.blobs");
}
void validate(const conbe_msgs::msg::Dopamine&) {}
void validate(const conbe_msgs::msg::Motivation&) {}
void validate(const conbe_msgs::msg::Factors&) {}
void validate(const conbe_msgs::msg::EmotionState& m) {
  if (m.expressed() >= m.probabilities().size()) throw std::invalid_argument("EmotionState.expressed out of range");
}
void validate(const conbe_msgs::msg::BehaviorState& m) {
  if (m.selected() >= m.probabilities().size()) throw std::invalid_argument("BehaviorState.selected out of range");
}
void validate(const conbe_msgs::msg::TransitionMatrix& m) {
  check_size(m.column_major().size(), 64, "TransitionMatrix.column_major");
  if (m.column_major().size() != static_cast<size_t>(m.rows()) * m.cols())
    throw std::invalid_argument("TransitionMatrix: column_major size is not rows * cols");
}
void validate(const conbe_msgs::msg::JointTargets& m) {
  check_size(m.name().size(), 16, "JointTargets.name");
  const size_t n = m.name().size();
  if (m.position_rad().size() != n || m.velocity_rad_s().size() != n || m.torque_limit_ratio().size() != n)
    throw std::invalid_argument("JointTargets: name, position_rad, velocity_rad_s and torque_limit_ratio differ in size");
}
void validate(const conbe_msgs::msg::ServoStates& m) { check_size(m.servos().size(), 32, "ServoStates.servos"); }
void validate(const sensor_msgs::msg::JointState& m) {
  const size_t n = m.name().size();
  if (m.position().size() != n || (!m.velocity().empty() && m.velocity().size() != n) ||
      (!m.effort().empty() && m.effort().size() != n))
    throw std::invalid_argument("JointState: name, position, velocity and effort differ in size");
}
void validate(const sensor_msgs::msg::Image& m) {
  if (m.data().size() != static_cast<size_t>(m.step()) * m.height())
    throw std::invalid_argument("Image: data size is not step * height");
}
void validate(const diagnostic_msgs::msg::DiagnosticArray&) {}
void validate(const conbe_msgs::msg::MotionApplied&) {}  // nothing unbounded
void validate(const conbe_msgs::msg::SomMap& m) {
  check_size(m.class_names().size(), 16, "SomMap.class_names");
  check_size(m.labels().size(), 4096, "SomMap.labels");
  check_size(m.class_nodes().size(), 16, "SomMap.class_nodes");
  for (const auto& n : m.class_names()) static_cast<void>(bounded<32>(n.to_string()));
  if (m.labels().size() != static_cast<size_t>(m.rows()) * m.cols())
    throw std::invalid_argument("SomMap: labels size is not rows * cols");
  for (auto l : m.labels())
    if (l >= m.class_names().size()) throw std::invalid_argument("SomMap: a label is not a class index");
  for (auto n : m.class_nodes())
    if (n >= m.labels().size()) throw std::invalid_argument("SomMap: a class node is not a node of the map");
}
void validate(const conbe_msgs::msg::NodeParameters&) {}
void validate(const rmw_dds_common::msg::ParticipantEntitiesInfo& m) {
  for (const auto& n : m.node_entities_info_seq()) {
    static_cast<void>(bounded<256>(n.node_namespace().to_string()));
    static_cast<void>(bounded<256>(n.node_name().to_string()));
  }
}

// ---- JSON -----------------------------------------------------------------------------------------

std::string to_json(const conbe_msgs::msg::Features& m) {
  return json{{"frame", j(m.frame())},  {"camera", m.camera().to_string()}, {"width", m.width()},
              {"height", m.height()},   {"red", j(m.red())},                 {"flesh", j(m.flesh())},
              {"green", j(m.green())},  {"blue", j(m.blue())}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::Dopamine& m) {
  return json{{"frame", j(m.frame())},         {"positive", number(m.positive())}, {"negative", number(m.negative())},
              {"total", number(m.total())},    {"omega_n", number(m.omega_n())},   {"zeta", number(m.zeta())},
              {"t_c_s", number(m.t_c_s())},    {"condition", m.condition()},       {"phase", m.phase()}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::Motivation& m) {
  return json{{"frame", j(m.frame())},
              {"value", number(m.value())},
              {"slope", number(m.slope())},
              {"value_positive", m.value_positive()},
              {"slope_positive", m.slope_positive()}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::Factors& m) {
  return json{{"frame", j(m.frame())},
              {"affective", numbers(m.affective())},
              {"behavioral", numbers(m.behavioral())},
              {"behavior_bmu", j(m.behavior_bmu())},
              {"emotion_bmu", j(m.emotion_bmu())},
              {"som_input", numbers(m.som_input())}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::EmotionState& m) {
  return json{{"frame", j(m.frame())},
              {"probabilities", numbers(m.probabilities())},
              {"expressed", m.expressed()},
              {"step", m.step()}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::BehaviorState& m) {
  return json{{"frame", j(m.frame())},
              {"probabilities", numbers(m.probabilities())},
              {"selected", m.selected()},
              {"emotion", m.emotion()},
              {"step", m.step()}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::MotionApplied& m) {
  return json{{"frame", j(m.frame())}, {"arm_changed", m.arm_changed()}, {"head_changed", m.head_changed()}, {"step", m.step()}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::TransitionMatrix& m) {
  return json{{"frame", j(m.frame())}, {"rows", m.rows()}, {"cols", m.cols()}, {"column_major", numbers(m.column_major())}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::JointTargets& m) {
  json names = json::array();
  for (const auto& n : m.name()) names.push_back(n.to_string());
  return json{{"frame", j(m.frame())},
              {"name", names},
              {"position_rad", numbers(m.position_rad())},
              {"velocity_rad_s", numbers(m.velocity_rad_s())},
              {"torque_limit_ratio", numbers(m.torque_limit_ratio())}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::ServoStates& m) {
  json servos = json::array();
  for (const auto& s : m.servos())
    servos.push_back({{"joint", s.joint().to_string()},
                      {"id", s.id()},
                      {"model_number", s.model_number()},
                      {"temperature_c", number(s.temperature_c())},
                      {"voltage_v", number(s.voltage_v())},
                      {"load_ratio", number(s.load_ratio())},
                      {"error_bits", s.error_bits()},
                      {"torque_enabled", s.torque_enabled()},
                      {"responding", s.responding()},
                      {"timeouts", s.timeouts()},
                      {"checksum_errors", s.checksum_errors()},
                      {"retries", s.retries()}});
  return json{{"header", j(m.header())}, {"servos", servos}, {"cycles", m.cycles()}, {"last_cycle_s", number(m.last_cycle_s())}}
      .dump();
}
std::string to_json(const sensor_msgs::msg::JointState& m) {
  return json{{"header", j(m.header())},
              {"name", m.name()},
              {"position", numbers(m.position())},
              {"velocity", numbers(m.velocity())},
              {"effort", numbers(m.effort())}}
      .dump();
}
std::string to_json(const sensor_msgs::msg::Image& m) {
  // The pixels are left out: a monitor shows the shape, not a megabyte of numbers.
  return json{{"header", j(m.header())},     {"height", m.height()},     {"width", m.width()},
              {"encoding", m.encoding()},    {"is_bigendian", m.is_bigendian()}, {"step", m.step()},
              {"data_bytes", m.data().size()}}
      .dump();
}
std::string to_json(const diagnostic_msgs::msg::DiagnosticArray& m) {
  json status = json::array();
  for (const auto& s : m.status()) {
    json values = json::object();
    for (const auto& kv : s.values()) values[kv.key()] = kv.value();
    status.push_back({{"level", s.level()},
                      {"name", s.name()},
                      {"message", s.message()},
                      {"hardware_id", s.hardware_id()},
                      {"values", values}});
  }
  return json{{"header", j(m.header())}, {"status", status}}.dump();
}

std::string to_json(const conbe_msgs::msg::SomMap& m) {
  json names = json::array();
  for (const auto& n : m.class_names()) names.push_back(n.to_string());
  json labels = json::array();
  for (auto l : m.labels()) labels.push_back(l);
  return json{{"name", m.name().to_string()},
              {"rows", m.rows()},
              {"cols", m.cols()},
              {"topology", m.topology().to_string()},
              {"class_names", names},
              {"labels", labels},
              {"class_nodes", m.class_nodes()},
              {"quantization_error", number(m.quantization_error())}}
      .dump();
}
std::string to_json(const conbe_msgs::msg::NodeParameters& m) {
  json parameters = json::array();
  for (const auto& p : m.parameters())
    parameters.push_back({{"name", p.name()}, {"type", p.type()}, {"value_json", p.value_json()}, {"unit", p.unit()},
                          {"description", p.description()}});
  return json{{"node", m.node()}, {"parameters", parameters}}.dump();
}
namespace {
json j(const rmw_dds_common::msg::Gid& g) {
  json bytes = json::array();
  for (char c : g.data()) bytes.push_back(static_cast<uint8_t>(c));
  return {{"data", bytes}};
}
json gids(const std::vector<rmw_dds_common::msg::Gid>& list) {
  json out = json::array();
  for (const auto& g : list) out.push_back(j(g));
  return out;
}
}  // namespace
std::string to_json(const rmw_dds_common::msg::ParticipantEntitiesInfo& m) {
  json nodes = json::array();
  for (const auto& n : m.node_entities_info_seq())
    nodes.push_back({{"node_namespace", n.node_namespace().to_string()},
                     {"node_name", n.node_name().to_string()},
                     {"reader_gid_seq", gids(n.reader_gid_seq())},
                     {"writer_gid_seq", gids(n.writer_gid_seq())}});
  return json{{"gid", j(m.gid())}, {"node_entities_info_seq", nodes}}.dump();
}

}  // namespace conbe::rt
