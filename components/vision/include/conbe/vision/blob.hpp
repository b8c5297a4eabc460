#pragma once
// One labelled blob (connected component) of a colour class, §4.1.1.2, Figs. 4-8 and 4-9.

namespace conbe::vision {

struct Blob {
  int x_px = 0;        // bounding box: Q(x1, y1) is (x_px, y_px), P(x2, y2) is (x_px + width_px - 1, ...)
  int y_px = 0;
  int width_px = 0;
  int height_px = 0;
  int area_px = 0;          // labelled pixels
  double centroid_x_px = 0.0;  // mean of the labelled pixels' coordinates (pixel centres at integers)
  double centroid_y_px = 0.0;
  double radius_px = 0.0;   // circle of Figs. 4-8/4-9: centred on the box centre O, radius = max(w, h) / 2
};

}  // namespace conbe::vision
