// The wrist angles (3-9, 3-10) for targets in and out of the wrist's range.
#include "conbe/motion/kinematics.hpp"
#include "conbe/motion/motion_config.hpp"
#include "conbe/motion/wrist.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace cm = conbe::motion;
using Eigen::Vector3d;

namespace {
constexpr double kPi = std::numbers::pi;
struct Wrist : ::testing::Test {
  cm::ArmGeometry arm;
  cm::MotionConfig config = cm::MotionConfig::defaults();
  const cm::JointLimit& roll() const { return config.arm_joints[4]; }
  const cm::JointLimit& pitch() const { return config.arm_joints[5]; }
  // A target in frame 4, given relative to the wrist pitch centre (L5 along x).
  Vector3d rel(double x, double y, double z) const { return {arm.l5_m + x, y, z}; }
};
}  // namespace

TEST_F(Wrist, StraightAheadNeedsNoPitch) {
  const auto w = cm::wrist_angles(rel(0.2, 0, 0), arm, roll(), pitch(), 0.3, 0.0);
  EXPECT_TRUE(w.in_range);
  EXPECT_NEAR(w.theta6_rad, 0.0, 1e-12);
  EXPECT_NEAR(w.theta5_rad, 0.3, 1e-12);  // on the forearm axis: the roll stays
}

TEST_F(Wrist, UpAheadIsPitchOnly) {
  // eq. 3-9: z / sqrt(y^2 + z^2) = 1 -> theta5 = 0; eq. 3-10: acos(x / r) = 45 deg.
  const auto w = cm::wrist_angles(rel(0.1, 0, 0.1), arm, roll(), pitch(), 0, 0);
  EXPECT_TRUE(w.in_range);
  EXPECT_NEAR(w.theta5_rad, 0.0, 1e-12);
  EXPECT_NEAR(w.theta6_rad, kPi / 4, 1e-12);
}

TEST_F(Wrist, DownAheadUsesTheNegativePitchRatherThanHalfATurnOfRoll) {
  const auto w = cm::wrist_angles(rel(0.1, 0, -0.1), arm, roll(), pitch(), 0, 0);
  EXPECT_TRUE(w.in_range);
  EXPECT_NEAR(std::abs(w.theta5_rad), 0.0, 1e-12);
  EXPECT_NEAR(w.theta6_rad, -kPi / 4, 1e-12);
}

TEST_F(Wrist, SidewaysRollsThenPitches) {
  const double y = 0.1, z = 0.02, x = 0.1;
  const auto w = cm::wrist_angles(rel(x, y, z), arm, roll(), pitch(), 0, 0);
  ASSERT_TRUE(w.in_range);
  const double rho = std::hypot(y, z);
  EXPECT_NEAR(std::abs(w.theta5_rad), std::acos(z / rho), 1e-12);              // eq. 3-9
  EXPECT_NEAR(std::abs(w.theta6_rad), std::acos(x / std::hypot(x, rho)), 1e-12);  // eq. 3-10
}

TEST_F(Wrist, InRangeAnglesPointTheHandAtTheTarget) {
  // Full chain: with the wrist angles, the palm lies on the ray from the wrist centre to the target.
  cm::ArmAngles a{0.2, -0.5, 0.3, 0.9, 0, 0};
  const auto frames = cm::arm_frames(a, arm);
  const Vector3d target_base = cm::to_base(frames[4], rel(0.25, 0.08, -0.05));
  const auto w = cm::wrist_angles(cm::to_frame(frames[4], target_base), arm, roll(), pitch(), 0, 0);
  ASSERT_TRUE(w.in_range);
  a[4] = w.theta5_rad;
  a[5] = w.theta6_rad;
  const auto p = cm::joint_positions(a, arm);
  const Vector3d hand_dir = (p[6] - p[5]).normalized();
  const Vector3d target_dir = (target_base - p[5]).normalized();
  EXPECT_NEAR(hand_dir.dot(target_dir), 1.0, 1e-12);
}

TEST_F(Wrist, BehindTheWristIsOutOfRangeAndClamped) {
  const auto w = cm::wrist_angles(rel(-0.2, 0, 0.02), arm, roll(), pitch(), 0, 0);
  EXPECT_FALSE(w.in_range);
  EXPECT_TRUE(roll().contains(w.theta5_rad));
  EXPECT_TRUE(pitch().contains(w.theta6_rad));
  EXPECT_NEAR(std::abs(w.theta6_rad), pitch().max_rad, 1e-12);
}

TEST_F(Wrist, SteepSidewaysTargetIsOutOfRange) {
  // 80 deg off the forearm axis: beyond the 1.2 rad pitch limit whichever way the roll goes.
  const double off = 80.0 * kPi / 180.0;
  const auto w = cm::wrist_angles(rel(0.1 * std::cos(off), 0.1 * std::sin(off), 0), arm, roll(), pitch(), 0, 0);
  EXPECT_FALSE(w.in_range);
}

TEST_F(Wrist, DegenerateAndNonFiniteTargetsKeepTheCurrentAngles) {
  const auto at_centre = cm::wrist_angles(rel(0, 0, 0), arm, roll(), pitch(), 0.1, -0.2);
  EXPECT_DOUBLE_EQ(at_centre.theta5_rad, 0.1);
  EXPECT_DOUBLE_EQ(at_centre.theta6_rad, -0.2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto w = cm::wrist_angles(Vector3d(nan, 0, 0), arm, roll(), pitch(), 0.1, -0.2);
  EXPECT_TRUE(std::isfinite(w.theta5_rad));
  EXPECT_TRUE(std::isfinite(w.theta6_rad));
}
