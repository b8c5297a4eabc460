#pragma once
// Frame -> features message, shared by conbe-camera and conbe-replay so that both publish exactly the
// same thing for the same pixels: the vision library plus the FrameRef of design.md §3.

#include "conbe/vision/feature_extractor.hpp"

#include <Features.h>

#include <cstdint>
#include <string>

namespace conbe::vision {

class CameraFrameProcessor {
 public:
  /// `camera`: "head" or "hand"; `frame_id`: "head_camera" / "hand_camera".
  CameraFrameProcessor(std::string camera, std::string frame_id, VisionConfig config);

  /// Runs the vision library on `bgr` and returns the message with frame.header.stamp = `stamp_ns`,
  /// frame.seq = `seq`. frame.source_publish_time_ns is left 0: the caller sets it to the wall clock
  /// just before publishing.
  [[nodiscard]] conbe_msgs::msg::Features process(const cv::Mat& bgr, uint64_t seq, int64_t stamp_ns);

  void reset() { extractor_.reset(); }
  [[nodiscard]] const FeatureExtractor& extractor() const { return extractor_; }
  [[nodiscard]] const std::string& camera() const { return camera_; }

 private:
  std::string camera_;
  std::string frame_id_;
  FeatureExtractor extractor_;
};

}  // namespace conbe::vision
