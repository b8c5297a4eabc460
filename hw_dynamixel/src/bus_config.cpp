#include "conbe/hw_dynamixel/bus_config.hpp"

#include "conbe/hw_dynamixel/protocol1.hpp"

#include <cmath>
#include <set>
#include <sstream>

namespace conbe::hw {

namespace {

[[noreturn]] void fail(const YAML::Node& node, const std::string& file, const std::string& key,
                       const std::string& message) {
  std::ostringstream out;
  out << file;
  if (node && node.Mark().line >= 0) out << ":" << node.Mark().line + 1;
  out << ": key '" << key << "': " << message;
  throw BusConfigError(out.str());
}

std::string scalar_text(const YAML::Node& n) {
  return n && n.IsScalar() ? n.Scalar() : std::string("(not a scalar)");
}

double get_double(const YAML::Node& map, const std::string& name, const std::string& file, const std::string& key) {
  const YAML::Node n = map[name];
  if (!n) fail(map, file, key + "." + name, "missing");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(n, file, key + "." + name, "expected a finite number, got '" + scalar_text(n) + "'");
    return v;
  } catch (const YAML::Exception&) {
    fail(n, file, key + "." + name, "expected a number, got '" + scalar_text(n) + "'");
  }
}

std::optional<double> get_optional_double(const YAML::Node& map, const std::string& name, const std::string& file,
                                          const std::string& key) {
  if (!map[name]) return std::nullopt;
  return get_double(map, name, file, key);
}

std::string get_string(const YAML::Node& map, const std::string& name, const std::string& file,
                       const std::string& key) {
  const YAML::Node n = map[name];
  if (!n) fail(map, file, key + "." + name, "missing");
  if (!n.IsScalar() || n.Scalar().empty()) fail(n, file, key + "." + name, "expected a non-empty string");
  return n.Scalar();
}

void expect_only(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& file,
                 const std::string& key) {
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    bool known = false;
    for (const auto& a : allowed) known = known || a == k;
    if (!known) fail(kv.first, file, key + "." + k, "unknown key");
  }
}

YAML::Node load(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw BusConfigError(file + ": cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw BusConfigError(file + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace

std::vector<ServoConfig> parse_servos(const YAML::Node& list, const std::string& file, const std::string& key) {
  if (!list || !list.IsSequence() || list.size() == 0) fail(list, file, key, "expected a non-empty list of servos");
  std::vector<ServoConfig> out;
  std::set<int> ids;
  std::set<std::string> joints;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node s = list[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!s.IsMap()) fail(s, file, k, "expected a map {joint, id, model, ...}");
    expect_only(s, {"joint", "id", "model", "offset_rad", "direction", "min_rad", "max_rad", "max_velocity_rad_s",
                    "torque_limit_ratio"},
                file, k);
    ServoConfig c;
    c.joint = get_string(s, "joint", file, k);
    const double id = get_double(s, "id", file, k);
    if (id != std::floor(id) || id < 0 || id > kMaxId)
      fail(s["id"], file, k + ".id", "expected an integer in [0, 253], got '" + scalar_text(s["id"]) + "'");
    c.id = static_cast<uint8_t>(id);
    const std::string model = get_string(s, "model", file, k);
    c.model = find_model(model);
    if (!c.model) {
      std::string names;
      for (const ServoModel& m : known_models()) names += (names.empty() ? "" : ", ") + std::string(m.name);
      fail(s["model"], file, k + ".model", "expected one of " + names + ", got '" + model + "'");
    }
    c.offset_rad = get_optional_double(s, "offset_rad", file, k).value_or(0.0);
    const double dir = get_optional_double(s, "direction", file, k).value_or(1.0);
    if (dir != 1.0 && dir != -1.0)
      fail(s["direction"], file, k + ".direction", "expected 1 or -1, got '" + scalar_text(s["direction"]) + "'");
    c.direction = static_cast<int>(dir);
    c.min_rad = get_optional_double(s, "min_rad", file, k);
    c.max_rad = get_optional_double(s, "max_rad", file, k);
    if (c.min_rad && c.max_rad && *c.min_rad > *c.max_rad) fail(s["max_rad"], file, k + ".max_rad", "below min_rad");
    c.max_velocity_rad_s = get_optional_double(s, "max_velocity_rad_s", file, k);
    if (c.max_velocity_rad_s && !(*c.max_velocity_rad_s > 0))
      fail(s["max_velocity_rad_s"], file, k + ".max_velocity_rad_s", "expected a number > 0");
    c.torque_limit_ratio = get_optional_double(s, "torque_limit_ratio", file, k).value_or(1.0);
    if (c.torque_limit_ratio < 0 || c.torque_limit_ratio > 1)
      fail(s["torque_limit_ratio"], file, k + ".torque_limit_ratio", "expected a number in [0, 1]");
    if (!ids.insert(c.id).second) fail(s["id"], file, k + ".id", "id " + std::to_string(c.id) + " used twice");
    if (!joints.insert(c.joint).second) fail(s["joint"], file, k + ".joint", "joint '" + c.joint + "' used twice");
    out.push_back(c);
  }
  return out;
}

std::vector<ServoConfig> load_servos(const std::string& file) {
  const YAML::Node root = load(file);
  if (!root.IsMap() || !root["servos"]) throw BusConfigError(file + ": key 'servos': missing");
  return parse_servos(root["servos"], file, "servos");
}

std::map<std::string, JointLimits> parse_joint_limits(const YAML::Node& list, const std::string& file,
                                                      const std::string& key) {
  if (!list || !list.IsSequence()) fail(list, file, key, "expected a list of joints");
  std::map<std::string, JointLimits> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node j = list[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!j.IsMap()) fail(j, file, k, "expected a map {name, min_rad, max_rad, max_velocity_rad_s, home_rad}");
    const std::string name = get_string(j, "name", file, k);
    JointLimits l;
    l.min_rad = get_double(j, "min_rad", file, k);
    l.max_rad = get_double(j, "max_rad", file, k);
    l.max_velocity_rad_s = get_double(j, "max_velocity_rad_s", file, k);
    l.home_rad = get_optional_double(j, "home_rad", file, k).value_or(0.0);
    if (l.min_rad > l.max_rad) fail(j["max_rad"], file, k + ".max_rad", "below min_rad");
    if (!(l.max_velocity_rad_s > 0)) fail(j["max_velocity_rad_s"], file, k + ".max_velocity_rad_s", "expected > 0");
    if (!out.emplace(name, l).second) fail(j["name"], file, k + ".name", "joint '" + name + "' listed twice");
  }
  return out;
}

std::map<std::string, JointLimits> load_joint_limits(const std::string& file) {
  const YAML::Node root = load(file);
  if (!root.IsMap() || !root["joints"]) throw BusConfigError(file + ": key 'joints': missing");
  return parse_joint_limits(root["joints"], file, "joints");
}

}  // namespace conbe::hw
