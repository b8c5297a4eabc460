#pragma once
// Where the head camera is, so a blob seen by it can also be placed in the arm's base frame. The
// thesis gives no dimensions for the head (§3.1.2); these are configured (docs/motion.md).

#include "conbe/motion/transform.hpp"

#include <Eigen/Dense>

namespace conbe::motion {

struct HeadGeometry {
  Eigen::Vector3d neck_in_arm_base_m{0.0, 0.15, 0.20};  // the yaw/pitch centre, in the arm's base frame
  Eigen::Vector3d camera_in_head_m{0.05, 0.0, 0.05};    // the camera, in the head frame (after yaw, pitch)

  /// Base-from-camera transform (camera body frame: x optical axis, y left, z up) for the head at
  /// (yaw, pitch): yaw about z (eq. 3-1 form), then pitch with positive up (eq. 3-2 form, no link).
  [[nodiscard]] Transform camera_pose(double yaw_rad, double pitch_rad) const;
};

}  // namespace conbe::motion
