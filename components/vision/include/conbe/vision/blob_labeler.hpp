#pragma once
// Labeling of §4.1.1.2: the connected components (8-connectivity) of one colour class's mask, with
// bounding box, centroid and enclosing circle (Figs. 4-8, 4-9).

#include "conbe/vision/blob.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace conbe::vision {

class BlobLabeler {
 public:
  /// `mask`: CV_8UC1, non-zero where the class is. Returns the components of at least
  /// `min_area_px` pixels, largest first (ties: top-left first), at most `max_blobs`.
  std::vector<Blob> label(const cv::Mat& mask, int min_area_px, int max_blobs);

 private:
  cv::Mat labels_, stats_, centroids_;  // reused between frames
};

}  // namespace conbe::vision
