#include "conbe/motion/head_geometry.hpp"

namespace conbe::motion {

Transform HeadGeometry::camera_pose(double yaw_rad, double pitch_rad) const {
  Transform neck = Transform::Identity();
  neck.topRightCorner<3, 1>() = neck_in_arm_base_m;
  Transform camera = Transform::Identity();
  camera.topRightCorner<3, 1>() = camera_in_head_m;
  return neck * yaw_transform(yaw_rad) * pitch_transform(pitch_rad, 0.0) * camera;
}

}  // namespace conbe::motion
