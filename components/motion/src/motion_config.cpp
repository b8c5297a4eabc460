#include "conbe/motion/motion_config.hpp"

#include <cmath>
#include <stdexcept>

namespace conbe::motion {

std::vector<std::string> MotionConfig::arm_joint_names() {
  return {"arm_joint1", "arm_joint2", "arm_joint3", "arm_joint4", "arm_joint5", "arm_joint6", "arm_joint7"};
}

std::vector<std::string> MotionConfig::head_joint_names() { return {"head_yaw", "head_pitch"}; }

std::vector<JointLimit> MotionConfig::default_joints() {
  // The same values as bringup/config/joints.yaml.
  return {
      {"arm_joint1", -1.57, 1.57, 1.0, 0.0}, {"arm_joint2", -1.57, 1.20, 1.0, -1.0},
      {"arm_joint3", -1.57, 1.57, 1.0, 0.0}, {"arm_joint4", -0.30, 2.20, 1.0, 1.3},
      {"arm_joint5", -1.70, 1.70, 1.5, 0.0}, {"arm_joint6", -1.20, 1.20, 1.5, -0.3},
      {"arm_joint7", 0.0, 1.00, 1.5, 0.0},   {"head_yaw", -1.40, 1.40, 2.0, 0.0},
      {"head_pitch", -0.50, 0.60, 1.5, 0.0},
  };
}

MotionConfig MotionConfig::defaults() {
  MotionConfig c;
  const auto all = default_joints();
  c.arm_joints = select_joints(all, arm_joint_names());
  c.head_joints = select_joints(all, head_joint_names());
  return c;
}

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("motion config: " + what);
}
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

void MotionConfig::check() const {
  require(arm.valid(), "arm link lengths must be finite and > 0");
  require(arm_joints.size() == kArmJointCount, "needs the 7 arm joints");
  require(head_joints.size() == kHeadJointCount, "needs the 2 head joints");
  const auto arm_names = arm_joint_names();
  for (std::size_t i = 0; i < arm_joints.size(); ++i) {
    require(arm_joints[i].name == arm_names[i], "arm joint " + std::to_string(i + 1) + " must be " + arm_names[i]);
    require(arm_joints[i].valid(), "joint " + arm_joints[i].name + ": bad limits");
  }
  const auto head_names = head_joint_names();
  for (std::size_t i = 0; i < head_joints.size(); ++i) {
    require(head_joints[i].name == head_names[i], "head joint " + std::to_string(i + 1) + " must be " + head_names[i]);
    require(head_joints[i].valid(), "joint " + head_joints[i].name + ": bad limits");
  }
  require(hand_camera.valid() && head_camera.valid(), "camera intrinsics must be finite and > 0");
  require(positive(min_range_m) && positive(max_range_m) && min_range_m <= max_range_m, "range must be 0 < min <= max");
  require(positive(elbow_step_rad) && positive(shoulder_step_rad), "posture steps must be > 0");
  require(positive(reach_tolerance_m), "reach_tolerance_m must be > 0");
  require(positive(max_acceleration_rad_s2), "max_acceleration_rad_s2 must be > 0");
  require(positive(max_step_s) && positive(observation_timeout_s), "max_step_s and observation_timeout_s must be > 0");
  require(std::isfinite(look_around_amplitude_rad) && positive(look_around_period_s) &&
              std::isfinite(look_around_pitch_rad), "look-around sweep must be finite, period > 0");
  require(std::isfinite(track_gain) && track_gain > 0.0 && track_gain <= 1.0, "track_gain must be in (0, 1]");
  require(std::isfinite(approach_standoff_m) && approach_standoff_m >= 0.0, "approach_standoff_m must be >= 0");
  require(positive(grasp_distance_m), "grasp_distance_m must be > 0");
  require(std::isfinite(grasp_reach_m) && grasp_reach_m >= grasp_distance_m, "grasp_reach_m must be >= grasp_distance_m");
  require(positive(grasp_settle_s) && positive(grasp_settle_tolerance_m),
          "grasp_settle_s and grasp_settle_tolerance_m must be > 0");
  require(std::isfinite(avoid_yaw_rad), "avoid_yaw_rad must be finite");
  for (double w : withdrawn_rad) require(std::isfinite(w), "withdrawn_rad must be finite");
  for (double s : emotion_speed_scale) require(std::isfinite(s) && s > 0.0 && s <= 1.0, "emotion speed scales must be in (0, 1]");
  for (double p : emotion_pitch_offset_rad) require(std::isfinite(p), "emotion pitch offsets must be finite");
  for (double t : {arm_torque_limit_ratio, finger_torque_limit_ratio, head_torque_limit_ratio}) {
    require(std::isfinite(t) && t >= 0.0 && t <= 1.0, "torque limit ratios must be in [0, 1]");
  }
  require(head.neck_in_arm_base_m.allFinite() && head.camera_in_head_m.allFinite(), "head geometry must be finite");
}

}  // namespace conbe::motion
