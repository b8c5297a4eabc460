#pragma once
// Per-joint limits, as in bringup/config/joints.yaml.

#include <string>
#include <vector>

namespace conbe::motion {

struct JointLimit {
  std::string name;
  double min_rad = 0.0;
  double max_rad = 0.0;
  double max_velocity_rad_s = 1.0;
  double home_rad = 0.0;

  [[nodiscard]] bool contains(double angle_rad) const { return angle_rad >= min_rad && angle_rad <= max_rad; }
  /// The nearest angle inside [min_rad, max_rad]; a NaN maps to home_rad.
  [[nodiscard]] double clamp(double angle_rad) const;
  /// True when the range is finite, non-empty, holds home, and the speed is finite and > 0.
  [[nodiscard]] bool valid() const;
};

/// The limits of `names`, in that order, taken from `all`; throws std::invalid_argument naming the
/// first missing joint.
[[nodiscard]] std::vector<JointLimit> select_joints(const std::vector<JointLimit>& all,
                                                    const std::vector<std::string>& names);

}  // namespace conbe::motion
