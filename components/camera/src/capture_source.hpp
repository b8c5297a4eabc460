#pragma once
// Where conbe-camera's frames come from: a device index ("0"), a file or a URL, opened with
// cv::VideoCapture at the requested resolution and rate.

#include <opencv2/videoio.hpp>

#include <string>

namespace conbe::camera {

class CaptureSource {
 public:
  /// Throws std::runtime_error naming `device` when it cannot be opened.
  CaptureSource(std::string device, int width_px, int height_px, double rate_hz);
  /// Grabs the next frame; false at the end of a file or on a device error.
  bool read(cv::Mat& bgr);
  /// Back to the start (files); reopens a device.
  void reopen();
  [[nodiscard]] bool is_device() const { return is_device_; }
  [[nodiscard]] const std::string& device() const { return device_; }

 private:
  void open();
  std::string device_;
  int width_px_, height_px_;
  double rate_hz_;
  bool is_device_ = false;
  cv::VideoCapture capture_;
};

}  // namespace conbe::camera
