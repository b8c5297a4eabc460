// Smooth, velocity-limited setpoints.
#include "conbe/motion/smoother.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace cm = conbe::motion;

namespace {
std::vector<cm::JointLimit> one_joint() { return {{"j", -1.0, 1.0, 0.5, 0.0}}; }
}  // namespace

TEST(Smoother, StartsAtHomeAtRest) {
  cm::JointSmoother s(one_joint(), 2.0);
  EXPECT_EQ(s.position_rad()[0], 0.0);
  EXPECT_EQ(s.velocity_rad_s()[0], 0.0);
}

TEST(Smoother, ReachesTheGoalWithoutExceedingTheSpeedOrOvershooting) {
  cm::JointSmoother s(one_joint(), 2.0);
  double q = 0.0;
  for (int i = 0; i < 200; ++i) {
    s.step({0.8}, 0.02, 1.0);
    const double dq = s.position_rad()[0] - q;
    EXPECT_LE(std::abs(dq), 0.5 * 0.02 + 1e-12);
    EXPECT_LE(s.position_rad()[0], 0.8 + 1e-12);
    EXPECT_GE(dq, -1e-12);  // monotone toward the goal
    q = s.position_rad()[0];
  }
  EXPECT_NEAR(q, 0.8, 1e-9);
}

TEST(Smoother, AccelerationLimitedStart) {
  cm::JointSmoother s(one_joint(), 1.0);
  s.step({1.0}, 0.1, 1.0);
  EXPECT_NEAR(s.velocity_rad_s()[0], 0.1, 1e-12);  // a * dt
}

TEST(Smoother, GoalsOutsideTheLimitsAreClampedAndNaNHolds) {
  cm::JointSmoother s(one_joint(), 5.0);
  for (int i = 0; i < 500; ++i) s.step({50.0}, 0.05, 1.0);
  EXPECT_DOUBLE_EQ(s.position_rad()[0], 1.0);
  const double held = s.position_rad()[0];
  s.step({std::numeric_limits<double>::quiet_NaN()}, 0.05, 1.0);
  EXPECT_DOUBLE_EQ(s.position_rad()[0], held);
  s.step({-0.5}, std::numeric_limits<double>::infinity(), 1.0);  // a broken dt does nothing
  EXPECT_DOUBLE_EQ(s.position_rad()[0], held);
  s.step({-0.5}, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(s.position_rad()[0], held);
}

TEST(Smoother, SpeedScaleSlowsDown) {
  cm::JointSmoother s(one_joint(), 100.0);
  s.step({1.0}, 0.1, 0.5);
  EXPECT_NEAR(s.position_rad()[0], 0.5 * 0.5 * 0.1, 1e-12);
}
