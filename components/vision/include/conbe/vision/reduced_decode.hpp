#pragma once
// Decoding a camera's JPEG frames at a reduced size: libjpeg decodes at 1/2, 1/4 or 1/8 by scaling
// its inverse DCT, at a fraction of a full decode's cost (640x480 -> 80x60: 0.18 ms instead of
// 0.72 ms here). It is not the thesis's path (§4.1.1.1: the full frame, then cvResize bicubic to the
// working size), and the features differ a little (docs/performance.md): `decode: reduced` is an
// option of conbe-replay, `full` its default.

#include "conbe/vision/bounded_image.hpp"

#include <optional>
#include <string>

namespace conbe::vision {

enum class FrameDecode { Full, Reduced };

/// "full" or "reduced"; nullopt for anything else.
[[nodiscard]] std::optional<FrameDecode> parse_frame_decode(const std::string& text);

/// The largest of libjpeg's scale denominators (1, 2, 4, 8) at which a `frame` still decodes to at
/// least `working` in both dimensions: nothing below the working size is ever decoded.
[[nodiscard]] int jpeg_scale_denominator(ImageSize frame, ImageSize working);

/// The size of `frame` decoded at 1/denominator (libjpeg rounds up).
[[nodiscard]] ImageSize scaled_size(ImageSize frame, int denominator);

/// The cv::imread / cv::imdecode flag of an 8-bit BGR decode at 1/denominator (1, 2, 4 or 8).
[[nodiscard]] int color_decode_flag(int denominator);

}  // namespace conbe::vision
