#include "conbe/vision/feature_extractor.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace conbe::vision {

FeatureExtractor::FeatureExtractor(VisionConfig config) : config_(config), segmenter_(config_.thresholds) {
  if (config_.width_px <= 0 || config_.height_px <= 0)
    throw std::invalid_argument("vision: width_px and height_px must be positive");
  if (config_.opening_px < 1) throw std::invalid_argument("vision: opening_px must be >= 1");
  if (config_.opening_px > 1)
    kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(config_.opening_px, config_.opening_px));
}

void FeatureExtractor::reset() {
  for (auto& c : previous_centroid_px_) c.reset();
}

FrameFeatures FeatureExtractor::process(const cv::Mat& bgr) {
  if (bgr.empty()) throw std::invalid_argument("vision: empty image");
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("vision: expected an 8-bit BGR image (CV_8UC3)");

  // §4.1.1.1: reduce the size first (cvResize, bicubic), then HSV.
  if (bgr.cols == config_.width_px && bgr.rows == config_.height_px) {
    bgr.copyTo(small_);
  } else {
    cv::resize(bgr, small_, cv::Size(config_.width_px, config_.height_px), 0.0, 0.0, cv::INTER_CUBIC);
  }
  cv::cvtColor(small_, hsv_, cv::COLOR_BGR2HSV);
  segmenter_.segment(hsv_, labels_);

  FrameFeatures out;
  out.width_px = config_.width_px;
  out.height_px = config_.height_px;
  const double total_px = static_cast<double>(config_.width_px) * config_.height_px;
  for (ColorClass c : kAllColorClasses) {
    ClassFeatures& f = out.of(c);
    cv::compare(labels_, cv::Scalar(static_cast<double>(index(c))), mask_, cv::CMP_EQ);
    if (!kernel_.empty() && config_.opened[index(c)]) {
      // An opening (erode, then dilate) removes what no opening_px square fits in: the specks that
      // sensor noise puts in a class (a few px classed green or flesh on a grey wall) never reach
      // the labeling, the pixel ratios of Table 4.3 or "first seen" of §4.1.2.5. Objects keep
      // their shape (what survives the erosion is grown back).
      // Erosion with the square's anchor at one corner, dilation with it at the opposite one: the
      // union of the squares that fit, unshifted also for an even side (morphologyEx's one anchor
      // moves an even-sized opening by a pixel).
      const int k = config_.opening_px - 1;
      cv::erode(mask_, opened_, kernel_, cv::Point(0, 0), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
      cv::dilate(opened_, mask_, kernel_, cv::Point(k, k), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    }
    f.pixel_count = cv::countNonZero(mask_);
    f.ratio = f.pixel_count / total_px;
    if (f.pixel_count > 0) f.blobs = labeler_.label(mask_, config_.min_blob_area_px, config_.max_blobs);
    f.present = !f.blobs.empty();
    auto& previous = previous_centroid_px_[index(c)];
    if (f.present) {
      const Blob& largest = f.blobs.front();
      // eqs. 4-8, 4-9, on the largest blob scaled to the calibration resolution. (4-8, 4-9) were fitted
      // to the pixels of the whole ball (Fig. 4-16); a blob that covers much less of its circle
      // (Figs. 4-8/4-9: the radius from the larger side of the box) is the ball partly hidden (held in
      // the hand, behind something, cut by the image border), and its circle's area is the ball's.
      // Only the green class: the thesis fits the circle to the green ball (Fig. 4-8); a face, the
      // box-shaped blue object or the red cube are no circles.
      const double circle_px = std::numbers::pi * largest.radius_px * largest.radius_px;
      const bool hidden_ball = c == ColorClass::Green && largest.area_px < config_.circle_fill_max * circle_px;
      const double pixel_px = hidden_ball ? circle_px : largest.area_px;
      f.feeling_distance_cm = feeling_distance_cm(
          area_at_calibration_px(pixel_px, config_.width_px, config_.height_px, config_.feeling_distance),
          config_.feeling_distance);
      // The pixels of Table 4.3 likewise count the hidden part of that ball (a held ball is still
      // the ball at the palm: Catch, not Approach); pixel_count stays what the camera saw.
      f.ratio = (f.pixel_count - largest.area_px + pixel_px) / total_px;
      const cv::Point2d centroid(largest.centroid_x_px, largest.centroid_y_px);
      f.moved = previous.has_value() && std::hypot(centroid.x - previous->x, centroid.y - previous->y) >
                                            config_.moved_threshold_px;
      previous = centroid;
    } else {
      previous.reset();
    }
  }
  return out;
}

}  // namespace conbe::vision
