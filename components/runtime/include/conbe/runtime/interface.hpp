#pragma once
// A component's declared interface: every topic it publishes and subscribes (topic, DDS type name,
// QoS profile), in one table beside its main, as Cyber RT components and BehaviorTree.CPP ports
// declare theirs. The runtime reads it:
//   - Node refuses (InterfaceError at start) a publisher or subscription the table does not declare;
//   - `--help` lists it, `--interface` prints it resolved for the given parameters, as JSON;
//   - conbe-launch checks the wiring of a launch file with it (topic_graph.hpp), replay and
//     conbe-report compute the chain they wait for from it, and the security policy's grants are
//     derived from it (conbe-keystore policy).
//
//   const conbe::rt::Interface kInterface{
//       conbe::rt::publishes<Motivation>("{output_topic}", Qos::Pipeline, "the motivation (4-19)"),
//       conbe::rt::subscribes<Dopamine>("{input_topic}", Qos::Pipeline, "the total dopamine"),
//   };
//
// A topic is a ROS-style name as Node takes it ("features/head" is rt/conbe/features/head, "/x" is
// rt/x), or "*" alone for any DDS topic at all. It may be a shell pattern ("features/*": a tool that
// takes what discovery shows) and may hold `{parameter}` placeholders, replaced by the parameter's
// value (a list parameter gives one topic per element; an empty list leaves a pattern) or by what
// Interface::placeholder computes from the parameters (replay: the dataset's cameras; nothing
// computed leaves the row out).
// This header knows no DDS: the launcher, the keystore and the tests read interfaces with it.

#include "conbe/runtime/config.hpp"
#include "conbe/runtime/parameters.hpp"
#include "conbe/runtime/qos.hpp"

#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace conbe::rt {

enum class Direction { Publish, Subscribe };

/// The type of a raw or JSON endpoint, whose type is the topic's (bridge, record, monitor).
inline constexpr const char* kAnyType = "*";

/// A publisher or subscription that a component's interface does not declare (a developer's
/// error, found at start), or an interface dump that cannot be read.
class InterfaceError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// One row of a component's table.
struct TopicDeclaration {
  Direction direction = Direction::Publish;
  std::string topic;                  // as above: "features/{camera}", "/diagnostics", "*"
  std::string type_name = kAnyType;   // DDS type name, or kAnyType
  std::optional<Qos> qos;             // none: whatever each endpoint offers (raw and JSON readers)
  std::string description;
};

/// A raw or JSON endpoint: any type, the QoS its peers offer.
[[nodiscard]] TopicDeclaration publishes_any(std::string topic, std::string description);
[[nodiscard]] TopicDeclaration subscribes_any(std::string topic, std::string description);

/// A component's table, and how its placeholders resolve.
class Interface {
 public:
  using PlaceholderValues = std::function<std::vector<std::string>(const Parameters&)>;
  Interface() = default;
  Interface(std::initializer_list<TopicDeclaration> declarations) : declarations_(declarations) {}
  Interface& add(TopicDeclaration declaration);
  struct Computed {
    PlaceholderValues values;
    std::vector<std::string> granted;  // what the security policy grants in its place
  };
  /// `{name}` stands for what `values` returns (instead of the parameter `name`'s value), decided
  /// at start; an empty result leaves the row out. The security policy grants `granted` for it.
  Interface& placeholder(const std::string& name, PlaceholderValues values, std::vector<std::string> granted = {"*"});
  [[nodiscard]] const std::vector<TopicDeclaration>& declarations() const { return declarations_; }
  [[nodiscard]] const Computed* computed(const std::string& name) const;

 private:
  std::vector<TopicDeclaration> declarations_;
  std::map<std::string, Computed> placeholders_;
};

/// One topic of a resolved interface, by its DDS name.
struct DeclaredTopic {
  Direction direction = Direction::Publish;
  std::string dds_topic;   // "rt/conbe/features/hand", or a pattern ("rt/conbe/features/*", "*")
  std::string type_name = kAnyType;
  std::optional<Qos> qos;
  bool runtime = false;    // the runtime's own (/diagnostics, parameters, ros_discovery_info)
  std::string description;
  [[nodiscard]] bool is_pattern() const;
};

/// A component's interface resolved for its parameters: what `conbe-X --interface` prints.
struct ComponentInterface {
  std::string component;  // its node name ("dopamine"): the enclave it runs in unless --enclave says
  std::vector<DeclaredTopic> topics;
  /// What the security policy grants for its declared rows (DDS names or patterns), whatever this
  /// run's values: a placeholder as any value the shipped component may take (a choice
  /// parameter's choices, a parameter's default, a computed placeholder's own grant). The
  /// runtime's topics are not in them (they are in `topics`, runtime).
  std::vector<std::string> publish_grants;
  std::vector<std::string> subscribe_grants;
};

/// What the runtime itself publishes and subscribes for a component (node.cpp).
struct RuntimeTopics {
  bool heartbeat = true;  // /diagnostics
  bool observer = false;  // subscribes ros_discovery_info
  bool pairing_gate = false;  // subscribes /diagnostics (NodeOptions::gates_pairing)
};

/// "rt/conbe/x" for "x", "rt/x" for "/x" (a declaration's topic "*" alone is every DDS topic).
[[nodiscard]] std::string dds_topic_name(const std::string& topic);
/// The inverse: "x" for "rt/conbe/x", "/x" for "rt/x", the name itself otherwise.
[[nodiscard]] std::string ros_topic_name(const std::string& dds_topic);
[[nodiscard]] std::optional<Qos> qos_from_string(const std::string& name);

/// Resolves the placeholders of `declared` with `params` (loaded) and adds the runtime's topics.
/// Throws InterfaceError for a placeholder that names neither a placeholder of the interface nor a
/// text or list parameter.
[[nodiscard]] ComponentInterface resolve_interface(const std::string& component, const Interface& declared,
                                                   const Parameters& params, RuntimeTopics runtime);

/// Whether `declared` (not the runtime's topics) has a row of this direction whose topic (or
/// pattern) covers `dds_topic`, with this type and QoS.
[[nodiscard]] bool declares(const ComponentInterface& declared, Direction direction, const std::string& dds_topic,
                            const std::string& type_name, std::optional<Qos> qos);
/// Throws InterfaceError naming the component, the topic, its type and QoS, and what it declares,
/// unless `declares`.
void check_declared(const ComponentInterface& declared, Direction direction, const std::string& dds_topic,
                    const std::string& type_name, std::optional<Qos> qos);

/// The JSON that --interface prints (one object: component, topics).
[[nodiscard]] std::string to_json(const ComponentInterface& iface);
/// Reads what to_json wrote (also a list of them: a graph file). Throws InterfaceError naming
/// `origin` and what is wrong.
[[nodiscard]] std::vector<ComponentInterface> interfaces_from_json(const std::string& text, const std::string& origin);
[[nodiscard]] std::string to_json(const std::vector<ComponentInterface>& graph);

/// The --help section: the declared table, placeholders as written.
[[nodiscard]] std::string describe(const Interface& declared);

}  // namespace conbe::rt
