#pragma once
// The 7 SOM inputs of Table 4.3, built from one frame's motivation and colour features.
//
//   Moti_flag         1 unless the motivation is negative               (motivation.value_positive, or
//                     |motivation| <= flag_zero_band: Table 4.3 makes only a negative value False)
//   Moti_value        |motivation| min-max normalised (4-26)          (the patterns of the disliking
//   Moti_slope_flag   1 unless the slope is negative (same rule)       classes have Moti_flag 0 with
//   Moti_slope_value  |d motivation / dt| min-max normalised (4-26)    Moti_value up to 0.6: a magnitude)
//   Green, Blue, Flesh  pixel ratio of that colour class min-max normalised (4-26)

#include "conbe/cognition/normalisation.hpp"

#include <Eigen/Core>

namespace conbe::cognition {

struct RawInput {
  bool motivation_positive = false;
  double motivation = 0.0;             // motivation(t) of (4-19); unitless
  bool slope_positive = false;
  double motivation_slope_per_s = 0.0; // d motivation / dt, 1/s
  double green_ratio = 0.0;            // pixels of the class / image pixels, in [0, 1]
  double blue_ratio = 0.0;
  double flesh_ratio = 0.0;
};

/// The raw range of each feature that maps to [0, 1] (4-26).
struct InputRanges {
  Range motivation_abs{0.0, 1.0};       // |motivation|
  Range slope_abs_per_s{0.0, 1.0};      // |d motivation / dt|, 1/s
  Range green_ratio{0.0, 1.0};
  Range blue_ratio{0.0, 1.0};
  Range flesh_ratio{0.0, 1.0};
  /// |motivation| or |slope| up to this counts as zero, and zero as not negative: flag 1. So the robot
  /// at rest (motivation 0, slope 0, nothing in view) reads Look around / Neutral, as the thesis's runs
  /// start (line 1626). Same unit as the value (dimensionless, 1/s).
  double flag_zero_band = 1e-6;
  void validate() const;  // throws std::invalid_argument naming the range
};

/// Table 4.3 in the order of kFeatureNames. Throws std::invalid_argument naming the field on NaN/inf.
[[nodiscard]] Eigen::VectorXd som_input(const RawInput& raw, const InputRanges& ranges);

}  // namespace conbe::cognition
