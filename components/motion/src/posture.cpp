#include "conbe/motion/posture.hpp"

#include "conbe/motion/wrist.hpp"

#include <cmath>
#include <limits>

namespace conbe::motion {

const char* to_string(PostureStage stage) {
  switch (stage) {
    case PostureStage::Wrist: return "wrist";
    case PostureStage::Elbow: return "elbow";
    case PostureStage::Shoulder: return "shoulder";
  }
  return "?";
}

PostureSearch::PostureSearch(PostureConfig config) : config_(std::move(config)) {}

PostureCandidate PostureSearch::evaluate(const ArmAngles& angles, const Eigen::Vector3d& target_base_m,
                                         double standoff_m) const {
  const ArmGeometry& g = config_.geometry;
  PostureCandidate c;
  c.angles = angles;
  Transform frame4 = Transform::Identity();
  for (int joint = 1; joint <= 4; ++joint) frame4 = frame4 * joint_transform(joint, angles[joint - 1], g);
  const Eigen::Vector3d target_in_4 = to_frame(frame4, target_base_m);  // eq. 3-8
  const WristAngles w =
      wrist_angles(target_in_4, g, config_.limits[4], config_.limits[5], angles[4], angles[5]);  // eqs. 3-9, 3-10
  c.angles[4] = w.theta5_rad;
  c.angles[5] = w.theta6_rad;
  c.wrist_in_range = w.in_range;
  const Transform hand = frame4 * joint_transform(5, w.theta5_rad, g) * joint_transform(6, w.theta6_rad, g);
  const Eigen::Vector3d palm = hand.topRightCorner<3, 1>();
  c.distance_m = (palm - target_base_m).norm();
  if (!std::isfinite(c.distance_m)) c.distance_m = std::numeric_limits<double>::infinity();
  c.score_m = std::abs(c.distance_m - standoff_m);
  return c;
}

std::array<double, 3> PostureSearch::offsets(int joint, double current_rad, double step_rad) const {
  const JointLimit& l = config_.limits[joint - 1];
  return {l.clamp(current_rad - step_rad), l.clamp(current_rad), l.clamp(current_rad + step_rad)};
}

std::vector<PostureCandidate> PostureSearch::elbow_candidates(const ArmAngles& current,
                                                              const Eigen::Vector3d& target_base_m,
                                                              double standoff_m) const {
  std::vector<PostureCandidate> out;
  out.reserve(9);
  for (double t3 : offsets(3, current[2], config_.elbow_step_rad)) {
    for (double t4 : offsets(4, current[3], config_.elbow_step_rad)) {
      ArmAngles a = current;
      a[2] = t3;
      a[3] = t4;
      out.push_back(evaluate(a, target_base_m, standoff_m));
    }
  }
  return out;
}

std::vector<PostureCandidate> PostureSearch::shoulder_elbow_candidates(const ArmAngles& current,
                                                                       const Eigen::Vector3d& target_base_m,
                                                                       double standoff_m) const {
  std::vector<PostureCandidate> out;
  out.reserve(81);
  for (double t1 : offsets(1, current[0], config_.shoulder_step_rad)) {
    for (double t2 : offsets(2, current[1], config_.shoulder_step_rad)) {
      ArmAngles a = current;
      a[0] = t1;
      a[1] = t2;
      for (auto& c : elbow_candidates(a, target_base_m, standoff_m)) out.push_back(c);
    }
  }
  return out;
}

bool PostureSearch::good_enough(const PostureCandidate& c, PostureGoal goal) const {
  if (!c.wrist_in_range) return false;
  return goal == PostureGoal::Point || c.score_m <= config_.reach_tolerance_m;
}

PostureResult PostureSearch::solve(const ArmAngles& current_in, const Eigen::Vector3d& target_base_m,
                                   PostureGoal goal, double standoff_m) const {
  ArmAngles current;
  for (int i = 0; i < 6; ++i) current[i] = config_.limits[i].clamp(current_in[i]);
  PostureResult result;
  if (!target_base_m.allFinite()) {
    result.best.angles = current;
    result.best.distance_m = std::numeric_limits<double>::infinity();
    result.best.score_m = result.best.distance_m;
    return result;
  }
  // 1. The wrist alone (3.3.2.1).
  if (goal == PostureGoal::Point || !std::isfinite(standoff_m) || standoff_m < 0.0) standoff_m = 0.0;
  result.best = evaluate(current, target_base_m, standoff_m);
  result.evaluated = 1;
  result.stage = PostureStage::Wrist;
  if (good_enough(result.best, goal)) return result;

  // Keeps the smallest score (the distance, or its gap to the standoff); on a tie the earlier one.
  auto take_best = [](const std::vector<PostureCandidate>& cands) {
    const PostureCandidate* best = &cands.front();
    for (const auto& c : cands) {
      if (c.score_m < best->score_m) best = &c;
    }
    return *best;
  };
  // 2. The elbow's 9 poses with the wrist (3.3.2.2).
  const auto elbow = elbow_candidates(current, target_base_m, standoff_m);
  result.evaluated += elbow.size();
  result.best = take_best(elbow);
  result.stage = PostureStage::Elbow;
  if (good_enough(result.best, goal)) return result;

  // 3. The 81 shoulder x elbow poses with the wrist (3.3.2.3).
  const auto all = shoulder_elbow_candidates(current, target_base_m, standoff_m);
  result.evaluated += all.size();
  result.best = take_best(all);
  result.stage = PostureStage::Shoulder;
  return result;
}

}  // namespace conbe::motion
