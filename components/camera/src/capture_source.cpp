#include "capture_source.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace conbe::camera {

CaptureSource::CaptureSource(std::string device, int width_px, int height_px, double rate_hz)
    : device_(std::move(device)), width_px_(width_px), height_px_(height_px), rate_hz_(rate_hz) {
  is_device_ = !device_.empty() && std::all_of(device_.begin(), device_.end(), [](unsigned char c) { return std::isdigit(c); });
  open();
}

void CaptureSource::open() {
  capture_.release();
  const bool ok = is_device_ ? capture_.open(std::stoi(device_)) : capture_.open(device_);
  if (!ok || !capture_.isOpened()) throw std::runtime_error("cannot open camera source '" + device_ + "'");
  if (is_device_) {
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, width_px_);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, height_px_);
    capture_.set(cv::CAP_PROP_FPS, rate_hz_);
  }
}

void CaptureSource::reopen() { open(); }

bool CaptureSource::read(cv::Mat& bgr) { return capture_.read(bgr) && !bgr.empty(); }

}  // namespace conbe::camera
