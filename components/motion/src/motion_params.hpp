#pragma once
// conbe-motion's parameters (bringup/config/motion.yaml) and the shared joint limits
// (bringup/config/joints.yaml), read into a MotionConfig with file/line/key errors.

#include "conbe/motion/joint_limits.hpp"
#include "conbe/motion/motion_config.hpp"
#include "conbe/runtime/parameters.hpp"

#include <string>
#include <vector>

namespace conbe::motion {

void declare_motion_parameters(rt::Parameters& params);
/// Throws rt::ConfigError naming the file and the key of the first bad value.
[[nodiscard]] MotionConfig motion_config(const rt::Parameters& params);
/// The `joints:` list of a joints.yaml: {name, min_rad, max_rad, max_velocity_rad_s, home_rad}.
[[nodiscard]] std::vector<JointLimit> load_joints(const std::string& path);

}  // namespace conbe::motion
