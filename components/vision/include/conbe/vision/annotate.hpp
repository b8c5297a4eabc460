#pragma once
// Draws what the vision library found onto an image, so a user can calibrate thresholds on their own
// pictures (conbe-vision --annotate): per blob its bounding box, centroid and circle, in the class's
// colour, plus the class map of the processed image in a corner.

#include "conbe/vision/frame_features.hpp"

#include <opencv2/core.hpp>

namespace conbe::vision {

/// `original`: the input image (any size); `labels`: the class map of the processed image.
[[nodiscard]] cv::Mat annotate(const cv::Mat& original, const FrameFeatures& features, const cv::Mat& labels);

}  // namespace conbe::vision
