#pragma once
// Where the eyes look: a normalised direction in the image of the head camera.

#include <optional>

namespace conbe::eyes {

/// x: -1 (image left) .. +1 (image right); y: -1 (top) .. +1 (bottom). Zero: straight ahead.
struct Gaze {
  double x = 0.0;
  double y = 0.0;
};

/// The gaze toward a blob centroid (px) of a width x height image; nullopt for a non-finite input.
/// The result is clamped into [-1, 1].
[[nodiscard]] std::optional<Gaze> gaze_toward(double centroid_x_px, double centroid_y_px, double width_px,
                                              double height_px);

}  // namespace conbe::eyes
