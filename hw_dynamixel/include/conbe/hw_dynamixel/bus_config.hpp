#pragma once
// What sits on the bus (bringup/config/hw_dynamixel.yaml, key `servos`), and the joint limits
// (bringup/config/joints.yaml, key `joints`, owned by motion). Both conbe-hw-dynamixel and
// conbe-dxl-sim read the servo list through conbe::rt::ConfigNode (conbe_config: no DDS), so every
// error is a ConfigError naming file, line and key:
//   "FILE:LINE: key 'servos[2].model': expected one of DX-117, RX-64, got 'AX-12'"

#include "conbe/hw_dynamixel/servo_model.hpp"

#include "conbe/runtime/config.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace conbe::hw {

/// One servo and the joint it drives. servo angle = offset_rad + direction * joint angle.
struct ServoConfig {
  std::string joint;
  uint8_t id = 1;
  const ServoModel* model = nullptr;
  double offset_rad = 0.0;
  int direction = 1;                         // +1 or -1
  std::optional<double> min_rad;             // optional limits tighter than joints.yaml (joint space)
  std::optional<double> max_rad;
  std::optional<double> max_velocity_rad_s;
  double torque_limit_ratio = 1.0;           // ceiling on any target's torque limit, [0, 1]
};

/// joints.yaml: the joint's allowed range and speed (joint space).
struct JointLimits {
  double min_rad = 0.0;
  double max_rad = 0.0;
  double max_velocity_rad_s = 0.0;
  double home_rad = 0.0;
};

/// Parses a `servos` list. Checks unique ids and joint names. Throws rt::ConfigError.
[[nodiscard]] std::vector<ServoConfig> parse_servos(const rt::ConfigNode& list);
/// Loads `file` and parses its `servos` list.
[[nodiscard]] std::vector<ServoConfig> load_servos(const std::string& file);

/// Parses a joints.yaml `joints` list into name -> limits.
[[nodiscard]] std::map<std::string, JointLimits> parse_joint_limits(const rt::ConfigNode& list);
[[nodiscard]] std::map<std::string, JointLimits> load_joint_limits(const std::string& file);

}  // namespace conbe::hw
