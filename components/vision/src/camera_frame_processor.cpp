#include "conbe/vision/camera_frame_processor.hpp"

#include "conbe/vision/features_msg.hpp"

namespace conbe::vision {

CameraFrameProcessor::CameraFrameProcessor(std::string camera, std::string frame_id, VisionConfig config)
    : camera_(std::move(camera)), frame_id_(std::move(frame_id)), extractor_(config) {}

conbe_msgs::msg::Features CameraFrameProcessor::process(const cv::Mat& bgr, uint64_t seq, int64_t stamp_ns) {
  conbe_msgs::msg::Features msg;
  to_msg(extractor_.process(bgr), msg);
  msg.camera(camera_);
  msg.frame().header().frame_id(frame_id_);
  // builtin_interfaces/Time: seconds and nanoseconds of the dataset (or camera) time.
  const int64_t sec = stamp_ns >= 0 ? stamp_ns / 1000000000 : -((-stamp_ns + 999999999) / 1000000000);
  msg.frame().header().stamp().sec(static_cast<int32_t>(sec));
  msg.frame().header().stamp().nanosec(static_cast<uint32_t>(stamp_ns - sec * 1000000000));
  msg.frame().seq(seq);
  msg.frame().source_publish_time_ns(0);
  return msg;
}

}  // namespace conbe::vision
