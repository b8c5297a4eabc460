// libconbe_eyes_gui.so: EyeGui with OpenCV's highgui and imgcodecs (eye_gui.hpp says why apart).
#include "eye_gui.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>

namespace {

class HighguiEyeGui final : public conbe::eyes::EyeGui {
 public:
  void open_window(const std::string& name, const std::optional<cv::Point>& at_px, bool fullscreen) override {
    cv::namedWindow(name, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
    if (at_px) cv::moveWindow(name, at_px->x, at_px->y);
    if (fullscreen) cv::setWindowProperty(name, cv::WND_PROP_FULLSCREEN, cv::WINDOW_FULLSCREEN);
  }
  void show(const std::string& name, const cv::Mat& bgr) override { cv::imshow(name, bgr); }
  void refresh() override { cv::waitKey(1); }
  bool write_image(const std::string& file, const cv::Mat& bgr) override { return cv::imwrite(file, bgr); }
};

}  // namespace

extern "C" std::unique_ptr<conbe::eyes::EyeGui> conbe_make_eye_gui() { return std::make_unique<HighguiEyeGui>(); }
