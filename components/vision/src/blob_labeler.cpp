#include "conbe/vision/blob_labeler.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace conbe::vision {

std::vector<Blob> BlobLabeler::label(const cv::Mat& mask, int min_area_px, int max_blobs) {
  const int count = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S);
  std::vector<Blob> blobs;
  for (int i = 1; i < count; ++i) {  // 0 is the background
    const int* s = stats_.ptr<int>(i);
    const int area = s[cv::CC_STAT_AREA];
    if (area < min_area_px) continue;
    Blob b;
    b.x_px = s[cv::CC_STAT_LEFT];
    b.y_px = s[cv::CC_STAT_TOP];
    b.width_px = s[cv::CC_STAT_WIDTH];
    b.height_px = s[cv::CC_STAT_HEIGHT];
    b.area_px = area;
    b.centroid_x_px = centroids_.at<double>(i, 0);
    b.centroid_y_px = centroids_.at<double>(i, 1);
    b.radius_px = 0.5 * std::max(b.width_px, b.height_px);  // Figs. 4-8/4-9: the circle fits the box's larger side
    blobs.push_back(b);
  }
  std::stable_sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) {
    if (a.area_px != b.area_px) return a.area_px > b.area_px;
    if (a.y_px != b.y_px) return a.y_px < b.y_px;
    return a.x_px < b.x_px;
  });
  if (static_cast<int>(blobs.size()) > max_blobs) blobs.resize(static_cast<std::size_t>(std::max(max_blobs, 0)));
  return blobs;
}

}  // namespace conbe::vision
