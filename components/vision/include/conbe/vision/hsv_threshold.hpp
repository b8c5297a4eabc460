#pragma once
// One colour class's HSV thresholds (Table 4.1).
//
// Reading of Table 4.1 (see docs/recognition.md): the hue is a range in degrees, half-open
// [hue_min_deg, hue_max_deg) so that the shared borders (10 deg red/flesh, 160 deg green/blue) belong to
// exactly one class; a range with hue_min_deg > hue_max_deg wraps through 0 (e.g. 350..10 for a red
// that also takes the hues just below 360). Saturation and value are minimum percentages.
// OpenCV's 8-bit HSV stores hue as degrees / 2 (0..179) and S, V as 0..255.

#include <cstdint>

namespace conbe::vision {

struct HsvThreshold {
  double hue_min_deg = 0.0;
  double hue_max_deg = 0.0;
  double saturation_min_pct = 0.0;
  double value_min_pct = 0.0;

  /// Whether an OpenCV 8-bit HSV pixel (h in 0..179 = degrees / 2) belongs to this class.
  [[nodiscard]] bool contains(uint8_t h_half_deg, uint8_t s_255, uint8_t v_255) const {
    const double hue_deg = 2.0 * h_half_deg;
    const bool hue_ok = hue_min_deg <= hue_max_deg ? (hue_deg >= hue_min_deg && hue_deg < hue_max_deg)
                                                   : (hue_deg >= hue_min_deg || hue_deg < hue_max_deg);
    return hue_ok && s_255 * 100.0 >= saturation_min_pct * 255.0 && v_255 * 100.0 >= value_min_pct * 255.0;
  }
};

}  // namespace conbe::vision
