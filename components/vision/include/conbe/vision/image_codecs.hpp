#pragma once
// Image files and encoded images decoded by OpenCV's imgcodecs, which lives in a module of its own
// (libconbe_image_codecs.so) loaded at the first decode: linked in, imgcodecs maps GDAL, GDCM,
// poppler, librsvg, OpenEXR and libheif into every process that links the vision library, about
// 26 MB of conbe-replay's memory when it plays a video dataset and decodes nothing with them
// (docs/performance.md, memory).

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace conbe::vision {

class ImageCodecs {
 public:
  virtual ~ImageCodecs() = default;
  /// cv::imread(file, flags): empty when the file does not decode.
  [[nodiscard]] virtual cv::Mat read(const std::string& file, int flags) const = 0;
  /// cv::imdecode(bytes, flags): empty when the bytes do not decode.
  [[nodiscard]] virtual cv::Mat decode(const std::vector<uint8_t>& bytes, int flags) const = 0;
};

/// The codecs, loading the module at the first call (thread safe). Throws std::runtime_error naming
/// the module when it cannot be loaded.
[[nodiscard]] const ImageCodecs& image_codecs();

/// The module's only entry point (extern "C", found with dlsym): the codecs it holds.
using ImageCodecsEntry = const ImageCodecs&();
inline constexpr char kImageCodecsSymbol[] = "conbe_image_codecs";

}  // namespace conbe::vision
