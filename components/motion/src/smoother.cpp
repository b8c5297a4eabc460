#include "conbe/motion/smoother.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace conbe::motion {

JointSmoother::JointSmoother(std::vector<JointLimit> limits, double max_acceleration_rad_s2)
    : limits_(std::move(limits)), max_acceleration_rad_s2_(max_acceleration_rad_s2) {
  assert(max_acceleration_rad_s2_ > 0.0);
  position_rad_.reserve(limits_.size());
  for (const auto& l : limits_) position_rad_.push_back(l.clamp(l.home_rad));
  velocity_rad_s_.assign(limits_.size(), 0.0);
}

void JointSmoother::reset(const std::vector<double>& position_rad) {
  assert(position_rad.size() == limits_.size());
  for (std::size_t i = 0; i < limits_.size(); ++i) {
    position_rad_[i] = std::isfinite(position_rad[i]) ? limits_[i].clamp(position_rad[i]) : position_rad_[i];
    velocity_rad_s_[i] = 0.0;
  }
}

void JointSmoother::step(const std::vector<double>& goal_rad, double dt_s, double speed_scale) {
  assert(goal_rad.size() == limits_.size());
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return;
  if (!std::isfinite(speed_scale)) speed_scale = 1.0;
  speed_scale = std::clamp(speed_scale, 0.01, 1.0);
  for (std::size_t i = 0; i < limits_.size(); ++i) {
    const JointLimit& l = limits_[i];
    double& q = position_rad_[i];
    double& v = velocity_rad_s_[i];
    const double v_max = l.max_velocity_rad_s * speed_scale;
    const double goal = std::isfinite(goal_rad[i]) ? l.clamp(goal_rad[i]) : q;
    const double error = goal - q;
    // Trapezoidal profile: the speed that still lets the joint stop at the goal.
    const double stop_speed = std::sqrt(2.0 * max_acceleration_rad_s2_ * std::abs(error));
    const double v_wanted = std::copysign(std::min(v_max, stop_speed), error);
    const double dv = std::clamp(v_wanted - v, -max_acceleration_rad_s2_ * dt_s, max_acceleration_rad_s2_ * dt_s);
    double v_new = std::clamp(v + dv, -v_max, v_max);
    double dq = v_new * dt_s;
    // Never overshoot the goal: land on it and stop.
    if ((error >= 0.0 && dq > error) || (error <= 0.0 && dq < error)) {
      dq = error;
      v_new = 0.0;
    }
    q = l.clamp(q + dq);
    v = v_new;
  }
}

}  // namespace conbe::motion
