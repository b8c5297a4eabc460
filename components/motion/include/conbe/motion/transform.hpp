#pragma once
// The homogeneous joint transforms of §3.3.1 (eqs. 3-1..3-6) and the inverse of a transform (3-8).
//
// Conventions (docs/motion.md): x forward along the stretched arm, z up, y to the robot's left.
// Roll joints (3, 5) turn about the link's own x axis (3-3, 3-5 as printed). Pitch joints (2, 4, 6)
// turn in the x-z plane with the link of length L along the rotated x axis: the translation column
// (L cos t, 0, L sin t) is as printed in (3-2, 3-4, 3-6), and the rotation is the one that agrees
// with it, [[c, 0, -s], [0, 1, 0], [s, 0, c]] (positive angles lift the link). The printed rotation
// has the signs of its sines swapped against its own translation column; as printed, the frame and
// the link it carries would point in different directions for any t != 0.

#include "conbe/motion/arm_geometry.hpp"

#include <Eigen/Dense>

namespace conbe::motion {

using Transform = Eigen::Matrix4d;

/// eq. 3-1: shoulder yaw about z, no translation.
[[nodiscard]] Transform yaw_transform(double theta_rad);
/// eqs. 3-2, 3-4, 3-6: pitch of a link of length `link_m`.
[[nodiscard]] Transform pitch_transform(double theta_rad, double link_m);
/// eqs. 3-3, 3-5: a link of length `link_m` along x, then a roll about x.
[[nodiscard]] Transform roll_transform(double theta_rad, double link_m);
/// T_i of joint i in 1..6 (eqs. 3-1..3-6) with the links of `geometry`.
[[nodiscard]] Transform joint_transform(int joint, double theta_rad, const ArmGeometry& geometry);

/// eq. 3-8: the inverse of a rigid transform, [R^T, -R^T p; 0, 1]. (The thesis prints -p for the
/// translation, which is the inverse only when R = I; -R^T p is the general form.)
[[nodiscard]] Transform inverse(const Transform& t);

}  // namespace conbe::motion
