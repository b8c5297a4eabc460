#include "conbe/vision/feeling_distance.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::vision {

double area_at_calibration_px(double area_px, int width_px, int height_px, const FeelingDistanceCalibration& cal) {
  const double own = static_cast<double>(width_px) * height_px;
  const double calibration = static_cast<double>(cal.calibration_width_px) * cal.calibration_height_px;
  return own > 0.0 ? area_px * calibration / own : 0.0;
}

double feeling_distance_cm(double pixels_at_calibration, const FeelingDistanceCalibration& cal) {
  if (pixels_at_calibration <= 0.0) return 0.0;
  const double d = pixels_at_calibration < cal.split_px
                       ? std::log(pixels_at_calibration / cal.far_scale_px) / -cal.far_rate_per_cm     // eq. 4-8
                       : std::log(pixels_at_calibration / cal.near_scale_px) / -cal.near_rate_per_cm;  // eq. 4-9
  return std::max(d, 0.0);
}

double pixels_for_distance(double distance_cm, const FeelingDistanceCalibration& cal) {
  // (4-9) gives split_px at d_split; closer than that its inverse is used, farther (4-8)'s.
  const double near = cal.near_scale_px * std::exp(-cal.near_rate_per_cm * distance_cm);  // inverse of eq. 4-9
  if (near >= cal.split_px) return near;
  return cal.far_scale_px * std::exp(-cal.far_rate_per_cm * distance_cm);  // inverse of eq. 4-8
}

}  // namespace conbe::vision
