#include "conbe/vision/color_segmenter.hpp"

#include <cmath>
#include <stdexcept>

namespace conbe::vision {

ColorSegmenter::ColorSegmenter(const std::array<HsvThreshold, kColorClassCount>& thresholds) {
  for (std::size_t c = 0; c < kColorClassCount; ++c) {
    const HsvThreshold& t = thresholds[c];
    for (int h = 0; h < 180; ++h) {
      // Only the hue part of contains(): S and V are checked against s_min_/v_min_ below.
      if (t.contains(static_cast<uint8_t>(h), 255, 255)) hue_classes_[static_cast<std::size_t>(h)] |= static_cast<uint8_t>(1u << c);
    }
    // Smallest 8-bit value v with v * 100 >= pct * 255 (same test as HsvThreshold::contains).
    const auto min_8bit = [](double pct) {
      int v = static_cast<int>(std::floor(pct * 255.0 / 100.0));
      while (v > 0 && (v - 1) * 100.0 >= pct * 255.0) --v;
      while (v * 100.0 < pct * 255.0) ++v;
      return v;
    };
    s_min_[c] = min_8bit(t.saturation_min_pct);
    v_min_[c] = min_8bit(t.value_min_pct);
  }
}

void ColorSegmenter::segment(const cv::Mat& hsv, cv::Mat& labels) const {
  if (hsv.type() != CV_8UC3) throw std::invalid_argument("ColorSegmenter: expected a CV_8UC3 HSV image");
  labels.create(hsv.rows, hsv.cols, CV_8UC1);
  for (int y = 0; y < hsv.rows; ++y) {
    const uint8_t* in = hsv.ptr<uint8_t>(y);
    uint8_t* out = labels.ptr<uint8_t>(y);
    for (int x = 0; x < hsv.cols; ++x, in += 3) {
      uint8_t label = kOtherClass;
      unsigned candidates = hue_classes_[in[0]];
      for (std::size_t c = 0; candidates != 0 && c < kColorClassCount; ++c, candidates >>= 1) {
        if ((candidates & 1u) != 0 && in[1] >= s_min_[c] && in[2] >= v_min_[c]) {
          label = static_cast<uint8_t>(c);
          break;
        }
      }
      out[x] = label;
    }
  }
}

}  // namespace conbe::vision
