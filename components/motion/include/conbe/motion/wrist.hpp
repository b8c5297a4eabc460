#pragma once
// The wrist movement of §3.3.2.1: the roll (joint 5) and pitch (joint 6) that point the hand at the
// target (eqs. 3-9, 3-10).

#include "conbe/motion/arm_geometry.hpp"
#include "conbe/motion/joint_limits.hpp"

#include <Eigen/Dense>

namespace conbe::motion {

struct WristAngles {
  double theta5_rad = 0.0;
  double theta6_rad = 0.0;
  bool in_range = false;  // both angles inside their limits (the target is in the wrist's range, Fig. 3-17 a)
};

/// `target_m` is given in frame 4 (the frame after T_1..T_4, on the forearm's axis). The wrist pitch
/// centre sits L5 along that axis (3-5), so with (x, y, z) the target relative to it:
///   theta5 = atan2(-y, z), i.e. |theta5| = acos(z / sqrt(y^2 + z^2))          (eq. 3-9)
///   theta6 = atan2(sqrt(y^2 + z^2), x), i.e. acos(x / sqrt(x^2 + y^2 + z^2))  (eq. 3-10)
/// and the equivalent pair (theta5 -+ pi, -theta6). The thesis's signs are ambiguous (acos is
/// unsigned and (3-10) prints -x, for a hand that would point along -x); here the hand points along
/// +x of frame 6 (T_6's translation), so the pair that points it at the target is the one above.
/// Of the two, the one inside both limits is taken (the smaller roll if both are); if neither is, the
/// angles are clamped into the limits and in_range is false. A target on the forearm axis keeps the
/// current roll; one at the wrist centre keeps both current angles.
[[nodiscard]] WristAngles wrist_angles(const Eigen::Vector3d& target_m, const ArmGeometry& geometry,
                                       const JointLimit& roll5, const JointLimit& pitch6, double current5_rad,
                                       double current6_rad);

}  // namespace conbe::motion
