#pragma once
// Forward kinematics of the arm: the frames after each joint, each joint's position (3-7), the hand.

#include "conbe/motion/arm_geometry.hpp"
#include "conbe/motion/transform.hpp"

#include <array>

namespace conbe::motion {

/// Angles of joints 1..6 (index 0..5), rad. Joint 7 (the fingers) does not move the palm.
using ArmAngles = std::array<double, 6>;

/// frames[0] = I (the shoulder, base frame); frames[i] = T_1 T_2 ... T_i (i = 1..6), so frames[6]
/// is the palm, where the hand camera sits.
[[nodiscard]] std::array<Transform, 7> arm_frames(const ArmAngles& angles, const ArmGeometry& geometry);

/// eq. 3-7: positions of joints 1..6 and of the palm (index 6), base frame, m. P_1 is the shoulder
/// (the origin); P_i = T_1 ... T_{i-1} P_1. (The thesis prints the product in the reverse order;
/// composing child-in-parent transforms from the base gives this order.)
[[nodiscard]] std::array<Eigen::Vector3d, 7> joint_positions(const ArmAngles& angles, const ArmGeometry& geometry);

/// The palm's pose T_1 ... T_6 and position.
[[nodiscard]] Transform hand_pose(const ArmAngles& angles, const ArmGeometry& geometry);
[[nodiscard]] Eigen::Vector3d hand_position(const ArmAngles& angles, const ArmGeometry& geometry);

/// A point given in the frame `frame` (base-from-frame transform), in base coordinates, and back.
[[nodiscard]] Eigen::Vector3d to_base(const Transform& frame, const Eigen::Vector3d& p_in_frame);
[[nodiscard]] Eigen::Vector3d to_frame(const Transform& frame, const Eigen::Vector3d& p_in_base);

}  // namespace conbe::motion
