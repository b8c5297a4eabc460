#include "conbe/dopamine/ball_shape.hpp"

#include <algorithm>
#include <numbers>

namespace conbe::dopamine {

bool is_ball(double area_px, double width_px, double height_px, const BallShape& shape) {
  if (area_px < shape.min_area_px || width_px <= 0.0 || height_px <= 0.0) return false;
  const double aspect = std::max(width_px, height_px) / std::min(width_px, height_px);
  const double r = 0.5 * std::max(width_px, height_px);  // the circle of Figs. 4-8/4-9
  const double fill = area_px / (std::numbers::pi * r * r);
  return aspect <= shape.max_aspect && fill >= shape.min_fill && fill <= shape.max_fill;
}

}  // namespace conbe::dopamine
