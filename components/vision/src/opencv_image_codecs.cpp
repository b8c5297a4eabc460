// libconbe_image_codecs.so: ImageCodecs with OpenCV's imgcodecs (image_codecs.hpp says why apart).
#include "conbe/vision/image_codecs.hpp"

#include <opencv2/imgcodecs.hpp>

namespace {

class OpencvImageCodecs final : public conbe::vision::ImageCodecs {
 public:
  cv::Mat read(const std::string& file, int flags) const override { return cv::imread(file, flags); }
  cv::Mat decode(const std::vector<uint8_t>& bytes, int flags) const override { return cv::imdecode(bytes, flags); }
};

}  // namespace

extern "C" const conbe::vision::ImageCodecs& conbe_image_codecs() {
  static const OpencvImageCodecs codecs;
  return codecs;
}
