#include "conbe/vision/annotate.hpp"

#include "conbe/vision/color_segmenter.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace conbe::vision {
namespace {

cv::Scalar draw_color(ColorClass c) {
  switch (c) {
    case ColorClass::Red: return {0, 0, 255};
    case ColorClass::Flesh: return {120, 180, 255};
    case ColorClass::Green: return {0, 255, 0};
    case ColorClass::Blue: return {255, 0, 0};
  }
  return {255, 255, 255};
}

}  // namespace

cv::Mat annotate(const cv::Mat& original, const FrameFeatures& features, const cv::Mat& labels) {
  cv::Mat out = original.clone();
  if (features.width_px <= 0 || features.height_px <= 0) return out;
  const double sx = static_cast<double>(out.cols) / features.width_px;
  const double sy = static_cast<double>(out.rows) / features.height_px;
  for (ColorClass c : kAllColorClasses) {
    const ClassFeatures& f = features.of(c);
    for (std::size_t i = 0; i < f.blobs.size(); ++i) {
      const Blob& b = f.blobs[i];
      const cv::Scalar color = draw_color(c);
      cv::rectangle(out, cv::Point(static_cast<int>(b.x_px * sx), static_cast<int>(b.y_px * sy)),
                    cv::Point(static_cast<int>((b.x_px + b.width_px) * sx) - 1, static_cast<int>((b.y_px + b.height_px) * sy) - 1),
                    color, 1);
      const cv::Point center(static_cast<int>((b.x_px + 0.5 * b.width_px) * sx), static_cast<int>((b.y_px + 0.5 * b.height_px) * sy));
      cv::circle(out, center, static_cast<int>(b.radius_px * std::max(sx, sy)), color, 2);
      const cv::Point centroid(static_cast<int>((b.centroid_x_px + 0.5) * sx), static_cast<int>((b.centroid_y_px + 0.5) * sy));
      cv::drawMarker(out, centroid, color, cv::MARKER_CROSS, 10, 2);
      if (i == 0) {
        char text[64];
        std::snprintf(text, sizeof text, "%s %.1fcm%s", std::string(name(c)).c_str(), f.feeling_distance_cm,
                      f.moved ? " moved" : "");
        cv::putText(out, text, cv::Point(static_cast<int>(b.x_px * sx), std::max(12, static_cast<int>(b.y_px * sy) - 4)),
                    cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1);
      }
    }
  }
  // The class map of the processed image, magnified 2x, in the top-left corner.
  if (!labels.empty() && labels.cols * 2 <= out.cols && labels.rows * 2 <= out.rows) {
    cv::Mat map(labels.rows, labels.cols, CV_8UC3, cv::Scalar(40, 40, 40));
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x) {
        const uint8_t l = labels.at<uint8_t>(y, x);
        if (l != kOtherClass) {
          const cv::Scalar s = draw_color(static_cast<ColorClass>(l));
          map.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uint8_t>(s[0]), static_cast<uint8_t>(s[1]), static_cast<uint8_t>(s[2]));
        }
      }
    cv::Mat big;
    cv::resize(map, big, cv::Size(labels.cols * 2, labels.rows * 2), 0, 0, cv::INTER_NEAREST);
    big.copyTo(out(cv::Rect(0, 0, big.cols, big.rows)));
  }
  return out;
}

}  // namespace conbe::vision
