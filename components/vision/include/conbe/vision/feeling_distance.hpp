#pragma once
// The feeling distance of thesis §4.1.2.4, eqs. (4-8) and (4-9): the distance (cm, the thesis unit)
// between the hand camera and the green ball, from the ball's number of pixels.
//
// The thesis measured it on 80x60 images (Pixel < 4800 = 80 x 60), so the calibration resolution is
// 80x60; a blob measured at another resolution is first scaled to it by the ratio of image areas.
// "log" is the natural logarithm (with log10 a ball 50 cm away would cover 1.5 pixels).

namespace conbe::vision {

struct FeelingDistanceCalibration {
  int calibration_width_px = 80;   // resolution at which (4-8, 4-9) were fitted
  int calibration_height_px = 60;
  double far_scale_px = 3983.0;    // eq. 4-8: Dist = log(Pixel / 3983.0) / -0.0682, 0 < Pixel < 1500
  double far_rate_per_cm = 0.0682;
  double near_scale_px = 7796.0;   // eq. 4-9: Dist = log(Pixel / 7796.0) / -0.1099, 1500 <= Pixel < 4800
  double near_rate_per_cm = 0.1099;
  double split_px = 1500.0;        // where (4-8) hands over to (4-9)
};

/// Scales a pixel count measured on a width x height image to the calibration resolution.
[[nodiscard]] double area_at_calibration_px(double area_px, int width_px, int height_px,
                                            const FeelingDistanceCalibration& cal);

/// eqs. 4-8, 4-9. `pixels_at_calibration` must be > 0; above the near scale the distance is
/// clamped to 0 cm (closer than the fit can say).
[[nodiscard]] double feeling_distance_cm(double pixels_at_calibration, const FeelingDistanceCalibration& cal);

/// The inverse of (4-8, 4-9): the pixel count (at the calibration resolution) of a ball at
/// `distance_cm`. Used by the dataset generator to render balls at known distances.
/// feeling_distance_cm(pixels_for_distance(d)) == d for every d >= 0.
[[nodiscard]] double pixels_for_distance(double distance_cm, const FeelingDistanceCalibration& cal);

}  // namespace conbe::vision
