#include "conbe/vision/reduced_decode.hpp"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>

namespace conbe::vision {

std::optional<FrameDecode> parse_frame_decode(const std::string& text) {
  if (text == "full") return FrameDecode::Full;
  if (text == "reduced") return FrameDecode::Reduced;
  return std::nullopt;
}

int jpeg_scale_denominator(ImageSize frame, ImageSize working) {
  for (int denominator : {8, 4, 2}) {
    const ImageSize s = scaled_size(frame, denominator);
    if (s.width_px >= working.width_px && s.height_px >= working.height_px) return denominator;
  }
  return 1;
}

ImageSize scaled_size(ImageSize frame, int denominator) {
  return {(frame.width_px + denominator - 1) / denominator, (frame.height_px + denominator - 1) / denominator};
}

int color_decode_flag(int denominator) {
  switch (denominator) {
    case 1: return cv::IMREAD_COLOR;
    case 2: return cv::IMREAD_REDUCED_COLOR_2;
    case 4: return cv::IMREAD_REDUCED_COLOR_4;
    case 8: return cv::IMREAD_REDUCED_COLOR_8;
  }
  throw std::invalid_argument("a JPEG decodes at 1/1, 1/2, 1/4 or 1/8, not 1/" + std::to_string(denominator));
}

}  // namespace conbe::vision
