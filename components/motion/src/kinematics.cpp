#include "conbe/motion/kinematics.hpp"

namespace conbe::motion {

std::array<Transform, 7> arm_frames(const ArmAngles& angles, const ArmGeometry& geometry) {
  std::array<Transform, 7> frames;
  frames[0] = Transform::Identity();
  for (int joint = 1; joint <= 6; ++joint) {
    frames[joint] = frames[joint - 1] * joint_transform(joint, angles[joint - 1], geometry);  // eq. 2-54
  }
  return frames;
}

std::array<Eigen::Vector3d, 7> joint_positions(const ArmAngles& angles, const ArmGeometry& geometry) {
  const auto frames = arm_frames(angles, geometry);
  std::array<Eigen::Vector3d, 7> positions;
  for (int i = 0; i < 7; ++i) positions[i] = frames[i].topRightCorner<3, 1>();  // eq. 3-7
  return positions;
}

Transform hand_pose(const ArmAngles& angles, const ArmGeometry& geometry) {
  Transform t = Transform::Identity();
  for (int joint = 1; joint <= 6; ++joint) t = t * joint_transform(joint, angles[joint - 1], geometry);
  return t;
}

Eigen::Vector3d hand_position(const ArmAngles& angles, const ArmGeometry& geometry) {
  return hand_pose(angles, geometry).topRightCorner<3, 1>();
}

Eigen::Vector3d to_base(const Transform& frame, const Eigen::Vector3d& p_in_frame) {
  return frame.topLeftCorner<3, 3>() * p_in_frame + frame.topRightCorner<3, 1>();
}

Eigen::Vector3d to_frame(const Transform& frame, const Eigen::Vector3d& p_in_base) {
  return to_base(inverse(frame), p_in_base);  // eq. 3-8
}

}  // namespace conbe::motion
