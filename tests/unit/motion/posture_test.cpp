// The posture search of §3.3.2: wrist, then the elbow's 9 poses, then the 81 shoulder x elbow poses,
// and the chosen pose is the closest of its candidates.
#include "conbe/motion/motion_config.hpp"
#include "conbe/motion/posture.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cm = conbe::motion;
using Eigen::Vector3d;

namespace {
cm::PostureConfig make_config() {
  const auto mc = cm::MotionConfig::defaults();
  cm::PostureConfig c;
  c.geometry = mc.arm;
  for (int i = 0; i < 6; ++i) c.limits[i] = mc.arm_joints[i];
  return c;
}
const cm::ArmAngles kHome{0.0, -1.0, 0.0, 1.3, 0.0, -0.3};

void expect_inside(const cm::PostureSearch& s, const cm::ArmAngles& a) {
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(s.config().limits[i].contains(a[i])) << "joint " << i + 1 << " = " << a[i];
  }
}
}  // namespace

TEST(Posture, WristAloneForATargetInItsRange) {
  const cm::PostureSearch search(make_config());
  const Vector3d palm = cm::hand_position(kHome, search.config().geometry);
  const auto r = search.solve(kHome, palm + Vector3d(0.2, 0.05, 0.03), cm::PostureGoal::Point);
  EXPECT_EQ(r.stage, cm::PostureStage::Wrist);
  EXPECT_EQ(r.evaluated, 1u);
  EXPECT_TRUE(r.best.wrist_in_range);
  EXPECT_EQ(r.best.angles[0], kHome[0]);
  EXPECT_EQ(r.best.angles[3], kHome[3]);
}

TEST(Posture, ElbowWhenTheWristIsNotEnough) {
  const cm::PostureSearch search(make_config());
  // A palm position one elbow step away: roll the upper arm and bend the elbow a step, then the wrist.
  cm::ArmAngles bent = kHome;
  bent[2] += search.config().elbow_step_rad;
  bent[3] -= search.config().elbow_step_rad;
  bent[5] = -0.6;
  const Vector3d target = cm::hand_position(bent, search.config().geometry);
  EXPECT_GT(search.evaluate(kHome, target).distance_m, search.config().reach_tolerance_m);  // the wrist alone: too far
  const auto r = search.solve(kHome, target, cm::PostureGoal::Reach);
  ASSERT_EQ(r.stage, cm::PostureStage::Elbow);
  EXPECT_EQ(r.evaluated, 10u);
  EXPECT_NEAR(r.best.distance_m, 0.0, 1e-9);
  EXPECT_NEAR(r.best.angles[3], bent[3], 1e-12);
  const auto elbow = search.elbow_candidates(kHome, target);
  ASSERT_EQ(elbow.size(), 9u);
  for (const auto& c : elbow) {
    EXPECT_LE(r.best.distance_m, c.distance_m);
    EXPECT_EQ(c.angles[0], kHome[0]);  // only joints 3, 4 (and the wrist) differ
    EXPECT_EQ(c.angles[1], kHome[1]);
  }
}

TEST(Posture, ShoulderForAFarTargetAndTheChosenPoseIsTheClosest) {
  const cm::PostureSearch search(make_config());
  const Vector3d target(0.05, 0.35, 0.1);  // to the left and up: the shoulder must turn
  const auto r = search.solve(kHome, target, cm::PostureGoal::Reach);
  EXPECT_EQ(r.stage, cm::PostureStage::Shoulder);
  EXPECT_EQ(r.evaluated, 1u + 9u + 81u);
  const auto all = search.shoulder_elbow_candidates(kHome, target);
  ASSERT_EQ(all.size(), 81u);
  for (const auto& c : all) EXPECT_LE(r.best.distance_m, c.distance_m);
  // The reported distance is the forward kinematics of the chosen angles.
  EXPECT_NEAR(r.best.distance_m, (cm::hand_position(r.best.angles, search.config().geometry) - target).norm(), 1e-12);
  EXPECT_LT(r.best.distance_m, search.evaluate(kHome, target).distance_m);
  expect_inside(search, r.best.angles);
}

TEST(Posture, ChosenPoseIsClosestForRandomTargets) {
  const cm::PostureSearch search(make_config());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector3d target(u(rng), u(rng), u(rng));
    const auto r = search.solve(kHome, target, cm::PostureGoal::Reach);
    expect_inside(search, r.best.angles);
    const auto cands = r.stage == cm::PostureStage::Elbow ? search.elbow_candidates(kHome, target)
                       : r.stage == cm::PostureStage::Shoulder ? search.shoulder_elbow_candidates(kHome, target)
                                                               : std::vector<cm::PostureCandidate>{r.best};
    for (const auto& c : cands) EXPECT_LE(r.best.distance_m, c.distance_m);
  }
}

TEST(Posture, RepeatedStepsNeverMoveAwayAndGetClose) {
  const cm::PostureSearch search(make_config());
  const Vector3d target(0.30, -0.10, 0.05);
  cm::ArmAngles a = kHome;
  double d = search.evaluate(a, target).distance_m;
  const double d0 = d;
  for (int i = 0; i < 60; ++i) {
    const auto r = search.solve(a, target, cm::PostureGoal::Reach);
    EXPECT_LE(r.best.distance_m, d + 1e-12);
    d = r.best.distance_m;
    a = r.best.angles;
  }
  EXPECT_LT(d, 0.25 * d0);
  EXPECT_LT(d, 0.03);
}

TEST(Posture, NonFiniteTargetKeepsThePosture) {
  const cm::PostureSearch search(make_config());
  const auto r = search.solve(kHome, Vector3d(std::nan(""), 0, 0), cm::PostureGoal::Reach);
  EXPECT_EQ(r.best.angles, kHome);
}
