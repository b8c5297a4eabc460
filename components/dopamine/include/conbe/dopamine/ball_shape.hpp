#pragma once
// "If the green object is a ball" (§4.1.2.5): the shape test on a blob of Figs. 4-8/4-9. A disc fills
// its circle (area / (pi r^2) near 1, r = max(w, h) / 2) and its box is square; a square box fills
// 4/pi = 1.27 of it, a 1.3:1 rectangle has the wrong aspect.

namespace conbe::dopamine {

struct BallShape {
  double min_fill = 0.7;         // area / (pi r^2)
  double max_fill = 1.1;
  double max_aspect = 1.2;       // max(w, h) / min(w, h)
  double min_area_px = 9.0;      // smaller blobs have no reliable shape
};

[[nodiscard]] bool is_ball(double area_px, double width_px, double height_px, const BallShape& shape);

}  // namespace conbe::dopamine
