#include "conbe/hw_dynamixel/bus_config.hpp"

#include "conbe/hw_dynamixel/protocol1.hpp"

#include <cmath>
#include <set>

namespace conbe::hw {

namespace {
std::optional<double> optional_number(const rt::ConfigNode& map, const std::string& key) {
  if (!map.has(key)) return std::nullopt;
  return map.get<double>(key);
}
}  // namespace

std::vector<ServoConfig> parse_servos(const rt::ConfigNode& list) {
  const std::vector<rt::ConfigNode> items = list.elements();
  if (items.empty()) list.fail("expected a non-empty list of servos");
  std::vector<ServoConfig> out;
  std::set<int> ids;
  std::set<std::string> joints;
  for (const rt::ConfigNode& s : items) {
    if (!s.is_map()) s.fail("expected a map {joint, id, model, ...}");
    s.expect_only({"joint", "id", "model", "offset_rad", "direction", "min_rad", "max_rad", "max_velocity_rad_s",
                   "torque_limit_ratio"});
    ServoConfig c;
    c.joint = s.get<std::string>("joint");
    if (c.joint.empty()) s.fail("joint", "expected a non-empty string");
    const long id = s.get<long>("id");
    if (id < 0 || id > kMaxId) s.fail("id", "expected an integer in [0, 253], got '" + std::to_string(id) + "'");
    c.id = static_cast<uint8_t>(id);
    const std::string model = s.get<std::string>("model");
    c.model = find_model(model);
    if (!c.model) {
      std::string names;
      for (const ServoModel& m : known_models()) names += (names.empty() ? "" : ", ") + std::string(m.name);
      s.fail("model", "expected one of " + names + ", got '" + model + "'");
    }
    c.offset_rad = optional_number(s, "offset_rad").value_or(0.0);
    const double dir = optional_number(s, "direction").value_or(1.0);
    if (dir != 1.0 && dir != -1.0) s.fail("direction", "expected 1 or -1, got '" + s.child("direction").as<std::string>() + "'");
    c.direction = static_cast<int>(dir);
    c.min_rad = optional_number(s, "min_rad");
    c.max_rad = optional_number(s, "max_rad");
    if (c.min_rad && c.max_rad && *c.min_rad > *c.max_rad) s.fail("max_rad", "below min_rad");
    c.max_velocity_rad_s = optional_number(s, "max_velocity_rad_s");
    if (c.max_velocity_rad_s && !(*c.max_velocity_rad_s > 0)) s.fail("max_velocity_rad_s", "expected a number > 0");
    if (s.has("torque_limit_ratio")) c.torque_limit_ratio = s.get_in("torque_limit_ratio", 0.0, 1.0);
    if (!ids.insert(c.id).second) s.fail("id", "id " + std::to_string(c.id) + " used twice");
    if (!joints.insert(c.joint).second) s.fail("joint", "joint '" + c.joint + "' used twice");
    out.push_back(c);
  }
  return out;
}

std::vector<ServoConfig> load_servos(const std::string& file) {
  return parse_servos(rt::ConfigNode::load_file(file).child("servos"));
}

std::map<std::string, JointLimits> parse_joint_limits(const rt::ConfigNode& list) {
  std::map<std::string, JointLimits> out;
  for (const rt::ConfigNode& j : list.elements()) {
    if (!j.is_map()) j.fail("expected a map {name, min_rad, max_rad, max_velocity_rad_s, home_rad}");
    // The same keys conbe-motion accepts: a misspelt limit (max_rads) must not be ignored here either.
    j.expect_only({"name", "min_rad", "max_rad", "max_velocity_rad_s", "home_rad"});
    const std::string name = j.get<std::string>("name");
    JointLimits l;
    l.min_rad = j.get<double>("min_rad");
    l.max_rad = j.get<double>("max_rad");
    l.max_velocity_rad_s = j.get<double>("max_velocity_rad_s");
    l.home_rad = j.get_or<double>("home_rad", 0.0);
    if (l.min_rad > l.max_rad) j.fail("max_rad", "below min_rad");
    if (!(l.max_velocity_rad_s > 0)) j.fail("max_velocity_rad_s", "expected a number > 0");
    if (!out.emplace(name, l).second) j.fail("name", "joint '" + name + "' listed twice");
  }
  return out;
}

std::map<std::string, JointLimits> load_joint_limits(const std::string& file) {
  const rt::ConfigNode root = rt::ConfigNode::load_file(file);
  root.expect_only({"joints"});
  return parse_joint_limits(root.child("joints"));
}

}  // namespace conbe::hw
