#pragma once
// Link lengths of the arm of Fig. 3-14. The thesis gives only the total (450 mm, §3.1.1); the split
// is our choice (docs/motion.md) and is configured in bringup/config/motion.yaml.

#include <array>

namespace conbe::motion {

struct ArmGeometry {
  double l2_m = 0.060;  // shoulder pitch (joint 2) to the upper-arm roll (joint 3), eq. 3-2
  double l3_m = 0.120;  // upper arm, to the elbow pitch (joint 4), eq. 3-3
  double l4_m = 0.060;  // elbow bracket, to the forearm roll (joint 5), eq. 3-4
  double l5_m = 0.110;  // forearm, to the wrist pitch (joint 6), eq. 3-5
  double l6_m = 0.100;  // hand, wrist pitch to the palm (where the hand camera sits), eq. 3-6

  /// Length carried by the transform of joint i (1..6); joint 1 has none (eq. 3-1).
  [[nodiscard]] double link_m(int joint) const;
  [[nodiscard]] double total_m() const { return l2_m + l3_m + l4_m + l5_m + l6_m; }
  /// True when every link is finite and > 0.
  [[nodiscard]] bool valid() const;
};

}  // namespace conbe::motion
