// Forward kinematics (3-1..3-7) against poses computed by hand, and the inverse (3-8).
#include "conbe/motion/kinematics.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace cm = conbe::motion;
using Eigen::Vector3d;

namespace {
constexpr double kPi = std::numbers::pi;
// L2..L6 = 60, 120, 60, 110, 100 mm (the defaults, 450 mm in all).
const cm::ArmGeometry kArm{};

void expect_near(const Vector3d& a, const Vector3d& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x(), b.x(), tol) << a.transpose() << " vs " << b.transpose();
  EXPECT_NEAR(a.y(), b.y(), tol) << a.transpose() << " vs " << b.transpose();
  EXPECT_NEAR(a.z(), b.z(), tol) << a.transpose() << " vs " << b.transpose();
}
}  // namespace

TEST(ArmGeometry, DefaultsAre450mmInAll) { EXPECT_NEAR(kArm.total_m(), 0.450, 1e-12); }

TEST(Transforms, ZeroAnglesAreTranslationsAlongX) {
  for (int j = 1; j <= 6; ++j) {
    const cm::Transform t = cm::joint_transform(j, 0.0, kArm);
    EXPECT_TRUE((t.topLeftCorner<3, 3>().isIdentity(1e-15))) << "joint " << j;
    EXPECT_NEAR(t(0, 3), kArm.link_m(j), 1e-15);
    EXPECT_EQ(t(3, 3), 1.0);
  }
}

TEST(Transforms, PitchKeepsThesisTranslationColumnAndAMatchingRotation) {
  const double t = 0.3;
  const cm::Transform p = cm::pitch_transform(t, 0.2);  // eq. 3-2
  EXPECT_NEAR(p(0, 3), 0.2 * std::cos(t), 1e-15);
  EXPECT_NEAR(p(2, 3), 0.2 * std::sin(t), 1e-15);
  // The link lies along the frame's own x axis.
  const Vector3d x_axis = p.block<3, 1>(0, 0);
  expect_near(x_axis * 0.2, p.topRightCorner<3, 1>());
  EXPECT_NEAR((p.topLeftCorner<3, 3>().determinant()), 1.0, 1e-12);
}

TEST(ForwardKinematics, StretchedArmLiesAlongX) {
  const auto p = cm::joint_positions({0, 0, 0, 0, 0, 0}, kArm);  // eq. 3-7
  expect_near(p[0], {0, 0, 0});      // P1: shoulder
  expect_near(p[1], {0, 0, 0});      // P2: joint 2 shares the shoulder
  expect_near(p[2], {0.06, 0, 0});   // P3
  expect_near(p[3], {0.18, 0, 0});   // P4: elbow pitch
  expect_near(p[4], {0.24, 0, 0});   // P5
  expect_near(p[5], {0.35, 0, 0});   // P6: wrist pitch
  expect_near(p[6], {0.45, 0, 0});   // palm
}

TEST(ForwardKinematics, ShoulderYawTurnsTheArmLeft) {
  expect_near(cm::hand_position({kPi / 2, 0, 0, 0, 0, 0}, kArm), {0, 0.45, 0});
}

TEST(ForwardKinematics, ShoulderPitchLiftsTheArmUp) {
  expect_near(cm::hand_position({0, kPi / 2, 0, 0, 0, 0}, kArm), {0, 0, 0.45});
  expect_near(cm::hand_position({0, -kPi / 2, 0, 0, 0, 0}, kArm), {0, 0, -0.45});
}

TEST(ForwardKinematics, ElbowUp) {
  const auto p = cm::joint_positions({0, 0, 0, kPi / 2, 0, 0}, kArm);
  expect_near(p[3], {0.18, 0, 0});
  expect_near(p[4], {0.18, 0, 0.06});
  expect_near(p[5], {0.18, 0, 0.17});
  expect_near(p[6], {0.18, 0, 0.27});
}

TEST(ForwardKinematics, UpperArmRollTurnsTheElbowPlane) {
  // Roll +90 deg about x: the elbow's lift (local +z) points to base -y.
  const auto p = cm::joint_positions({0, 0, kPi / 2, kPi / 2, 0, 0}, kArm);
  expect_near(p[4], {0.18, -0.06, 0});
  expect_near(p[6], {0.18, -0.27, 0});
}

TEST(ForwardKinematics, WristDown) {
  expect_near(cm::hand_position({0, 0, 0, 0, 0, -kPi / 2}, kArm), {0.35, 0, -0.10});
  // Wrist roll 90 then pitch 90: the hand points to -y.
  expect_near(cm::hand_position({0, 0, 0, 0, kPi / 2, kPi / 2}, kArm), {0.35, -0.10, 0});
}

TEST(ForwardKinematics, HomePosture) {
  // Shoulder -0.8, elbow +0.8: upper arm down-forward, forearm and hand horizontal.
  const double c = std::cos(-0.8), s = std::sin(-0.8);
  const Vector3d elbow(0.18 * c, 0, 0.18 * s);
  expect_near(cm::hand_position({0, -0.8, 0, 0.8, 0, 0}, kArm), elbow + Vector3d(0.27, 0, 0), 1e-12);
}

TEST(ForwardKinematics, FramesEndAtThePalm) {
  const cm::ArmAngles a{0.1, -0.4, 0.3, 0.9, -0.2, 0.5};
  const auto frames = cm::arm_frames(a, kArm);
  EXPECT_TRUE(frames[6].isApprox(cm::hand_pose(a, kArm), 1e-12));
  EXPECT_TRUE(frames[0].isIdentity());
}

TEST(ForwardKinematics, LinkLengthsAreConfigurable) {
  cm::ArmGeometry g;
  g.l2_m = 0.1;
  g.l3_m = 0.1;
  g.l4_m = 0.1;
  g.l5_m = 0.1;
  g.l6_m = 0.05;
  expect_near(cm::hand_position({0, 0, 0, 0, 0, 0}, g), {0.45, 0, 0});
}

TEST(Inverse, TimesTransformIsIdentity) {  // eq. 3-8
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 200; ++trial) {
    cm::ArmAngles a;
    for (auto& x : a) x = angle(rng);
    const auto frames = cm::arm_frames(a, kArm);
    for (const auto& t : frames) {
      EXPECT_TRUE((cm::inverse(t) * t).isIdentity(1e-12));
      EXPECT_TRUE((t * cm::inverse(t)).isIdentity(1e-12));
    }
    for (int j = 1; j <= 6; ++j) {
      const cm::Transform t = cm::joint_transform(j, a[j - 1], kArm);
      EXPECT_TRUE((cm::inverse(t) * t).isIdentity(1e-12));
    }
  }
}

TEST(Inverse, ToFrameUndoesToBase) {
  const cm::Transform t = cm::hand_pose({0.3, -0.5, 0.2, 1.0, 0.4, -0.3}, kArm);
  const Vector3d p(0.1, -0.2, 0.3);
  expect_near(cm::to_frame(t, cm::to_base(t, p)), p, 1e-12);
}
