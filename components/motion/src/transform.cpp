#include "conbe/motion/transform.hpp"

#include <cassert>
#include <cmath>

namespace conbe::motion {

Transform yaw_transform(double theta_rad) {  // eq. 3-1
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  Transform t = Transform::Identity();
  t(0, 0) = c;
  t(0, 1) = -s;
  t(1, 0) = s;
  t(1, 1) = c;
  return t;
}

Transform pitch_transform(double theta_rad, double link_m) {  // eqs. 3-2, 3-4, 3-6
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  Transform t = Transform::Identity();
  t(0, 0) = c;
  t(0, 2) = -s;
  t(2, 0) = s;
  t(2, 2) = c;
  t(0, 3) = link_m * c;  // the translation column as printed
  t(2, 3) = link_m * s;
  return t;
}

Transform roll_transform(double theta_rad, double link_m) {  // eqs. 3-3, 3-5
  const double c = std::cos(theta_rad);
  const double s = std::sin(theta_rad);
  Transform t = Transform::Identity();
  t(1, 1) = c;
  t(1, 2) = -s;
  t(2, 1) = s;
  t(2, 2) = c;
  t(0, 3) = link_m;
  return t;
}

Transform joint_transform(int joint, double theta_rad, const ArmGeometry& geometry) {
  switch (joint) {
    case 1: return yaw_transform(theta_rad);
    case 2:
    case 4:
    case 6: return pitch_transform(theta_rad, geometry.link_m(joint));
    case 3:
    case 5: return roll_transform(theta_rad, geometry.link_m(joint));
    default: assert(false && "joint index out of 1..6"); return Transform::Identity();
  }
}

Transform inverse(const Transform& t) {  // eq. 3-8
  const Eigen::Matrix3d r_inv = t.topLeftCorner<3, 3>().transpose();
  Transform inv = Transform::Identity();
  inv.topLeftCorner<3, 3>() = r_inv;
  inv.topRightCorner<3, 1>() = -r_inv * t.topRightCorner<3, 1>();
  return inv;
}

}  // namespace conbe::motion
