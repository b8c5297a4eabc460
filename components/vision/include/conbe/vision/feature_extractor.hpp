#pragma once
// The vision pipeline of §4.1.1 for one camera: resize to 80x60 (INTER_CUBIC) first, HSV, the four
// colour classes, a morphological opening of each class mask, labeling, blobs, feeling distance, moved/unmoved. It keeps the previous frame's
// centroids (for "moved"), so use one extractor per camera.

#include "conbe/vision/blob_labeler.hpp"
#include "conbe/vision/color_segmenter.hpp"
#include "conbe/vision/frame_features.hpp"
#include "conbe/vision/vision_config.hpp"

#include <opencv2/core.hpp>

#include <optional>

namespace conbe::vision {

class FeatureExtractor {
 public:
  explicit FeatureExtractor(VisionConfig config = {});

  /// `bgr`: CV_8UC3 of any size (640x480 from the cameras). Throws std::invalid_argument on an
  /// empty image or another type.
  FrameFeatures process(const cv::Mat& bgr);

  /// Forgets the previous frame (after a gap, a loop of a replay).
  void reset();

  [[nodiscard]] const VisionConfig& config() const { return config_; }
  /// The last processed image (width x height, BGR) and its class labels (kOtherClass elsewhere).
  [[nodiscard]] const cv::Mat& small_image() const { return small_; }
  [[nodiscard]] const cv::Mat& labels() const { return labels_; }

 private:
  VisionConfig config_;
  ColorSegmenter segmenter_;
  BlobLabeler labeler_;
  cv::Mat small_, hsv_, labels_, mask_, opened_, kernel_;
  std::array<std::optional<cv::Point2d>, kColorClassCount> previous_centroid_px_;
};

}  // namespace conbe::vision
