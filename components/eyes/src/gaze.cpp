#include "conbe/eyes/gaze.hpp"

#include <algorithm>
#include <cmath>

namespace conbe::eyes {

std::optional<Gaze> gaze_toward(double centroid_x_px, double centroid_y_px, double width_px, double height_px) {
  if (!std::isfinite(centroid_x_px) || !std::isfinite(centroid_y_px) || !std::isfinite(width_px) ||
      !std::isfinite(height_px) || width_px <= 0 || height_px <= 0) {
    return std::nullopt;
  }
  Gaze g;
  g.x = std::clamp((centroid_x_px - (width_px - 1) / 2.0) / (width_px / 2.0), -1.0, 1.0);
  g.y = std::clamp((centroid_y_px - (height_px - 1) / 2.0) / (height_px / 2.0), -1.0, 1.0);
  return g;
}

}  // namespace conbe::eyes
