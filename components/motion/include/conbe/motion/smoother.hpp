#pragma once
// Smooth, velocity-limited joint setpoints: each joint moves toward its goal with a trapezoidal speed
// profile (acceleration-limited, at most its maximum speed), stepped by the time between input
// stamps. The setpoint never leaves the joint's limits, never moves faster than
// max_velocity_rad_s * speed_scale (speed_scale in (0, 1]), and a non-finite goal holds the joint.

#include "conbe/motion/joint_limits.hpp"

#include <vector>

namespace conbe::motion {

class JointSmoother {
 public:
  /// Starts at rest at each joint's home_rad. `max_acceleration_rad_s2` > 0 applies to every joint.
  JointSmoother(std::vector<JointLimit> limits, double max_acceleration_rad_s2);

  /// Advances by dt_s (a negative or non-finite dt counts as 0) toward `goal_rad` (one per joint).
  void step(const std::vector<double>& goal_rad, double dt_s, double speed_scale);
  /// Puts the setpoint at `position_rad` (clamped), at rest.
  void reset(const std::vector<double>& position_rad);

  [[nodiscard]] const std::vector<double>& position_rad() const { return position_rad_; }
  [[nodiscard]] const std::vector<double>& velocity_rad_s() const { return velocity_rad_s_; }
  [[nodiscard]] const std::vector<JointLimit>& limits() const { return limits_; }
  [[nodiscard]] std::size_t size() const { return limits_.size(); }

 private:
  std::vector<JointLimit> limits_;
  double max_acceleration_rad_s2_;
  std::vector<double> position_rad_;
  std::vector<double> velocity_rad_s_;
};

}  // namespace conbe::motion
