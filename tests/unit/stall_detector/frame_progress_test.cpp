// FrameProgress (issue 13's stall detector) on a made-up chain, with the clock in the test's hands.
#include "conbe/stall_detector/frame_progress.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using conbe::stall::FrameProgress;
using conbe::stall::FrameProgressConfig;
using ::testing::HasSubstr;

namespace {

FrameProgressConfig config() {
  FrameProgressConfig c;
  c.chain = {"features/head", "features/hand", "dopamine", "motivation", "behavior", "joint_targets/arm"};
  c.entry = {"features/head", "features/hand"};
  c.terminal = {"behavior"};
  c.live = {"joint_targets/arm"};
  c.stall_after_s = 5.0;
  c.recent_frames = 3;
  return c;
}

/// One hand frame through the chain up to (and including) `last_stage`, at time t.
void hand_frame(FrameProgress& p, uint64_t seq, double t, const std::string& last_stage) {
  for (const std::string topic : {"features/hand", "dopamine", "motivation", "behavior"}) {
    p.on_frame(topic, "hand_camera", seq, static_cast<int64_t>(seq) * 33'333'333, t);
    if (topic == last_stage) break;
  }
}

}  // namespace

TEST(FrameProgress, FramesThatReachTheEndAreNoStall) {
  FrameProgress p(config());
  EXPECT_FALSE(p.check(100.0));  // nothing entered yet: nothing is stuck
  for (uint64_t k = 0; k < 300; ++k) {
    const double t = static_cast<double>(k) / 30.0;
    hand_frame(p, k, t, "behavior");
    p.on_frame("features/head", "head_camera", k, 0, t);  // head frames never reach behavior: they need not
    p.on_sample("joint_targets/arm", t);
    EXPECT_FALSE(p.check(t)) << k;
  }
  // The dataset ended: nothing enters, nothing is stuck, however long.
  EXPECT_FALSE(p.check(1000.0));
  EXPECT_EQ(p.topics().at("behavior").seq, 299u);
  EXPECT_THAT(p.progress_line(), HasSubstr("behavior=300:299:"));
}

TEST(FrameProgress, FramesStuckAfterAStageFailTheRunNamingTheLastStageEachReached) {
  FrameProgress p(config());
  for (uint64_t k = 0; k < 30; ++k) {
    hand_frame(p, k, k / 30.0, "behavior");
    p.on_sample("joint_targets/arm", k / 30.0);
  }
  // The component between motivation and behavior stops (SIGSTOP): frames get to motivation only
  // (and to motion, which takes the features directly: no measure of the chain).
  for (uint64_t k = 30; k < 300; ++k) {
    const double t = k / 30.0;
    hand_frame(p, k, t, "motivation");
    p.on_frame("joint_targets/arm", "hand_camera", k, 0, t);
    p.on_frame("features/head", "head_camera", k, 0, t);
    p.on_sample("joint_targets/arm", t);  // motion resends: alive
    if (t < 1.0 + 5.0) {
      EXPECT_FALSE(p.check(t)) << t;
    }
  }
  const auto stall = p.check(10.0);
  ASSERT_TRUE(stall);
  EXPECT_THAT(*stall, HasSubstr("no new hand_camera frame reached behavior for"));
  EXPECT_THAT(*stall, HasSubstr("hand_camera: features/hand #299 dopamine #299 motivation #299 behavior #29 joint_targets/arm #299;"));
  EXPECT_THAT(*stall, HasSubstr("last stage reached by frame #297 motivation #298 motivation #299 motivation;"));
  EXPECT_THAT(*stall, ::testing::Not(HasSubstr("head_camera")));  // its frames never reach behavior
}

TEST(FrameProgress, ALiveTopicThatFallsSilentWhileFramesEnterIsAStall) {
  FrameProgress p(config());
  for (uint64_t k = 0; k < 60; ++k) {
    hand_frame(p, k, k / 30.0, "behavior");
    if (k < 30) p.on_sample("joint_targets/arm", k / 30.0);  // motion stops after 1 s
  }
  EXPECT_FALSE(p.check(2.0));
  for (uint64_t k = 60; k < 240; ++k) hand_frame(p, k, k / 30.0, "behavior");
  const auto stall = p.check(8.0);
  ASSERT_TRUE(stall);
  EXPECT_THAT(*stall, HasSubstr("joint_targets/arm published nothing for"));
  // Once frames stop entering too (the end of a dataset), silence is no stall.
  EXPECT_FALSE(p.check(100.0));
}

TEST(FrameProgress, BehindCountsFromTheFirstFrameThatEnteredAfterTheLastThatReachedTheEnd) {
  FrameProgress p(config());
  EXPECT_FALSE(p.behind_for_s(0.0));
  hand_frame(p, 0, 0.0, "behavior");
  EXPECT_FALSE(p.behind_for_s(0.1)) << "frame 0 got through: nothing waits";
  hand_frame(p, 1, 1.0, "motivation");
  hand_frame(p, 2, 2.0, "dopamine");
  ASSERT_TRUE(p.behind_for_s(3.5));
  EXPECT_DOUBLE_EQ(*p.behind_for_s(3.5), 2.5);  // since frame 1 entered
  EXPECT_FALSE(p.check(3.5));                   // under stall_after_s (5): no stall yet
  // Head frames never reach behavior once hand frames have: they are not waited for.
  p.on_frame("features/head", "head_camera", 0, 0, 0.5);
  EXPECT_DOUBLE_EQ(*p.behind_for_s(3.5), 2.5);
  hand_frame(p, 3, 4.0, "behavior");
  EXPECT_FALSE(p.behind_for_s(4.0)) << "frame 3 reached the end";
}
