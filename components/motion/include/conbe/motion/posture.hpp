#pragma once
// The posture control of §3.3.2: no inverse kinematics, but three steps of increasing reach.
//   1. wrist (3.3.2.1): point the hand at the target with joints 5, 6 (eqs. 3-9, 3-10);
//   2. elbow (3.3.2.2): if the wrist alone cannot, the best of the elbow's 9 poses, each followed by
//      the wrist step;
//   3. shoulder (3.3.2.3): if that is not enough either, the best of the 81 shoulder x elbow poses,
//      each followed by the wrist step.
// "Best" is the smallest distance between the hand (palm, forward kinematics) and the target; with a
// standoff (approach), the distance closest to the standoff, so the hand still points at the object.
//
// The 9 poses of a 2-DOF part are its current angles plus {-step, 0, +step} on each joint (clamped
// into the limits): "pattern motions dependent on a deviation from the object" that move the arm a
// step toward the target each frame, so the sequence of frames forms the continuous movement of
// Fig. 3-19. The zero offset is one of the 9, so a step never moves the hand further from a fixed
// target. See docs/motion.md.

#include "conbe/motion/arm_geometry.hpp"
#include "conbe/motion/joint_limits.hpp"
#include "conbe/motion/kinematics.hpp"

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <vector>

namespace conbe::motion {

enum class PostureStage { Wrist, Elbow, Shoulder };
[[nodiscard]] const char* to_string(PostureStage stage);

/// What the search tries to achieve. Point: the hand points at the target (interest). Reach: the
/// palm gets within the tolerance of the target (approach, catch).
enum class PostureGoal { Point, Reach };

struct PostureConfig {
  ArmGeometry geometry;
  std::array<JointLimit, 6> limits;  // joints 1..6
  double elbow_step_rad = 0.15;      // offset of the elbow's 9 poses
  double shoulder_step_rad = 0.15;   // offset of the shoulder's 9 poses
  double reach_tolerance_m = 0.02;   // Reach: good enough when the palm is this close
};

struct PostureCandidate {
  ArmAngles angles{};
  double distance_m = 0.0;   // palm to target under forward kinematics
  double score_m = 0.0;      // |distance_m - standoff|: the ranking key (smaller is better)
  bool wrist_in_range = false;
};

struct PostureResult {
  PostureCandidate best;
  PostureStage stage = PostureStage::Wrist;
  std::size_t evaluated = 0;  // candidates evaluated (1, 1 + 9 or 1 + 9 + 81)
};

class PostureSearch {
 public:
  explicit PostureSearch(PostureConfig config);

  /// The wrist step applied to `angles`: joints 5, 6 from (3-9, 3-10), then the distance.
  [[nodiscard]] PostureCandidate evaluate(const ArmAngles& angles, const Eigen::Vector3d& target_base_m,
                                          double standoff_m = 0.0) const;
  /// The elbow's 9 poses around `current`, each with the wrist step (3.3.2.2).
  [[nodiscard]] std::vector<PostureCandidate> elbow_candidates(const ArmAngles& current,
                                                               const Eigen::Vector3d& target_base_m,
                                                               double standoff_m = 0.0) const;
  /// The 81 shoulder x elbow poses around `current`, each with the wrist step (3.3.2.3).
  [[nodiscard]] std::vector<PostureCandidate> shoulder_elbow_candidates(const ArmAngles& current,
                                                                        const Eigen::Vector3d& target_base_m,
                                                                        double standoff_m = 0.0) const;

  /// The three steps. `current` is clamped into the limits first; the result is always inside them.
  /// Reach with `standoff_m` > 0 stops the palm that far from the target (approach), still pointing
  /// at it. A non-finite target returns `current` unchanged (stage Wrist, distance +inf).
  [[nodiscard]] PostureResult solve(const ArmAngles& current, const Eigen::Vector3d& target_base_m,
                                    PostureGoal goal, double standoff_m = 0.0) const;

  [[nodiscard]] const PostureConfig& config() const { return config_; }

 private:
  [[nodiscard]] bool good_enough(const PostureCandidate& c, PostureGoal goal) const;
  [[nodiscard]] std::array<double, 3> offsets(int joint, double current_rad, double step_rad) const;
  PostureConfig config_;
};

}  // namespace conbe::motion
