#pragma once
// HSV classification of the processed image into the four colour classes (Table 4.1).

#include "conbe/vision/vision_config.hpp"

#include <opencv2/core.hpp>

#include <cstdint>

namespace conbe::vision {

inline constexpr uint8_t kOtherClass = 255;  // label of a pixel in none of the four classes

class ColorSegmenter {
 public:
  explicit ColorSegmenter(const std::array<HsvThreshold, kColorClassCount>& thresholds);
  /// `hsv`: CV_8UC3 in OpenCV's 8-bit HSV. `labels` becomes CV_8UC1 holding index(ColorClass) per
  /// pixel, or kOtherClass. The first class (red, flesh, green, blue order) that matches wins.
  void segment(const cv::Mat& hsv, cv::Mat& labels) const;

 private:
  // For speed: per 8-bit hue, the classes whose hue range contains it (bit mask), and per class the
  // minimum 8-bit S and V.
  std::array<uint8_t, 256> hue_classes_{};
  std::array<int, kColorClassCount> s_min_{};
  std::array<int, kColorClassCount> v_min_{};
};

}  // namespace conbe::vision
