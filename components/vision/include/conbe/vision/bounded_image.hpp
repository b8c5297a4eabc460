#pragma once
// Reading an image file with a pixel limit checked BEFORE it is decoded: a 20000x20000 PNG is
// 1.2 MB on disk but 1.2 GB decoded (issue 13). The width and height come from the file's header
// (PNG, JPEG, BMP, PNM); a file of another format is decoded by OpenCV and checked afterwards.

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace conbe::vision {

/// 16.8 Mpx: four times a 4K UHD frame, far above any camera of the thesis (320x240 .. 640x480).
inline constexpr int64_t kDefaultMaxImagePixels = 4096LL * 4096LL;

struct ImageSize {
  int64_t width_px = 0;
  int64_t height_px = 0;
};

/// The size the file's header announces, without decoding it; nullopt for another format or a
/// header that cannot be read.
[[nodiscard]] std::optional<ImageSize> read_image_size(const std::string& path);

enum class ImageReadStatus { Ok, Unreadable, TooLarge };

struct BoundedImage {
  ImageReadStatus status = ImageReadStatus::Unreadable;
  cv::Mat bgr;                     // 8-bit BGR when Ok
  std::optional<ImageSize> size;   // from the header, when known
  std::string problem;             // a readable reason when not Ok
  int scale_denominator = 1;       // a JPEG decoded at 1/2, 1/4 or 1/8 (reduced_decode.hpp)
};

/// Decodes `path` as 8-bit BGR unless its header announces more than `max_pixels` pixels. A JPEG
/// whose header is read decodes at the smallest size still at least `working` (reduced_decode.hpp)
/// when one is given; every other file in full.
[[nodiscard]] BoundedImage read_bounded_image(const std::string& path, int64_t max_pixels = kDefaultMaxImagePixels,
                                              std::optional<ImageSize> working = std::nullopt);

}  // namespace conbe::vision
