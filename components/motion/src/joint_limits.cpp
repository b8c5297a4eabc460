#include "conbe/motion/joint_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace conbe::motion {

double JointLimit::clamp(double angle_rad) const {
  if (std::isnan(angle_rad)) return std::clamp(home_rad, min_rad, max_rad);
  return std::clamp(angle_rad, min_rad, max_rad);
}

bool JointLimit::valid() const {
  return std::isfinite(min_rad) && std::isfinite(max_rad) && min_rad <= max_rad && contains(home_rad) &&
         std::isfinite(max_velocity_rad_s) && max_velocity_rad_s > 0.0 && !name.empty();
}

std::vector<JointLimit> select_joints(const std::vector<JointLimit>& all, const std::vector<std::string>& names) {
  std::vector<JointLimit> out;
  out.reserve(names.size());
  for (const auto& name : names) {
    auto it = std::find_if(all.begin(), all.end(), [&](const JointLimit& j) { return j.name == name; });
    if (it == all.end()) throw std::invalid_argument("joint '" + name + "' has no limits");
    out.push_back(*it);
  }
  return out;
}

}  // namespace conbe::motion
