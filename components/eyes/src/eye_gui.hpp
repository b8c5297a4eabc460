#pragma once
// What of conbe-eyes needs OpenCV's highgui and imgcodecs: the windows of the head's LCDs and the
// snapshot files. They live in a module of their own (libconbe_eyes_gui.so), loaded only when
// display is true or snapshot_dir is set: linked in, highgui (Qt 5) and imgcodecs (GDAL, GDCM,
// poppler...) made a headless eyes' RSS 71 MB instead of about 22 (docs/performance.md).

#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>

namespace conbe::eyes {

class EyeGui {
 public:
  virtual ~EyeGui() = default;
  /// A window, at `at_px` when given (else where the window manager puts it), full screen if asked.
  virtual void open_window(const std::string& name, const std::optional<cv::Point>& at_px, bool fullscreen) = 0;
  virtual void show(const std::string& name, const cv::Mat& bgr) = 0;
  /// Lets the windows draw (and handle their events).
  virtual void refresh() = 0;
  /// Writes an image file (its format from the extension); false when it could not.
  [[nodiscard]] virtual bool write_image(const std::string& file, const cv::Mat& bgr) = 0;
};

/// The module's only entry point (extern "C", found with dlsym).
using MakeEyeGui = std::unique_ptr<EyeGui>();
inline constexpr char kMakeEyeGuiSymbol[] = "conbe_make_eye_gui";

}  // namespace conbe::eyes
