#include "conbe/motion/pinhole.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::motion {

PinholeCamera PinholeCamera::from_fov(double width_px, double height_px, double hfov_rad) {
  PinholeCamera c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.fx_px = (width_px / 2.0) / std::tan(hfov_rad / 2.0);
  c.fy_px = c.fx_px;
  c.cx_px = (width_px - 1.0) / 2.0;
  c.cy_px = (height_px - 1.0) / 2.0;
  return c;
}

bool PinholeCamera::valid() const {
  for (double v : {width_px, height_px, fx_px, fy_px, cx_px, cy_px}) {
    if (!std::isfinite(v)) return false;
  }
  return width_px > 0 && height_px > 0 && fx_px > 0 && fy_px > 0;
}

std::optional<Eigen::Vector3d> PinholeCamera::ray(double u_px, double v_px, double image_width_px,
                                                  double image_height_px) const {
  if (!std::isfinite(u_px) || !std::isfinite(v_px) || !std::isfinite(image_width_px) ||
      !std::isfinite(image_height_px) || image_width_px <= 0 || image_height_px <= 0) {
    return std::nullopt;
  }
  if (u_px < -1.0 || v_px < -1.0 || u_px > image_width_px || v_px > image_height_px) return std::nullopt;
  // The intrinsics are for width_px x height_px; a processed image of another size scales them.
  const double sx = image_width_px / width_px;
  const double sy = image_height_px / height_px;
  // Pixel centres at integers: the edge (-0.5) and the far edge scale, not the centre of pixel 0.
  const double xn = (u_px - ((cx_px + 0.5) * sx - 0.5)) / (fx_px * sx);  // right
  const double yn = (v_px - ((cy_px + 0.5) * sy - 0.5)) / (fy_px * sy);  // down
  Eigen::Vector3d body(1.0, -xn, -yn);                   // optical axis = x, right = -y, down = -z
  return body.normalized();
}

std::optional<Eigen::Vector3d> blob_position(const PinholeCamera& camera, const BlobObservation& blob,
                                             double min_range_m, double max_range_m) {
  if (!std::isfinite(blob.feeling_distance_cm) || blob.feeling_distance_cm <= 0.0) return std::nullopt;
  const auto dir = camera.ray(blob.centroid_x_px, blob.centroid_y_px, blob.image_width_px, blob.image_height_px);
  if (!dir) return std::nullopt;
  const double range_m = std::clamp(blob.feeling_distance_cm / 100.0, min_range_m, max_range_m);  // cm -> m
  return *dir * range_m;
}

std::optional<GazeOffset> gaze_offset(const PinholeCamera& camera, const BlobObservation& blob) {
  const auto dir = camera.ray(blob.centroid_x_px, blob.centroid_y_px, blob.image_width_px, blob.image_height_px);
  if (!dir) return std::nullopt;
  GazeOffset g;
  g.yaw_rad = std::atan2(dir->y(), dir->x());
  g.pitch_rad = std::atan2(dir->z(), std::hypot(dir->x(), dir->y()));
  return g;
}

}  // namespace conbe::motion
