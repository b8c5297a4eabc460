#include "conbe/runtime/interface.hpp"

#include <nlohmann/json.hpp>

#include <fnmatch.h>

#include <algorithm>
#include <array>
#include <iomanip>
#include <regex>
#include <sstream>
#include <utility>

namespace conbe::rt {

namespace {

constexpr std::array<std::pair<Qos, const char*>, 6> kQosNames{{{Qos::Pipeline, "pipeline"},
                                                                {Qos::State, "state"},
                                                                {Qos::StateAll, "state_all"},
                                                                {Qos::Command, "command"},
                                                                {Qos::Diagnostics, "diagnostics"},
                                                                {Qos::Sensor, "sensor"}}};

const char* direction_name(Direction d) { return d == Direction::Publish ? "publish" : "subscribe"; }

const std::regex& placeholder_syntax() {
  static const std::regex syntax(R"(\{([A-Za-z0-9_]+)\})");
  return syntax;
}

enum class Expansion {
  Values,  // the values the component runs with
  Grant,   // what the security policy grants: any value the shipped component may take
};

/// The values of placeholder `name` of `topic`. For a grant: a choice parameter's choices, a text
/// or list parameter's default, and what a computed placeholder says it grants.
std::vector<std::string> placeholder_values(const std::string& topic, const std::string& name, const Interface& declared,
                                            const Parameters& params, Expansion expansion) {
  if (const auto* computed = declared.computed(name))
    return expansion == Expansion::Values ? computed->values(params) : computed->granted;
  const auto& specs = params.specs();
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
  if (spec == specs.end() || (spec->type != ParamType::String && spec->type != ParamType::StringList))
    throw InterfaceError("topic '" + topic + "': {" + name + "} is neither a placeholder of the interface nor a text parameter");
  if (expansion == Expansion::Values)
    return spec->type == ParamType::String ? std::vector<std::string>{params.get_string(name)} : params.get_strings(name);
  if (!spec->choices.empty()) return spec->choices;
  if (!spec->default_value) return {"*"};
  if (const auto* text = std::get_if<std::string>(&*spec->default_value)) return {*text};
  return std::get<std::vector<std::string>>(*spec->default_value);
}

/// `topic` with every placeholder replaced by each of its values (the cartesian product); a
/// parameter without values becomes '*', a computed placeholder without values no topic.
std::vector<std::string> expand(const std::string& topic, const Interface& declared, const Parameters& params, Expansion expansion) {
  std::smatch m;
  if (!std::regex_search(topic, m, placeholder_syntax())) return {topic};
  std::vector<std::string> values = placeholder_values(topic, m[1].str(), declared, params, expansion);
  if (values.empty() && !declared.computed(m[1].str())) values = {"*"};
  std::vector<std::string> out;
  const std::string before = m.prefix().str();
  const auto rest = expand(m.suffix().str(), declared, params, expansion);
  for (const auto& v : values)
    for (const auto& r : rest) out.push_back(before + v + r);
  return out;
}

DeclaredTopic runtime_topic(Direction d, std::string dds_topic, const std::string& type_name, Qos qos, std::string why) {
  DeclaredTopic t;
  t.direction = d;
  t.dds_topic = std::move(dds_topic);
  t.type_name = type_name;
  t.qos = qos;
  t.runtime = true;
  t.description = std::move(why);
  return t;
}

std::string describe_topic(const DeclaredTopic& t) {
  return t.dds_topic + " (" + (t.type_name == kAnyType ? std::string("any type") : t.type_name) + ", " +
         (t.qos ? to_string(*t.qos) : "any QoS") + ")";
}

/// "conbe_msgs::msg::dds_::Features_" -> "conbe_msgs/Features", as ROS 2 names the type.
std::string short_type(const std::string& dds_type) {
  static const std::regex ros(R"(^(\w+)::msg::dds_::(\w+)_$)");
  std::smatch m;
  if (std::regex_match(dds_type, m, ros)) return m[1].str() + "/" + m[2].str();
  return dds_type == kAnyType ? "(any type)" : dds_type;
}

}  // namespace

const char* to_string(Qos qos) {
  for (const auto& [q, name] : kQosNames)
    if (q == qos) return name;
  return "?";
}

std::optional<Qos> qos_from_string(const std::string& name) {
  for (const auto& [q, n] : kQosNames)
    if (name == n) return q;
  return std::nullopt;
}

TopicDeclaration publishes_any(std::string topic, std::string description) {
  return {Direction::Publish, std::move(topic), kAnyType, std::nullopt, std::move(description)};
}

TopicDeclaration subscribes_any(std::string topic, std::string description) {
  return {Direction::Subscribe, std::move(topic), kAnyType, std::nullopt, std::move(description)};
}

Interface& Interface::add(TopicDeclaration declaration) {
  declarations_.push_back(std::move(declaration));
  return *this;
}

Interface& Interface::placeholder(const std::string& name, PlaceholderValues values, std::vector<std::string> granted) {
  placeholders_[name] = {std::move(values), std::move(granted)};
  return *this;
}

const Interface::Computed* Interface::computed(const std::string& name) const {
  const auto it = placeholders_.find(name);
  return it == placeholders_.end() ? nullptr : &it->second;
}

bool DeclaredTopic::is_pattern() const { return dds_topic.find_first_of("*?[") != std::string::npos; }

std::string dds_topic_name(const std::string& topic) {
  if (!topic.empty() && topic[0] == '/') return "rt" + topic;
  return "rt/conbe/" + topic;
}

std::string ros_topic_name(const std::string& dds_topic) {
  if (dds_topic.rfind("rt/conbe/", 0) == 0) return dds_topic.substr(9);
  if (dds_topic.rfind("rt/", 0) == 0) return dds_topic.substr(2);
  return dds_topic;
}

ComponentInterface resolve_interface(const std::string& component, const Interface& declared, const Parameters& params,
                                     RuntimeTopics runtime) {
  ComponentInterface out;
  out.component = component;
  for (const auto& d : declared.declarations()) {
    auto& grants = d.direction == Direction::Publish ? out.publish_grants : out.subscribe_grants;
    // "*" alone is every DDS topic (ros_discovery_info too); any other name is a ROS name.
    const auto dds_name = [&](const std::string& topic) { return d.topic == "*" ? d.topic : dds_topic_name(topic); };
    for (const auto& g : expand(d.topic, declared, params, Expansion::Grant))
      if (std::find(grants.begin(), grants.end(), dds_name(g)) == grants.end()) grants.push_back(dds_name(g));
    for (const auto& topic : expand(d.topic, declared, params, Expansion::Values)) {
      DeclaredTopic t;
      t.direction = d.direction;
      t.dds_topic = dds_name(topic);
      t.type_name = d.type_name;
      t.qos = d.qos;
      t.description = d.description;
      out.topics.push_back(std::move(t));
    }
  }
  // What node.cpp itself makes for every component.
  if (runtime.heartbeat)
    out.topics.push_back(runtime_topic(Direction::Publish, "rt/diagnostics", "diagnostic_msgs::msg::dds_::DiagnosticArray_",
                                       Qos::Diagnostics, "the 1 Hz heartbeat"));
  out.topics.push_back(runtime_topic(Direction::Publish, "rt/conbe/parameters", "conbe_msgs::msg::dds_::NodeParameters_",
                                     Qos::State, "the declared parameters and their values (latched)"));
  out.topics.push_back(runtime_topic(Direction::Publish, "ros_discovery_info",
                                     "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_", Qos::State,
                                     "the ROS graph: this node's readers and writers"));
  if (runtime.pairing_gate)
    out.topics.push_back(runtime_topic(Direction::Subscribe, "rt/diagnostics", "diagnostic_msgs::msg::dds_::DiagnosticArray_",
                                       Qos::Diagnostics, "every component's heartbeat: whom it has paired with (the pairing gate)"));
  if (runtime.observer)
    out.topics.push_back(runtime_topic(Direction::Subscribe, "ros_discovery_info",
                                       "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_", Qos::State,
                                       "every node's readers and writers"));
  return out;
}

bool declares(const ComponentInterface& declared, Direction direction, const std::string& dds_topic,
              const std::string& type_name, std::optional<Qos> qos) {
  for (const auto& t : declared.topics) {
    if (t.runtime || t.direction != direction) continue;
    if (::fnmatch(t.dds_topic.c_str(), dds_topic.c_str(), 0) != 0) continue;  // '*' also matches '/'
    if (t.type_name != kAnyType && t.type_name != type_name) continue;
    if (t.qos && qos && *t.qos != *qos) continue;
    return true;
  }
  return false;
}

void check_declared(const ComponentInterface& declared, Direction direction, const std::string& dds_topic,
                    const std::string& type_name, std::optional<Qos> qos) {
  if (declares(declared, direction, dds_topic, type_name, qos)) return;
  DeclaredTopic asked;
  asked.dds_topic = dds_topic;
  asked.type_name = type_name;
  asked.qos = qos;
  std::string list;
  for (const auto& t : declared.topics)
    if (!t.runtime && t.direction == direction) list += (list.empty() ? "" : ", ") + describe_topic(t);
  throw InterfaceError("component '" + declared.component + "' " + (direction == Direction::Publish ? "publishes " : "subscribes to ") +
                       describe_topic(asked) + ", which its declared interface does not have (it declares " +
                       (direction == Direction::Publish ? "publishing " : "subscribing to ") + (list.empty() ? "nothing" : list) +
                       "): declare it beside the component's main");
}

namespace {

nlohmann::json json_of(const ComponentInterface& iface) {
  nlohmann::json topics = nlohmann::json::array();
  for (const auto& t : iface.topics) {
    topics.push_back({{"direction", direction_name(t.direction)},
                      {"topic", t.dds_topic},
                      {"type", t.type_name},
                      {"qos", t.qos ? to_string(*t.qos) : "any"},
                      {"runtime", t.runtime},
                      {"description", t.description}});
  }
  return {{"component", iface.component},
          {"topics", topics},
          {"grants", {{"publish", iface.publish_grants}, {"subscribe", iface.subscribe_grants}}}};
}

ComponentInterface read_interface(const ConfigNode& node) {
  node.expect_only({"component", "topics", "grants"});
  ComponentInterface iface;
  iface.component = node.get<std::string>("component");
  if (node.has("grants")) {
    const auto grants = node.child("grants");
    grants.expect_only({"publish", "subscribe"});
    for (const auto& [key, into] : {std::pair{"publish", &iface.publish_grants}, std::pair{"subscribe", &iface.subscribe_grants}})
      if (grants.has(key))
        for (const auto& g : grants.child(key).elements()) into->push_back(g.as<std::string>());
  }
  for (const auto& t : node.child("topics").elements()) {
    t.expect_only({"direction", "topic", "type", "qos", "runtime", "description"});
    DeclaredTopic d;
    const auto direction = t.get<std::string>("direction");
    if (direction != "publish" && direction != "subscribe") t.fail("direction", "expected publish or subscribe");
    d.direction = direction == "publish" ? Direction::Publish : Direction::Subscribe;
    d.dds_topic = t.get<std::string>("topic");
    d.type_name = t.get<std::string>("type");
    const auto qos = t.get<std::string>("qos");
    d.qos = qos_from_string(qos);
    if (!d.qos && qos != "any") t.fail("qos", "expected a QoS profile (pipeline, state, ...) or any, got '" + qos + "'");
    d.runtime = t.get_or<bool>("runtime", false);
    d.description = t.get_or<std::string>("description", "");
    iface.topics.push_back(std::move(d));
  }
  return iface;
}

}  // namespace

std::string to_json(const ComponentInterface& iface) { return json_of(iface).dump(2) + "\n"; }

std::string to_json(const std::vector<ComponentInterface>& graph) {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& iface : graph) all.push_back(json_of(iface));
  return all.dump(2) + "\n";
}

std::vector<ComponentInterface> interfaces_from_json(const std::string& text, const std::string& origin) {
  const auto root = ConfigNode::load_string(text, origin);  // JSON is YAML: errors name the line and key
  if (root.is_null()) throw InterfaceError(origin + ": no interface (expected {component: ..., topics: [...]})");
  std::vector<ComponentInterface> out;
  if (root.is_sequence()) {
    for (const auto& e : root.elements()) out.push_back(read_interface(e));
  } else {
    out.push_back(read_interface(root));
  }
  return out;
}

std::string describe(const Interface& declared) {
  std::ostringstream out;
  std::size_t width = 5;
  for (const auto& d : declared.declarations()) width = std::max(width, d.topic.size());
  for (const auto& d : declared.declarations()) {
    out << "  " << std::left << std::setw(11) << (d.direction == Direction::Publish ? "publishes" : "subscribes")
        << std::setw(static_cast<int>(width) + 2) << d.topic << short_type(d.type_name) << ", "
        << (d.qos ? to_string(*d.qos) : "the QoS offered") << ": " << d.description << "\n";
  }
  return out.str();
}

}  // namespace conbe::rt
