#pragma once
// A pinhole camera for the processed image (80x60 by default, thesis §4.1.1), and the mapping of a
// blob to a point (the hand camera) or to a gaze offset (the head camera).
//
// Camera body frame, as the link it rides on (REP-103): x along the optical axis, y to the image's
// left, z to the image's top. The image's u axis (right) is -y, its v axis (down) is -z.

#include <Eigen/Dense>

#include <optional>

namespace conbe::motion {

struct PinholeCamera {
  double width_px = 80.0;   // the image size the intrinsics below are for
  double height_px = 60.0;
  double fx_px = 69.28;     // focal lengths, px (60 deg horizontal field of view at 80 px)
  double fy_px = 69.28;
  double cx_px = 39.5;      // principal point, px (pixel centres at integers)
  double cy_px = 29.5;

  /// Intrinsics from a horizontal field of view and square pixels, centred.
  [[nodiscard]] static PinholeCamera from_fov(double width_px, double height_px, double hfov_rad);
  [[nodiscard]] bool valid() const;

  /// Unit ray through pixel (u, v) of an image of `image_width_px` x `image_height_px` (intrinsics
  /// scaled to that size), in the camera body frame. Nullopt for a non-finite input or a pixel off
  /// the image by more than one pixel.
  [[nodiscard]] std::optional<Eigen::Vector3d> ray(double u_px, double v_px, double image_width_px,
                                                   double image_height_px) const;
};

/// A blob seen by a camera: centroid in px of the processed image, and its feeling distance (cm,
/// eqs. 4-8, 4-9: the distance between the object and the camera).
struct BlobObservation {
  double centroid_x_px = 0.0;
  double centroid_y_px = 0.0;
  double feeling_distance_cm = 0.0;
  double image_width_px = 80.0;
  double image_height_px = 60.0;
};

/// The object's position in the camera body frame, m: the ray through the centroid, scaled so that
/// the point lies `feeling_distance_cm` from the camera (thesis unit, cm, converted here). The distance
/// is clamped into [min_range_m, max_range_m]; nullopt when the input is not finite or the distance
/// is <= 0 (features report 0 when the class is absent).
[[nodiscard]] std::optional<Eigen::Vector3d> blob_position(const PinholeCamera& camera, const BlobObservation& blob,
                                                           double min_range_m, double max_range_m);

/// The yaw (about z, positive left) and pitch (positive up) that would centre the blob, rad.
struct GazeOffset {
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
};
[[nodiscard]] std::optional<GazeOffset> gaze_offset(const PinholeCamera& camera, const BlobObservation& blob);

}  // namespace conbe::motion
